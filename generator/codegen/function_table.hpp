// What a generated controller contains, independent of the target language:
// a list of functions, each with its inputs, its outputs as symbolic matrices
// and the documentation that says which equation it implements.
#pragma once

#include <string>
#include <vector>

#include "check/verification.hpp"

namespace idapbc {

/// The inputs a generated function may take, in signature order.
enum class Arg { Q, QDot, QDdot, P, BetaHat, Beta };

/// One named output of a function (a scalar is a 1 x 1 matrix).
struct FunctionOutput {
  std::string name;       ///< field name in a result struct, e.g. "U1"
  std::string shape;      ///< "scalar", "n", "m", "k", "nn", "nm", "mn", "kn"
  GiNaC::matrix value;
};

struct FunctionSpec {
  std::string name;       ///< e.g. "u_es"
  std::string brief;      ///< one line: what it computes
  std::string equation;   ///< the formula it implements, with its section of docs/mathematics.md
  std::vector<Arg> args;
  std::vector<FunctionOutput> outputs;  ///< one output: returned; several: a struct
  std::string result_type;  ///< struct name when several outputs, e.g. "AdaptiveStep"
  bool plant = false;       ///< belongs to the plant header, not the controller
};

/// Every function of docs/mathematics.md for this system, in a stable order.
std::vector<FunctionSpec> function_table(const Verification& verification);

}  // namespace idapbc
