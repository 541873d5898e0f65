// The numbers that define one simulation: a scenario of the system's table,
// after the user's overrides, checked before anything is integrated.
#pragma once

#include <string>
#include <vector>

#include "hardware_options.hpp"
#include "system_abi.h"

namespace idapbc::runtime {

/// Which closed loop a run simulates (docs/mathematics.md §7).
enum class Controller { Adaptive, Standard };

/// "adaptive" or "standard".
const char* controller_name(Controller controller);

/// "paper" or "matched" for IDAPBC_LAW_PAPER / IDAPBC_LAW_MATCHED.
const char* law_name(int law);

/// One scenario's initial state, parameters and true plant, ready to simulate.
struct RunSetup {
  std::string scenario;        ///< identifier, e.g. "case1"
  std::string title;           ///< for plots and summaries
  double t_end = 0;            ///< simulated time [s]
  int law = IDAPBC_LAW_PAPER;  ///< adaptive law of the adaptive controller
  std::vector<double> prm;     ///< n_prm: [parameters, gains, gamma_1..k]
  std::vector<double> q0, q_dot0;            ///< n
  std::vector<double> beta_hat0, beta_true;  ///< k
  HardwareOptions hardware;  ///< sample rate, measurement and actuation (none: the exact loop)
};

/// Scenario `index` of `system`, with the system's default adaptive law.
RunSetup scenario_setup(const idapbc_system& system, int index);

/// Index of the scenario called `name`; throws UserError naming the
/// scenarios there are.
int find_scenario(const idapbc_system& system, const std::string& name);

/// Position of gamma_i in prm (prm = [parameters, gains, gamma]).
int gamma_index(const idapbc_system& system, int i);

/// Throws UserError when `setup` cannot be simulated: wrong vector
/// sizes, t_end <= 0, a gamma_i <= 0 (Gamma must be positive definite), a
/// non-finite number, or q0 outside the domain box.
void validate_setup(const idapbc_system& system, const RunSetup& setup);

}  // namespace idapbc::runtime
