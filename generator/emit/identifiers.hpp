// Validating identifiers that appear in generated code.
#pragma once

#include <string>

namespace idapbc {

/// True when `name` can be declared in both C99 and C++ (up to C++20) code without
/// clashing with the language: it matches [A-Za-z_][A-Za-z0-9_]*, is not a
/// keyword or alternative operator token of either language, and is not a
/// reserved identifier (containing "__", or "_" followed by an upper-case
/// letter).
bool is_c_identifier(const std::string& name);

}  // namespace idapbc
