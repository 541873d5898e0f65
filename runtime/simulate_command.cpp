#include "simulate_command.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "csv_output.hpp"
#include "output_file.hpp"
#include "overrides.hpp"
#include "plots.hpp"
#include "progress.hpp"
#include "result_dir.hpp"
#include "run_budget.hpp"
#include "run_setup.hpp"
#include "summary.hpp"
#include "user_error.hpp"

namespace idapbc::runtime {

namespace fs = std::filesystem;

namespace {

std::vector<int> selected_scenarios(const idapbc_system& system, const SimulateOptions& options) {
  std::vector<int> indices;
  if (options.all) {
    for (int i = 0; i < system.n_scenarios; ++i) indices.push_back(i);
  } else if (!options.scenario.empty()) {
    indices.push_back(find_scenario(system, options.scenario));
  } else if (system.n_scenarios == 1) {
    indices.push_back(0);
  } else {
    std::vector<std::string> names;
    for (int i = 0; i < system.n_scenarios; ++i) names.emplace_back(system.scenarios[i].name);
    throw UserError(fmt::format("{} has {} scenarios: choose one of {}, or all",
                                            system.name, system.n_scenarios, fmt::join(names, ", ")));
  }
  if (indices.empty()) throw UserError(fmt::format("{} has no scenarios", system.name));
  return indices;
}

std::vector<Controller> selected_controllers(ControllerSelection selection) {
  switch (selection) {
    case ControllerSelection::Adaptive: return {Controller::Adaptive};
    case ControllerSelection::Standard: return {Controller::Standard};
    case ControllerSelection::Both: break;
  }
  return {Controller::Adaptive, Controller::Standard};
}

RunSetup prepared_setup(const idapbc_system& system, int index, const SimulateOptions& options) {
  RunSetup setup = scenario_setup(system, index);
  if (options.law) setup.law = *options.law;
  if (const auto it = options.scenario_hardware.find(setup.scenario);
      it != options.scenario_hardware.end())
    apply_overrides(system, it->second, setup);
  apply_overrides(system, options.set, setup);
  validate_setup(system, setup);
  validate_hardware(system, setup.hardware, run_integration(options.integration, setup).rate_hz);
  return setup;
}

void write_text(const fs::path& path, const std::string& text) { write_output_file(path, text); }

}  // namespace

int parse_law(const std::string& name) {
  if (name == "paper") return IDAPBC_LAW_PAPER;
  if (name == "matched") return IDAPBC_LAW_MATCHED;
  throw UserError(fmt::format("unknown law '{}' (expected paper or matched)", name));
}

ControllerSelection parse_controller_selection(const std::string& name) {
  if (name == "both") return ControllerSelection::Both;
  if (name == "adaptive") return ControllerSelection::Adaptive;
  if (name == "standard") return ControllerSelection::Standard;
  throw UserError(
      fmt::format("unknown controller '{}' (expected adaptive, standard or both)", name));
}

ScenarioRuns simulate_scenario(const idapbc_system& system, int index,
                               const SimulateOptions& options) {
  RunSetup setup = prepared_setup(system, index, options);
  ScenarioRuns runs{setup, run_integration(options.integration, setup), options.set, {}, {}};
  for (Controller controller : selected_controllers(options.controllers)) {
    runs.runs.push_back(simulate(system, runs.setup, controller, options.integration));
    if (runs.setup.hardware.firmware()) {
      runs.exact_runs.push_back(
          simulate(system, exact_loop_setup(runs.setup), controller, options.integration));
      runs.exact_runs.back().reference = true;
    }
  }
  return runs;
}

int run_simulate(const idapbc_system& system, const SimulateOptions& options, std::ostream& out,
                 std::ostream& err) {
  const std::vector<int> indices = selected_scenarios(system, options);
  const std::vector<Controller> controllers = selected_controllers(options.controllers);
  // Check every scenario's options, the size of the work and the output
  // folders before the first run writes anything.
  validate_integration_options(options.integration);
  std::vector<RunSetup> setups;
  for (int index : indices) setups.push_back(prepared_setup(system, index, options));
  if (!options.force)
    if (const std::string problem = budget_problem(estimate_work(
            system, setups, static_cast<int>(controllers.size()), options.integration));
        !problem.empty())
      throw UserError(problem);
  const fs::path system_dir =
      options.out_dir.empty() ? fs::path("results") / system.name : fs::path(options.out_dir);
  std::vector<fs::path> dirs;
  for (const RunSetup& setup : setups) {
    dirs.push_back(options.all || options.out_dir.empty() ? system_dir / setup.scenario
                                                          : fs::path(options.out_dir));
    check_replaceable(dirs.back());
  }

  std::vector<ScenarioRuns> all_runs;
  bool all_ok = true;
  for (std::size_t s = 0; s < setups.size(); ++s) {
    ResultDir result(dirs[s]);
    ScenarioRuns runs{setups[s], run_integration(options.integration, setups[s]), options.set, {},
                      {}};
    const bool firmware = runs.setup.hardware.firmware();
    if (firmware)
      out << fmt::format("{} hardware: {:g} Hz; {}\n", runs.setup.scenario,
                         runs.integration.rate_hz, hardware_text(system, runs.setup.hardware));
    // One run of `controller` on `setup`, streamed into its CSV file.
    const auto run_one = [&](const RunSetup& setup, Controller controller, bool reference) {
      const std::string label = fmt::format("{}{}", controller_name(controller),
                                            reference ? ".exact" : "");
      const fs::path part = result.staging() / (label + ".csv.part");
      CsvWriter csv(part, RowLayout(system, setup.hardware.firmware()).column_names(system));
      RunResult run = [&] {
        ProgressLine progress(err, options.progress,
                              fmt::format("{} {}", setup.scenario, label), setup.t_end);
        return simulate(system, setup, controller, options.integration, csv,
                        [&progress](double t) { progress.update(t); });
      }();
      run.reference = reference;
      csv.close();
      const std::string name = run_csv_name(run);
      fs::rename(part, result.staging() / name);
      out << run_summary_line(system, runs, run) << "\n  -> "
          << (result.destination() / name).string() << "\n";
      all_ok = all_ok && !run.integration.failed;
      return run;
    };
    for (Controller controller : controllers) {
      runs.runs.push_back(run_one(runs.setup, controller, false));
      if (firmware) runs.exact_runs.push_back(run_one(exact_loop_setup(runs.setup), controller, true));
    }
    write_text(result.staging() / "summary.json", summary_json(system, runs).dump(2) + "\n");
    if (options.plot)
      plot_scenario(system, runs, result.staging(), err, "gnuplot", result.destination());
    result.commit();
    all_runs.push_back(std::move(runs));
  }
  if (options.all) {
    const fs::path md = system_dir / "summary.md";
    write_text(md, summary_markdown(system, all_runs));
    out << "summary: " << md.string() << "\n";
  }
  return all_ok ? 0 : 1;
}

}  // namespace idapbc::runtime
