#include "summary.hpp"

#include <fmt/format.h>

#include <cmath>

#include "csv_output.hpp"
#include "hardware_options.hpp"

namespace idapbc::runtime {

namespace {

using nlohmann::json;

// Named values, e.g. {"q1": 0, "q2": 1.6}.
json named(const idapbc_named* names, const std::vector<double>& values) {
  json object = json::object();
  for (std::size_t i = 0; i < values.size(); ++i) object[names[i].name] = values[i];
  return object;
}

std::string controller_title(const RunSetup& setup, Controller controller) {
  return controller == Controller::Adaptive
             ? fmt::format("adaptive ({} law)", law_name(setup.law))
             : std::string("standard");
}

// The controller, and which loop when a scenario runs the firmware loop.
std::string run_title(const RunSetup& setup, const RunResult& run) {
  const std::string title = controller_title(setup, run.controller);
  if (run.firmware) return title + ", firmware loop";
  if (run.reference) return title + ", exact loop";
  return title;
}

bool has_hardware(const RunSetup& setup) {
  return setup.hardware.rate_hz || setup.hardware.firmware();
}

std::string number(double x) { return std::isnan(x) ? "n/a" : fmt::format("{:.3g}", x); }

std::string seconds(double t) { return std::isnan(t) ? "not settled" : fmt::format("{:.3g} s", t); }

// "failed at t = 3.96 s", or "failed at t = 0" for a run that could
// not even evaluate its initial state (e.g. a singular loop at t = 0).
std::string failed_text(const char* word, const Integration& integration, const RunMetrics& m) {
  if (integration.rows == 0) return fmt::format("{} at t = 0", word);
  return fmt::format("{} at t = {} s", word, number(m.t_final));
}

std::string with_unit(double x, const char* unit) {
  return *unit ? fmt::format("{} {}", number(x), unit) : number(x);
}

json run_json(const idapbc_system& system, const RunResult& run) {
  const Integration& integration = run.integration;
  const RunMetrics& m = run.metrics;
  json coordinates = json::object();
  for (int i = 0; i < system.n; ++i) {
    const CoordinateMetrics& c = m.coordinates[i];
    coordinates[system.coordinates[i].name] = {
        {"settling_time", c.settling.time},   {"settling_band", c.settling.band},
        {"band_basis", band_basis_name(c.settling.basis)},
        {"peak_deviation", c.peak_deviation}, {"overshoot", c.overshoot},
        {"overshoot_percent", c.overshoot_percent}, {"final_error", c.final_error}};
  }
  json inputs = json::object();
  for (int j = 0; j < system.m; ++j)
    inputs[system.inputs[j].name] = {{"peak_abs", m.inputs[j].peak_abs},
                                     {"integral_square", m.inputs[j].integral_square}};
  json result = {{"status", integration.failed ? "failed" : "ok"},
                 {"csv", run_csv_name(run)},
                 {"rows", integration.rows},
                 {"t_final", m.t_final},
                 {"wall_seconds", m.wall_seconds},
                 {"integrator",
                  {{"steps", integration.steps},
                   {"rhs_evaluations", integration.rhs_evaluations},
                   {"jacobian_evaluations", integration.jacobian_evaluations},
                   {"jacobian", integration.jacobian_evaluations == 0 ? "none"
                                : integration.analytic_jacobian ? "generated"
                                                                : "finite differences"}}},
                 {"coordinates", coordinates},
                 {"inputs", inputs},
                 {"final_error", m.final_error},
                 {"final_beta_hat", named(system.uncertain, m.final_beta_hat)},
                 {"max_dHd_star_dt_measured", m.max_dHd_star_dt},
                 {"t_max_dHd_star_dt", m.t_max_dHd_star_dt},
                 {"max_dHd_star_dt_prediction_error", m.max_prediction_error}};
  if (integration.failed) result["failure"] = integration.failure;
  return result;
}

// Escapes what would end a markdown table cell.
std::string cell(const std::string& text) {
  std::string escaped;
  for (char c : text) {
    if (c == '|') escaped += '\\';
    escaped += c == '\n' ? ' ' : c;
  }
  return escaped;
}

// The claims of `scenario` about `controller` ("adaptive: ..."), prefix dropped.
std::vector<std::string> claims_about(const idapbc_system& system, const std::string& scenario,
                                      Controller controller) {
  std::vector<std::string> claims;
  for (int s = 0; s < system.n_scenarios; ++s) {
    if (scenario != system.scenarios[s].name) continue;
    for (int c = 0; c < system.scenarios[s].n_claims; ++c) {
      const std::string claim = system.scenarios[s].claims[c];
      const std::string own = fmt::format("{}:", controller_name(controller));
      const std::string other =
          fmt::format("{}:", controller_name(controller == Controller::Adaptive
                                                 ? Controller::Standard
                                                 : Controller::Adaptive));
      if (claim.rfind(own, 0) == 0)
        claims.push_back(claim.substr(claim.find_first_not_of(' ', own.size())));
      else if (claim.rfind(other, 0) != 0)
        claims.push_back(claim);
    }
  }
  return claims;
}

std::string join(const std::vector<std::string>& parts, const char* separator) {
  std::string text;
  for (const std::string& part : parts) text += (text.empty() ? "" : separator) + part;
  return text;
}

// Each run, its exact-loop run right after it.
std::vector<const RunResult*> listed_runs(const ScenarioRuns& s) {
  std::vector<const RunResult*> listed;
  for (const RunResult& run : s.runs) {
    listed.push_back(&run);
    for (const RunResult& exact : s.exact_runs)
      if (exact.controller == run.controller) listed.push_back(&exact);
  }
  return listed;
}

std::string integration_text(const IntegrationOptions& o) {
  return fmt::format("{} with dense output, rtol {:g}, atol {:g}, output every {:g} s, {}",
                     integrator_name(o.method), o.rtol, o.atol, o.dt,
                     o.rate_hz > 0 ? fmt::format("controller sampled at {:g} Hz (zero-order hold)",
                                                 o.rate_hz)
                                   : std::string("continuous control"));
}

}  // namespace

json summary_json(const idapbc_system& system, const ScenarioRuns& runs) {
  const RunSetup& setup = runs.setup;
  json controllers = json::object();
  for (const RunResult& run : runs.runs)
    controllers[controller_name(run.controller)] = run_json(system, run);
  // What the exact loop would have done, beside each firmware run.
  for (const RunResult& run : runs.exact_runs)
    controllers[controller_name(run.controller)]["exact_loop"] = run_json(system, run);
  json claims = json::array();
  for (int s = 0; s < system.n_scenarios; ++s)
    if (setup.scenario == system.scenarios[s].name)
      for (int c = 0; c < system.scenarios[s].n_claims; ++c)
        claims.push_back(system.scenarios[s].claims[c]);
  json summary = {
      {"system", system.name},
      {"system_title", system.title},
      {"spec_hash", system.spec_hash},
      {"generator_version", system.generator_version},
      {"scenario", setup.scenario},
      {"title", setup.title},
      {"law", law_name(setup.law)},
      {"overrides", runs.overrides},
      {"integration",
       {{"method", integrator_name(runs.integration.method)},
        {"rtol", runs.integration.rtol},
        {"atol", runs.integration.atol},
        {"dt", runs.integration.dt},
        {"rate_hz", runs.integration.rate_hz}}},
      {"t_end", setup.t_end},
      {"prm", named(system.prm_info, setup.prm)},
      {"q0", named(system.coordinates, setup.q0)},
      {"q_dot0", named(system.coordinates, setup.q_dot0)},
      {"beta_hat0", named(system.uncertain, setup.beta_hat0)},
      {"beta_true", named(system.uncertain, setup.beta_true)},
      {"q_star", named(system.coordinates, std::vector<double>(system.q_star,
                                                               system.q_star + system.n))},
      {"claims", claims},
      {"controllers", controllers},
  };
  if (has_hardware(setup)) summary["hardware"] = hardware_json(system, setup.hardware);
  return summary;
}

std::string summary_markdown(const idapbc_system& system,
                             const std::vector<ScenarioRuns>& scenarios) {
  std::string md = fmt::format("# {}: simulation summary\n\n", system.title);
  md += "Measured by the idapbc runtime; metric definitions in docs/metrics.md. Settling\n"
        "times are 2% settling times; \"not settled\" means still outside the band at the end.\n\n";
  for (const ScenarioRuns& s : scenarios) {
    md += fmt::format("- **{}**: {}. Law {}; {}", s.setup.scenario, cell(s.setup.title),
                      law_name(s.setup.law), integration_text(s.integration));
    md += s.overrides.empty() ? "" : fmt::format("; overrides: `{}`", join(s.overrides, " "));
    md += s.setup.hardware.firmware()
              ? fmt::format("; hardware: {}.\n", cell(hardware_text(system, s.setup.hardware)))
              : ".\n";
  }

  std::string header = "\n| scenario | controller | status |";
  std::string rule = "\n|---|---|---|";
  for (int i = 0; i < system.n; ++i) {
    header += fmt::format(" settling {} |", system.coordinates[i].name);
    rule += "---|";
  }
  for (int j = 0; j < system.m; ++j) {
    const std::string unit = *system.inputs[j].unit ? fmt::format(" [{}]", system.inputs[j].unit) : "";
    header += fmt::format(" peak \\|{}\\|{} | integral {}^2 dt |", system.inputs[j].name, unit,
                          system.inputs[j].name);
    rule += "---|---|";
  }
  header += " final \\|q - q*\\| | max measured dH_d*/dt | claims |";
  rule += "---|---|---|";
  md += header + rule + "\n";

  std::string failures;
  for (const ScenarioRuns& s : scenarios)
    for (const RunResult* run_ptr : listed_runs(s)) {
      const RunResult& run = *run_ptr;
      const RunMetrics& m = run.metrics;
      const Integration& integration = run.integration;
      md += fmt::format("| {} | {} | {} |", s.setup.scenario, run_title(s.setup, run),
                        integration.failed ? failed_text("failed", integration, m)
                                           : std::string("ok"));
      for (const CoordinateMetrics& c : m.coordinates) md += fmt::format(" {} |", seconds(c.settling.time));
      for (const InputMetrics& u : m.inputs)
        md += fmt::format(" {} | {} |", number(u.peak_abs), number(u.integral_square));
      md += fmt::format(" {} | {} | {} |\n", number(m.final_error), number(m.max_dHd_star_dt),
                        cell(join(claims_about(system, s.setup.scenario, run.controller), "; ")));
      if (integration.failed)
        failures += fmt::format("- {} {}: {}\n", s.setup.scenario,
                                run.firmware || run.reference ? run_title(s.setup, run)
                                                              : controller_name(run.controller),
                                integration.failure);
    }
  if (!failures.empty()) md += "\nRuns that stopped before t_end:\n\n" + failures;
  return md;
}

std::string run_summary_line(const idapbc_system& system, const ScenarioRuns& runs,
                             const RunResult& run) {
  const RunMetrics& m = run.metrics;
  const Integration& integration = run.integration;
  std::string line = fmt::format(
      "{} {}: {}, {} rows in {:.3g} ms", runs.setup.scenario, run_title(runs.setup, run),
      integration.failed ? failed_text("FAILED", integration, m) : std::string("ok"),
      integration.rows, 1e3 * m.wall_seconds);
  if (integration.rows > 0) {
    std::vector<std::string> settling;
    for (int i = 0; i < system.n; ++i)
      settling.push_back(fmt::format("{} {}", system.coordinates[i].name,
                                     seconds(m.coordinates[i].settling.time)));
    line += fmt::format("; 2% settling {}", join(settling, ", "));
    for (int j = 0; j < system.m; ++j)
      line += fmt::format("; peak |{}| {}", system.inputs[j].name,
                          with_unit(m.inputs[j].peak_abs, system.inputs[j].unit));
    line += fmt::format("; |q(T) - q*| {}; max dH_d*/dt {}", number(m.final_error),
                        number(m.max_dHd_star_dt));
    // The rest of the summary on a second line, so the first stays scannable.
    std::vector<std::string> more;
    for (int j = 0; j < system.m; ++j)
      more.push_back(fmt::format("integral {}^2 dt {}", system.inputs[j].name,
                                 number(m.inputs[j].integral_square)));
    for (int i = 0; i < system.n; ++i)
      if (!std::isnan(m.coordinates[i].overshoot))
        more.push_back(fmt::format("overshoot {} {} ({}%)", system.coordinates[i].name,
                                   with_unit(m.coordinates[i].overshoot, system.coordinates[i].unit),
                                   number(m.coordinates[i].overshoot_percent)));
    if (run.controller == Controller::Adaptive && system.k > 0) {
      std::vector<std::string> estimates;
      for (int i = 0; i < system.k; ++i)
        estimates.push_back(fmt::format("{} {}", system.uncertain[i].name, number(m.final_beta_hat[i])));
      more.push_back("final estimates " + join(estimates, ", "));
    }
    line += "\n  " + join(more, "; ");
  }
  if (integration.failed) line += fmt::format("\n  stopped: {}", integration.failure);
  return line;
}

}  // namespace idapbc::runtime
