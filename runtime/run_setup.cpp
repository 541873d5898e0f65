#include "run_setup.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <stdexcept>

#include "user_error.hpp"

namespace idapbc::runtime {

const char* controller_name(Controller controller) {
  return controller == Controller::Adaptive ? "adaptive" : "standard";
}

const char* law_name(int law) { return law == IDAPBC_LAW_MATCHED ? "matched" : "paper"; }

RunSetup scenario_setup(const idapbc_system& system, int index) {
  const idapbc_scenario& s = system.scenarios[index];
  RunSetup setup;
  setup.scenario = s.name;
  setup.title = s.title;
  setup.t_end = s.t_end;
  setup.law = system.default_law;
  setup.prm.assign(s.prm, s.prm + system.n_prm);
  setup.q0.assign(s.q0, s.q0 + system.n);
  setup.q_dot0.assign(s.q_dot0, s.q_dot0 + system.n);
  setup.beta_hat0.assign(s.beta_hat0, s.beta_hat0 + system.k);
  setup.beta_true.assign(s.beta_true, s.beta_true + system.k);
  return setup;
}

int find_scenario(const idapbc_system& system, const std::string& name) {
  std::vector<std::string> names;
  for (int i = 0; i < system.n_scenarios; ++i) {
    if (name == system.scenarios[i].name) return i;
    names.emplace_back(system.scenarios[i].name);
  }
  throw UserError(fmt::format("{} has no scenario '{}'; scenarios: {}", system.name,
                                          name, fmt::join(names, ", ")));
}

int gamma_index(const idapbc_system& system, int i) {
  return system.n_parameters + system.n_gains + i;
}

namespace {

void check_size(const char* what, const std::vector<double>& v, int expected) {
  if (static_cast<int>(v.size()) != expected)
    throw UserError(
        fmt::format("{}: expected {} values, got {}", what, expected, v.size()));
  for (double x : v)
    if (!std::isfinite(x))
      throw UserError(fmt::format("{}: {} is not a finite number", what, x));
}

}  // namespace

void validate_setup(const idapbc_system& system, const RunSetup& setup) {
  check_size("prm", setup.prm, system.n_prm);
  check_size("q0", setup.q0, system.n);
  check_size("q_dot0", setup.q_dot0, system.n);
  check_size("beta_hat0", setup.beta_hat0, system.k);
  check_size("beta_true", setup.beta_true, system.k);
  if (!(setup.t_end > 0) || !std::isfinite(setup.t_end))
    throw UserError(fmt::format("t_end must be positive, got {}", setup.t_end));
  if (setup.law != IDAPBC_LAW_PAPER && setup.law != IDAPBC_LAW_MATCHED)
    throw UserError(fmt::format("unknown adaptive law {}", setup.law));
  for (int i = 0; i < system.k; ++i) {
    const int index = gamma_index(system, i);
    if (!(setup.prm[index] > 0))
      throw UserError(fmt::format("{} must be positive, got {}",
                                              system.prm_info[index].name, setup.prm[index]));
  }
  for (int i = 0; i < system.n; ++i) {
    const double q = setup.q0[i];
    if (!(q >= system.domain_lo[i] && q <= system.domain_hi[i]))
      throw UserError(fmt::format("q0: {} = {} is outside the domain [{:.6g}, {:.6g}]",
                                              system.coordinates[i].name, q,
                                              system.domain_lo[i], system.domain_hi[i]));
  }
}

}  // namespace idapbc::runtime
