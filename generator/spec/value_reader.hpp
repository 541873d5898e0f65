// Reading the values of a spec: expressions, matrices and vectors of them,
// and numeric constants, each checked for type and size. Used by the loader.
#pragma once

#include <toml++/toml.h>

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "spec/expression_parser.hpp"
#include "spec/spec.hpp"

namespace idapbc {

/// A constant expression written as text ("91.7*pi/180", "-1", "1e-310") as
/// a finite double: the rules of a string constant in a spec, for the spec
/// and for values given on the command line. Throws ExpressionError for a
/// bad expression (at the offending byte of `text`) and std::domain_error
/// for one that is not a finite real number; `what` names it in messages.
double constant_from_text(std::string_view text, std::string_view what,
                          const SymbolTable& symbols);

/// A matrix as read, with the TOML value of every entry (for messages that
/// point at one entry).
struct ParsedMatrix {
  SpecMatrix matrix;
  std::vector<std::vector<const toml::node*>> entries;  ///< [row][column]

  /// The entry as the user wrote it (string or number), for messages.
  std::string text(std::size_t row, std::size_t col) const;
};

/// Reads values against the symbols declared so far.
class ValueReader {
 public:
  ValueReader(const Spec& spec, const SymbolTable& symbols) : spec_(spec), symbols_(symbols) {}

  /// A string expression of `field`, or a number (read exactly: 0.1 is
  /// 1/10). Expression errors point at the character inside the string.
  GiNaC::ex expression(const toml::node& node, const ExpressionField& field) const;

  /// A scalar expression with its location, key and text.
  SpecExpr scalar(const toml::node& node, const ExpressionField& field, std::string key) const;

  /// A `rows` x `cols` matrix of expressions; `shape` names the expected
  /// size in messages: "M must be 2 x 2 (n x n), got 2 x 3".
  ParsedMatrix matrix(const toml::node& node, const ExpressionField& field, std::string key,
                      std::size_t rows, std::size_t cols, std::string_view shape) const;

  /// An array of `size` expressions: "q_star must have 2 entries (n), got 3".
  std::vector<GiNaC::ex> vector(const toml::node& node, const ExpressionField& field,
                                std::size_t size, std::string_view size_name) const;

  /// A number, or a string holding a constant expression ("91.7*pi/180"),
  /// as a finite double that is 0 or normal. `what` names the value in messages.
  double constant(const toml::node& node, std::string_view what) const;

  /// An array of `size` constants.
  std::vector<double> constants(const toml::node& node, std::string_view what, std::size_t size,
                                std::string_view size_name) const;

  /// An array of 2 constants [lo, hi] with lo < hi.
  std::pair<double, double> interval(const toml::node& node, std::string_view what) const;

 private:
  /// constant() without the subnormal check.
  double any_constant(const toml::node& node, std::string_view what) const;

  const Spec& spec_;
  const SymbolTable& symbols_;
};

}  // namespace idapbc
