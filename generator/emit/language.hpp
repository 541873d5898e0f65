// What the expression printer targets and how it names the symbols it reads.
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <string>

namespace idapbc {

/// Target language of printed code: C++17 (std::sin, ...), C99 (sin, ...),
/// C99 in single precision (sinf, 0.5f: no promotion to double anywhere), or
/// Math: plain text for reports (x^2, sqrt(x), exact constants such as 1/2 and
/// sqrt(2) kept exact), in the same deterministic order as the code.
enum class Language { Cpp, C, CFloat, Math };

/// Maps each GiNaC symbol that may appear to the code text that reads it,
/// e.g. q1 -> "q[0]", L -> "prm.L" (C++) or "prm[0]" (C). Built by the caller.
/// Each text must be a primary expression: an identifier followed by any
/// number of `.member`, `->member`, `[index]` or `(index)` accessors, with
/// integer indices (the printer checks this, so a text can never change how
/// the surrounding code parses).
using NameTable = std::map<GiNaC::ex, std::string, GiNaC::ex_is_less>;

}  // namespace idapbc
