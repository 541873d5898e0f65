// Double literals for generated code.
#pragma once

#include <string>

namespace idapbc {

/// Shortest round-trip, locale-independent double literal that is always a
/// valid C/C++ double literal: 2 -> "2.0", 0.1 -> "0.1", 1e-300 -> "1e-300",
/// -0.0 -> "-0.0", 6.02214076e23 -> "6.02214076e+23". Parsing the result with
/// std::strtod gives back `x` bit for bit. Throws CodegenError on inf and nan.
std::string format_double(double x);

/// The same for a float literal with its suffix: 0.5f, 1.41421354f, 1e-30f.
/// Parsing it with std::strtof gives back `x` bit for bit.
std::string format_float(float x);

}  // namespace idapbc
