// `idapbc sweep`: what a sweep runs. A plan is a product of axes (grids and
// lists of values of any name `--set` takes, or of one entry of its vectors,
// "q0[2]"), a number of random samples (uniform or normal draws of further
// names, one draw per sample index), and the controllers to compare. Its
// canonical text names it: the plan hash that a result folder is tied to.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "integrate.hpp"
#include "run_setup.hpp"
#include "system_abi.h"

namespace idapbc::runtime {

/// How an axis takes its values.
enum class AxisKind {
  Grid,     ///< `points` values evenly spaced from `a` to `b` (both included)
  List,     ///< `values`, in order
  Uniform,  ///< a draw from U[a, b) per sample
  Normal    ///< a draw from N(a, b^2) per sample (a = mean, b = standard deviation)
};

/// "grid", "list", "uniform", "normal".
const char* axis_kind_name(AxisKind kind);

/// One swept name.
struct Axis {
  /// as `--set` takes it ("kv", "t_end"), or "VECTOR[i]" (1-based) of q0,
  /// q_dot0, beta_hat0, beta_true, gamma, or of the initial momentum p0
  std::string name;
  AxisKind kind = AxisKind::Grid;
  double a = 0, b = 0;         ///< grid: from, to; uniform: low, high; normal: mean, sd
  int points = 0;              ///< grid
  std::vector<double> values;  ///< list

  bool sampled() const { return kind == AxisKind::Uniform || kind == AxisKind::Normal; }
  /// Number of values of a product axis (grid or list).
  int size() const { return kind == AxisKind::List ? static_cast<int>(values.size()) : points; }
  /// Value `i` of a product axis; the last grid point is `b` exactly.
  double value(int i) const;
};

/// One controller of a sweep: the standard one, or the adaptive one with a law.
struct SweepController {
  Controller controller = Controller::Standard;
  int law = IDAPBC_LAW_PAPER;  ///< for the adaptive controller
};

/// "standard", "paper" or "matched".
std::string sweep_controller_name(const SweepController& c);
/// The inverse; throws UserError for another name.
SweepController parse_sweep_controller(const std::string& name);

/// A whole sweep, independent of how it is run (threads, shards, ranks).
struct SweepPlan {
  std::string scenario;          ///< empty: the system's only scenario
  std::vector<std::string> set;  ///< "NAME=VALUE" applied to every run first
  /// A scenario's own hardware keys as "NAME=VALUE", applied before `set`.
  std::vector<std::string> scenario_hardware;
  std::vector<Axis> axes;                    ///< product axes and sampled axes, in order
  int samples = 0;                           ///< draws of the sampled axes (0: none)
  std::uint64_t seed = 1;                    ///< of the draws
  std::vector<SweepController> controllers;  ///< innermost axis
  double tolerance = 1e-3;                   ///< converged: reached t_end with |q(T) - q*| <= this
  IntegrationOptions integration;
  /// prm indices of parameters declared positive (a drawn value <= 0 is an
  /// invalid run, not a crash).
  std::vector<int> positive_prm;
};

/// The base setup every run of `plan` starts from: the scenario after the
/// plan's hardware keys and `set`. Throws UserError for a bad name or value.
RunSetup plan_base_setup(const idapbc_system& system, const SweepPlan& plan);

/// Checks the plan against the system before anything runs: at least one
/// controller, a grid of at least one point, an empty range (a grid with
/// from == to and more than one point, a uniform range of zero width, a
/// normal sd <= 0), samples for sampled axes (and no samples without them),
/// each name once and known to `--set` (the message is apply_overrides'),
/// and the integration options. Throws UserError naming the axis.
void validate_plan(const idapbc_system& system, const SweepPlan& plan);

/// The plan as canonical JSON (every field, numbers in shortest round-trip
/// form), with the system's name and spec hash: two plans are the same sweep
/// exactly when these are equal.
nlohmann::json plan_json(const idapbc_system& system, const SweepPlan& plan);

/// 16 hex digits: FNV-1a of plan_json's text.
std::string plan_hash(const idapbc_system& system, const SweepPlan& plan);

/// Splits "VECTOR[i]" into its vector name and 0-based index; nothing for a
/// plain name. Throws UserError for a malformed index ("q0[0]", "q0[x]").
std::optional<std::pair<std::string, int>> vector_entry(const std::string& name);

}  // namespace idapbc::runtime
