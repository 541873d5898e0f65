#include "sweep_runs.hpp"

#include <Eigen/Dense>
#include <fmt/format.h>

#include <cmath>
#include <map>

#include "overrides.hpp"
#include "user_error.hpp"

namespace idapbc::runtime {

namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

std::uint64_t draw_bits(std::uint64_t seed, std::uint64_t axis, std::uint64_t sample,
                        std::uint64_t stream) {
  return splitmix64(splitmix64(splitmix64(splitmix64(seed) ^ axis) ^ sample) ^ stream);
}

double unit_interval(std::uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }

constexpr std::size_t kMaxRuns = 1000000000;

// p0 entries given, the others those of M(q0) q_dot0: q_dot0 = M(q0)^-1 p0,
// M's columns from the table's momentum of the unit velocities.
void set_initial_momentum(const idapbc_system& system,
                          const std::vector<std::pair<int, double>>& entries, RunSetup& setup) {
  const int n = system.n;
  Eigen::MatrixXd mass(n, n);
  Eigen::VectorXd p(n), column(n), unit = Eigen::VectorXd::Zero(n);
  system.momentum(setup.q0.data(), setup.q_dot0.data(), setup.prm.data(), p.data());
  for (int i = 0; i < n; ++i) {
    unit.setZero();
    unit[i] = 1;
    system.momentum(setup.q0.data(), unit.data(), setup.prm.data(), column.data());
    mass.col(i) = column;
  }
  for (const auto& [i, value] : entries) p[i] = value;
  const Eigen::VectorXd q_dot = mass.partialPivLu().solve(p);
  if (!q_dot.allFinite()) throw UserError("p0: M(q0) is singular at this q0");
  setup.q_dot0.assign(q_dot.data(), q_dot.data() + n);
}

}  // namespace

double uniform_draw(std::uint64_t seed, int axis, int sample) {
  return unit_interval(
      draw_bits(seed, static_cast<std::uint64_t>(axis), static_cast<std::uint64_t>(sample), 0));
}

double normal_draw(std::uint64_t seed, int axis, int sample) {
  const double u1 = 1 - uniform_draw(seed, axis, sample);  // (0, 1]: log is finite
  const double u2 = unit_interval(
      draw_bits(seed, static_cast<std::uint64_t>(axis), static_cast<std::uint64_t>(sample), 1));
  return std::sqrt(-2 * std::log(u1)) * std::cos(2 * M_PI * u2);
}

RunEnumeration::RunEnumeration(const SweepPlan& plan) : plan_(plan) {
  const auto times = [this](std::size_t factor) {
    if (factor == 0 || size_ > kMaxRuns / factor)
      throw UserError(fmt::format("a sweep of more than {} runs", kMaxRuns));
    size_ *= factor;
  };
  for (const Axis& axis : plan.axes)
    if (!axis.sampled()) times(static_cast<std::size_t>(std::max(axis.size(), 0)));
  times(static_cast<std::size_t>(std::max(plan.samples, 1)));
  times(plan.controllers.size());
}

RunPoint RunEnumeration::point(std::size_t index) const {
  RunPoint p;
  p.index = index;
  std::size_t rest = index;
  p.controller = static_cast<int>(rest % plan_.controllers.size());
  rest /= plan_.controllers.size();
  const std::size_t samples = static_cast<std::size_t>(std::max(plan_.samples, 1));
  p.sample = plan_.samples > 0 ? static_cast<int>(rest % samples) : -1;
  rest /= samples;
  const std::size_t n = plan_.axes.size();
  p.values.assign(n, 0);
  p.positions.assign(n, 0);
  // The last product axis varies fastest: peel them off from the back.
  for (std::size_t a = n; a-- > 0;) {
    const Axis& axis = plan_.axes[a];
    if (axis.sampled()) continue;
    const auto size = static_cast<std::size_t>(axis.size());
    p.positions[a] = static_cast<int>(rest % size);
    p.values[a] = axis.value(p.positions[a]);
    rest /= size;
  }
  for (std::size_t a = 0; a < n; ++a) {
    const Axis& axis = plan_.axes[a];
    if (!axis.sampled()) continue;
    p.positions[a] = p.sample;
    const int id = static_cast<int>(a);
    p.values[a] = axis.kind == AxisKind::Uniform
                      ? axis.a + (axis.b - axis.a) * uniform_draw(plan_.seed, id, p.sample)
                      : axis.a + axis.b * normal_draw(plan_.seed, id, p.sample);
  }
  return p;
}

RunSetup run_setup(const idapbc_system& system, const SweepPlan& plan, const RunSetup& base,
                   const RunPoint& point) {
  RunSetup setup = base;
  const SweepController& controller = plan.controllers[static_cast<std::size_t>(point.controller)];
  if (controller.controller == Controller::Adaptive) setup.law = controller.law;
  // Entries of one vector go into one assignment of the whole vector.
  std::map<std::string, std::vector<double>> vectors;
  std::vector<std::string> assignments;
  std::vector<std::pair<int, double>> momenta;  // p0 entries, applied last
  for (std::size_t a = 0; a < plan.axes.size(); ++a) {
    const std::string& name = plan.axes[a].name;
    const auto entry = vector_entry(name);
    if (entry && entry->first == "p0") {
      momenta.emplace_back(entry->second, point.values[a]);
      continue;
    }
    if (!entry) {
      assignments.push_back(fmt::format("{}={}", name, point.values[a]));
      continue;
    }
    auto [it, fresh] = vectors.try_emplace(entry->first);
    if (fresh) {
      const std::string& v = entry->first;
      if (v == "q0")
        it->second = setup.q0;
      else if (v == "q_dot0")
        it->second = setup.q_dot0;
      else if (v == "beta_hat0")
        it->second = setup.beta_hat0;
      else if (v == "beta_true")
        it->second = setup.beta_true;
      else
        for (int i = 0; i < system.k; ++i) it->second.push_back(setup.prm[gamma_index(system, i)]);
    }
    it->second.at(static_cast<std::size_t>(entry->second)) = point.values[a];
  }
  for (const auto& [name, values] : vectors) {
    std::string text;
    for (double x : values) text += fmt::format("{}{}", text.empty() ? "" : ",", x);
    assignments.push_back(name + "=" + text);
  }
  apply_overrides(system, assignments, setup);
  if (!momenta.empty()) set_initial_momentum(system, momenta, setup);
  for (int i : plan.positive_prm)
    if (!(setup.prm[static_cast<std::size_t>(i)] > 0))
      throw UserError(fmt::format("{} must be positive, got {}", system.prm_info[i].name,
                                  setup.prm[static_cast<std::size_t>(i)]));
  validate_setup(system, setup);
  return setup;
}

}  // namespace idapbc::runtime
