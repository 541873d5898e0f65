#include "emit/identifiers.hpp"

#include <algorithm>
#include <cctype>
#include <iterator>

namespace idapbc {
namespace {

// C99 and C++20 keywords and the C++ alternative tokens, sorted.
constexpr const char* kReserved[] = {
    "_Bool", "_Complex", "_Imaginary", "alignas", "alignof", "and", "and_eq", "asm", "auto",
    "bitand", "bitor", "bool", "break", "case", "catch", "char", "char16_t", "char32_t", "char8_t",
    "class", "co_await", "co_return", "co_yield", "compl", "concept", "const", "const_cast",
    "consteval", "constexpr", "constinit", "continue", "decltype", "default", "delete", "do",
    "double", "dynamic_cast", "else", "enum", "explicit", "export", "extern", "false", "float",
    "for", "friend", "goto", "if", "inline", "int", "long", "mutable", "namespace", "new",
    "noexcept", "not", "not_eq", "nullptr", "operator", "or", "or_eq", "private", "protected",
    "public", "register", "reinterpret_cast", "requires", "restrict", "return", "short", "signed",
    "sizeof", "static", "static_assert", "static_cast", "struct", "switch", "template", "this",
    "thread_local", "throw", "true", "try", "typedef", "typeid", "typename", "union", "unsigned",
    "using", "virtual", "void", "volatile", "wchar_t", "while", "xor", "xor_eq",
};

}  // namespace

bool is_c_identifier(const std::string& name) {
  if (name.empty()) return false;
  const auto is_start = [](char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; };
  const auto is_rest = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  if (!is_start(name.front()) || !std::all_of(name.begin(), name.end(), is_rest)) return false;
  if (name.find("__") != std::string::npos) return false;
  if (name.size() > 1 && name[0] == '_' && std::isupper(static_cast<unsigned char>(name[1]))) return false;
  return !std::binary_search(std::begin(kReserved), std::end(kReserved), name,
                             [](const std::string& a, const std::string& b) { return a < b; });
}

}  // namespace idapbc
