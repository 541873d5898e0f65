// One expression of a spec, from its text to a GiNaC expression.
//
// GiNaC's parser reports every error at "line 0, column 0" and misreads a
// sign that follows an operator ("2*-x+y" becomes 2*(-x+y)), so the text is
// scanned here first: every token is checked against the names the field may
// use and a small grammar, and each error carries the byte offset of the
// offending token. Only text that passes reaches GiNaC::parser (strict, with
// a symbol table of exactly the allowed names plus pi), with its decimal
// numbers rewritten as exact rationals.
#pragma once

#include <ginac/ginac.h>

#include <cstddef>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace idapbc {

/// What a declared name stands for.
enum class SymbolKind {
  Coordinate,    ///< q1
  Velocity,      ///< q1_dot
  Acceleration,  ///< q1_ddot
  Momentum,      ///< p1
  Parameter,     ///< L, g
  Gain,          ///< kp, kv
  Design,        ///< a design constant: a, b of M_d
  Uncertain,     ///< beta1 (never allowed in expressions)
  Estimate,      ///< beta1_hat (never allowed in expressions)
  Input,         ///< u (never allowed in expressions)
  Definition,    ///< a name of [definitions]: allowed where what it uses is
};

/// "a coordinate", "an acceleration", ... for messages.
std::string describe(SymbolKind kind);

/// What an expression would cost written out, for the limits of
/// input_limits.hpp: a definition used in a field counts as its whole value.
struct ExpressionCost {
  bool constant = true;
  double value = 0;     ///< when constant (may be inf or NaN)
  double digits = 0;    ///< when constant: about log10 |value|
  double degree = 0;    ///< polynomial degree if expanded
  double terms = 1;     ///< number of terms if expanded
  double nodes = 1;     ///< nodes of its tree, definitions written out
  int exponentials = 0; ///< nesting of exp, sinh, cosh and x^y
};

/// What an expression uses that decides where it may appear: the first name
/// of each kind (definitions resolved to what they use) and whether it calls
/// a function that is not differentiable.
struct ExpressionUses {
  std::vector<std::pair<SymbolKind, std::string>> kinds;
  std::string not_differentiable;  ///< "sign" when it calls sign(), else ""
};

/// Every name declared in a spec, with its GiNaC symbol and kind.
class SymbolTable {
 public:
  struct Entry {
    /// Empty for inputs, which have no symbol; for a definition, its value
    /// with every definition it uses written out.
    GiNaC::ex symbol;
    SymbolKind kind;
    // Definitions only:
    bool defined = false;   ///< its value is read (a later one is not yet)
    ExpressionUses uses;    ///< what its value uses
    ExpressionCost cost;    ///< what its value costs
    int line = 0;           ///< of its key, for "defined later (line N)"
  };

  /// Adds `name`; names are unique (the loader checks that first).
  void add(const std::string& name, const GiNaC::ex& symbol, SymbolKind kind);
  /// Adds a definition not yet read (so that a use before it is named so).
  void declare_definition(const std::string& name, int line);
  /// Gives the definition `name` its value.
  void define(const std::string& name, const GiNaC::ex& value, const ExpressionUses& uses,
              const ExpressionCost& cost);
  /// The entry for `name`, or nullptr when it is not declared.
  const Entry* find(std::string_view name) const;
  /// The declared names of the given kinds, in declaration order.
  std::vector<std::string> names_of(const std::vector<SymbolKind>& kinds) const;

 private:
  std::vector<std::pair<std::string, Entry>> entries_;
};

/// The field an expression belongs to and the kinds of symbols it may use
/// (docs/mathematics.md §2: M, G, V depend on q and parameters only, ...).
struct ExpressionField {
  std::string name;                  ///< as in messages: "M", "V_d", "q0"
  std::vector<SymbolKind> allowed;   ///< empty: a constant expression
  /// The checks differentiate it by q (M, V, G, M_d, V_d, J2, Kv): no sign().
  bool differentiated = false;
  /// The name of the definition being read, when it is one.
  std::string definition = {};
};

/// A bad expression: `message` says what is wrong at byte `offset` of the text.
class ExpressionError : public std::runtime_error {
 public:
  ExpressionError(std::size_t offset, const std::string& message)
      : std::runtime_error(message), offset_(offset) {}
  std::size_t offset() const { return offset_; }

 private:
  std::size_t offset_;
};

/// The functions an expression may call, with their number of arguments
/// (sin, cos, ..., abs: 1; pow: 2).
const std::map<std::string, int, std::less<>>& expression_functions();

/// Parses `text` as an expression of `field`. Numbers are exact (0.1 is
/// 1/10); pi is GiNaC's Pi. Throws ExpressionError for an unknown or
/// disallowed name (with a did-you-mean hint), a stray character,
/// unbalanced parentheses, a missing operand or operator, a wrong number of
/// function arguments, or an expression GiNaC cannot evaluate (1/0).
///
/// A name of [definitions] stands for its value; it may appear where every
/// name it uses may. `uses` and `cost`, when given, receive what the
/// expression uses and costs (for a definition's entry).
GiNaC::ex parse_expression(std::string_view text, const ExpressionField& field,
                           const SymbolTable& symbols, ExpressionUses* uses = nullptr,
                           ExpressionCost* cost = nullptr);

}  // namespace idapbc
