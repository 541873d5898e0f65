// Rules for the names a user chooses in a spec (system, coordinates, momenta,
// parameters, gains, inputs, uncertain parameters, scenarios). Names reach
// GiNaC's parser and, through the emitter's tables, generated C++; they must
// be plain identifiers that collide with nothing.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace idapbc {

/// The longest name a spec may choose. Names become file and directory names
/// (`<name>_system.cpp`, `lib<name>.so`, the cache entry, `phase_<q>.png`),
/// and 64 bytes fit every file system's name limit with room for the affixes.
inline constexpr std::size_t kMaxNameLength = 64;

/// True when `s` is an ASCII C++ identifier: [A-Za-z_][A-Za-z0-9_]*.
bool is_cpp_identifier(std::string_view s);

/// True when `s` is a C or C++ keyword (C++20 and C23, alternative tokens
/// included), a name the generated code uses (q, p, q_dot, prm, u, std, ...),
/// a name GiNaC's parser gives a meaning to (its functions, pi, Pi, I,
/// Euler, Catalan, Digits), or a macro name (is_macro_name).
bool is_reserved_word(std::string_view s);

/// True when `s` is an object-like macro that gcc or clang predefine on some
/// target (linux, unix, i386, sparc, ...) or that the headers the generated
/// code includes define (NAN, HUGE_VAL, EOF, ...): see
/// scripts/gen-macro-names.sh, which obtained the list from the compilers.
bool is_macro_name(std::string_view s);

/// Every name is_macro_name accepts (for the tests).
std::vector<std::string_view> macro_names();

/// What a user-chosen name is used for, which decides the words it must avoid.
enum class NameUse {
  Symbol,  ///< becomes a symbol of the expressions: avoids every reserved word
  Input,   ///< names a column of G only: it never enters an expression, so it
           ///< may reuse the generated-code names (the reference spec's "u")
};

/// Why `name` cannot be chosen by the user, or "" when it can: it must match
/// [A-Za-z][A-Za-z0-9_]*, have at most kMaxNameLength characters, contain no
/// "__" (reserved in C++) and not be a
/// reserved word (the generated-code names are allowed for NameUse::Input).
std::string name_problem(std::string_view name, NameUse use = NameUse::Symbol);

/// Every name taken in one spec, user-chosen or derived (q1_dot, beta1_hat),
/// so that no two things share a name.
class NameRegistry {
 public:
  /// Records `name` as belonging to `owner` (e.g. "a parameter", "the velocity
  /// of coordinate 'q1'"). Returns the earlier owner when the name is taken.
  std::optional<std::string> claim(const std::string& name, const std::string& owner);

 private:
  std::map<std::string, std::string> owners_;
};

}  // namespace idapbc
