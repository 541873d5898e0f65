// `--set NAME=VALUE`: change any number of a run's setup from the command line.
#pragma once

#include <string>
#include <vector>

#include "run_setup.hpp"
#include "system_abi.h"

namespace idapbc::runtime {

/// Applies "NAME=VALUE" assignments to `setup`, in order. NAME is an entry of
/// prm by its prm_info name (parameters, gains, "gamma1".."gammak"), one of
/// the vectors q0, q_dot0, beta_hat0, beta_true, gamma (comma-separated
/// values), t_end, or a hardware setting of hardware_rules.hpp (rate,
/// encoder_counts, ..., u_max, du_max; a parameter or gain of the same name
/// takes precedence). Values are decimal literals ("0.5", "-2", "1e-310";
/// not "0x10", "inf" or "nan"). Throws UserError on a missing
/// '=', an unknown name (the message lists the valid ones), a value that is
/// not a number, a vector of the wrong length, or a number set twice ("kv"
/// twice, or "gamma" and "gamma2").
void apply_overrides(const idapbc_system& system, const std::vector<std::string>& assignments,
                     RunSetup& setup);

/// The names apply_overrides accepts, in the order its error message lists them.
std::vector<std::string> override_names(const idapbc_system& system);

}  // namespace idapbc::runtime
