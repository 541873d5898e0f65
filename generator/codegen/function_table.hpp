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

/// A call from a composed function to one defined before it in the table.
/// The callee's outputs are fresh symbols that the caller's code reads, so
/// u_star is u_es + u_di + compensation and u_es is printed once.
struct Call {
  std::string function;           ///< the callee's name, e.g. "u_es"
  std::string result;             ///< the local that holds what it returns, e.g. "shaping"
  std::vector<std::string> args;  ///< the caller's inputs ("q", "p") or earlier results, in order
  std::vector<FunctionOutput> outputs;  ///< the callee's outputs, every entry a symbol
  std::string result_type;        ///< the callee's struct, when it has several outputs
};

struct FunctionSpec {
  std::string name;       ///< e.g. "u_es"
  std::string brief;      ///< one line: what it computes
  std::string equation;   ///< the formula it implements, with its section of docs/mathematics.md
  std::vector<Arg> args;
  std::vector<FunctionOutput> outputs;  ///< one output: returned; several: a struct
  std::string result_type;  ///< struct name when several outputs, e.g. "AdaptiveStep"
  bool plant = false;       ///< belongs to the plant header, not the controller
  /// Composed functions: the calls their body makes first, and per output
  /// what the body computes from the calls' results (equal to `value`, which
  /// the tests compare the code with). Empty: the body computes `value`.
  std::vector<Call> calls = {};
  std::vector<GiNaC::matrix> code = {};
};

/// Every function of docs/mathematics.md for this system, in a stable order.
std::vector<FunctionSpec> function_table(const Verification& verification);

}  // namespace idapbc
