#include "spec/identifiers.hpp"

#include <algorithm>
#include <iterator>
#include <string>

#include "spec/ascii.hpp"

namespace idapbc {
namespace {

// C++20 keywords and alternative tokens, plus the C23 keywords C++ lacks
// (those starting with an underscore cannot match a user name anyway).
constexpr std::string_view kKeywords[] = {
    "alignas", "alignof", "and", "and_eq", "asm", "auto", "bitand", "bitor", "bool",
    "break", "case", "catch", "char", "char8_t", "char16_t", "char32_t", "class",
    "compl", "concept", "const", "consteval", "constexpr", "constinit", "const_cast",
    "continue", "co_await", "co_return", "co_yield", "decltype", "default", "delete",
    "do", "double", "dynamic_cast", "else", "enum", "explicit", "export", "extern",
    "false", "float", "for", "friend", "goto", "if", "inline", "int", "long",
    "mutable", "namespace", "new", "noexcept", "not", "not_eq", "nullptr",
    "operator", "or", "or_eq", "private", "protected", "public", "register",
    "reinterpret_cast", "requires", "return", "short", "signed", "sizeof", "static",
    "static_assert", "static_cast", "struct", "switch", "template", "this",
    "thread_local", "throw", "true", "try", "typedef", "typeid", "typename", "union",
    "unsigned", "using", "virtual", "void", "volatile", "wchar_t", "while", "xor",
    "xor_eq",
    // C only
    "restrict", "typeof", "typeof_unqual"};

// Names the emitted code and the runtime use for their own variables.
constexpr std::string_view kGeneratedCodeNames[] = {
    "q", "p", "q_dot", "q_ddot", "p_dot", "beta", "beta_hat", "prm",
    "u", "out", "std", "Eigen",
    // Params::gamma holds the adaptation gains: a parameter or gain named
    // gamma would be a second member of that name.
    "gamma"};

// Every function GiNaC's default reader knows (GiNaC 1.8), its parser
// literals (read as constants before the symbol table is consulted) and pi.
constexpr std::string_view kGiNaCNames[] = {
    "sec", "csc", "cot",  // read by our parser as 1/cos, 1/sin, cos/sin
    "sign",               // read by our parser as csgn
    "sin", "cos", "tan", "asin", "acos", "atan", "atan2", "sinh", "cosh", "tanh",
    "asinh", "acosh", "atanh", "exp", "log", "sqrt", "pow", "power", "abs", "csgn",
    "step", "conjugate", "real_part", "imag_part", "factorial", "binomial",
    "tgamma", "lgamma", "beta", "psi", "zeta", "zetaderiv", "eta", "Li", "Li2",
    "Li3", "G", "H", "S", "EllipticE", "EllipticK", "iterated_integral", "Order",
    "lst", "pi", "Pi", "I", "Euler", "Catalan", "Digits"};

// Object-like macros a compiler predefines (linux, unix, i386, ...) or the
// headers of the generated code define (NAN, HUGE_VAL, EOF, ...): a parameter
// named linux would be compiled as `double 1;`. kPredefinedMacros and
// kHeaderMacros, from scripts/gen-macro-names.sh.
#include "spec/macro_names.inc"

template <std::size_t N>
bool contains(const std::string_view (&words)[N], std::string_view s) {
  return std::find(std::begin(words), std::end(words), s) != std::end(words);
}

}  // namespace

bool is_cpp_identifier(std::string_view s) {
  if (s.empty() || !(is_ascii_letter(s[0]) || s[0] == '_')) return false;
  return std::all_of(s.begin(), s.end(),
                     [](char c) { return is_ascii_letter(c) || is_ascii_digit(c) || c == '_'; });
}

bool is_reserved_word(std::string_view s) {
  return contains(kKeywords, s) || contains(kGeneratedCodeNames, s) || contains(kGiNaCNames, s) ||
         is_macro_name(s);
}

bool is_macro_name(std::string_view s) {
  return contains(kPredefinedMacros, s) || contains(kHeaderMacros, s);
}

std::vector<std::string_view> macro_names() {
  std::vector<std::string_view> names(std::begin(kPredefinedMacros), std::end(kPredefinedMacros));
  names.insert(names.end(), std::begin(kHeaderMacros), std::end(kHeaderMacros));
  return names;
}

std::string name_problem(std::string_view name, NameUse use) {
  if (!is_cpp_identifier(name) || !is_ascii_letter(name[0]))
    return "a name must match [A-Za-z][A-Za-z0-9_]*";
  if (name.size() > kMaxNameLength)
    return "a name may have at most " + std::to_string(kMaxNameLength) + " characters, this one has " +
           std::to_string(name.size());
  if (name.find("__") != std::string_view::npos)
    return "names containing '__' are reserved in C++";
  if (contains(kKeywords, name)) return "'" + std::string(name) + "' is a C/C++ keyword";
  if (contains(kPredefinedMacros, name))
    return "'" + std::string(name) +
           "' is a macro that C/C++ compilers predefine";
  if (contains(kHeaderMacros, name))
    return "'" + std::string(name) +
           "' is a macro of the C/C++ headers the generated code includes";
  if (contains(kGiNaCNames, name))
    return "'" + std::string(name) + "' is a GiNaC function or constant";
  if (use == NameUse::Symbol && contains(kGeneratedCodeNames, name))
    return "'" + std::string(name) + "' is reserved for the generated code";
  return {};
}

std::optional<std::string> NameRegistry::claim(const std::string& name,
                                               const std::string& owner) {
  const auto [it, inserted] = owners_.emplace(name, owner);
  if (inserted) return std::nullopt;
  return it->second;
}

}  // namespace idapbc
