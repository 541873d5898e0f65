// `idapbc simulate --set NAME=VALUE`, checked by the spec's own rules before
// the runtime applies it: a value is read as a spec constant is (a decimal
// number or a constant expression such as "pi/2"; no hexadecimal, no inf),
// and a parameter or gain declared positive must stay > 0, exactly as in a
// scenario's `set`.
#pragma once

#include <string>
#include <vector>

#include "spec/spec.hpp"

namespace idapbc::cli {

/// The assignments with every value checked and rewritten as the shortest
/// decimal that reads back as the same double (the runtime reads them back
/// exactly). Names are left to the runtime, which knows the vectors (q0, ...).
/// Throws runtime::UserError "--set 'ASSIGNMENT': WHAT IS WRONG".
std::vector<std::string> checked_set_values(const Spec& spec,
                                            const std::vector<std::string>& assignments);

}  // namespace idapbc::cli
