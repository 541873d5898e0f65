// A FunctionSpec as the pieces a template needs in one target language:
// signature, return type and the straight-line statements of the body.
#pragma once

#include <string>
#include <vector>

#include "codegen/function_table.hpp"
#include "codegen/generate.hpp"
#include "emit/straight_line.hpp"

namespace idapbc {

struct RenderedFunction {
  std::string name;         ///< C++ name, e.g. "u_es"
  std::string cname;        ///< C name, e.g. "ball_and_beam_u_es"
  std::string brief, equation;
  std::string return_type;
  std::string signature;    ///< parameter list without parentheses
  std::vector<std::string> statements;
};

/// A result struct (C++ only) for a function with several outputs.
struct RenderedStruct {
  std::string type, function;
  std::vector<std::pair<std::string, std::string>> fields;  ///< (type, name)
};

/// Symbol -> code text for one target (q1 -> "q[0]", L -> "prm.L" / "prm->L").
NameTable name_table(const SymbolicModel& model, Target target);

/// The local that holds an inverse of the structured derivation: "M_inv"
/// (M's) or "M_d_inv".
std::string inverse_variable(const SymbolicModel& model, const InverseSymbols& inverse);

/// Statements that compute every inverse `values` use (structured
/// derivation): the matrix's entries with CSE, then a Cholesky solve
/// (C++: Eigen's fixed-size LLT; C: <system>_spd_inverse of the .c file).
std::vector<std::string> inverse_prelude(const SymbolicModel& model,
                                         const std::vector<GiNaC::ex>& values,
                                         const std::string& system, Target target, bool cse,
                                         Precision precision = Precision::Double);

/// The printer's language for a target: C++, C99, or C99 in float.
Language language_of(Target target, Precision precision);

RenderedFunction render_function(const FunctionSpec& f, const SymbolicModel& model,
                                 const std::string& system, Target target, bool cse,
                                 Precision precision = Precision::Double);
RenderedStruct render_struct(const FunctionSpec& f);

}  // namespace idapbc
