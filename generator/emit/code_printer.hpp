// The recursive printer behind print_expression() and straight_line().
//
// Internal to the emit stage. A node is printed from the code of its
// operands; every operand goes through the virtual operand() hook, which is
// how the CSE counts uses of sub-expressions (UseCounter) and later replaces
// shared ones by temporaries (TempPrinter) without a second copy of the
// printing rules. The operands the hook sees are exactly the pieces that
// appear in the printed code:
//   sum        terms, each by magnitude (a - b prints b, not -b)
//   negation   the negated node (-a*b prints a*b)
//   product    c*N/D: numerator product N and denominator product D as whole
//              nodes, D with positive exponents (a/(x*x) shares x^2); the
//              division goes through the virtual divide() hook, which the CSE
//              uses to turn several divisions by D into one reciprocal 1/D
//   N or D     their factors
//   x^(k+1/2)  x^k and x^(1/2) (x*std::sqrt(x) shares sqrt(x))
//   x^n        x; function call: its arguments
// Operands of sums and products are ordered by their plain text, never by
// GiNaC's internal order (which depends on hash values that change from one
// run to the next), so the same expression prints the same text every time.
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "emit/language.hpp"

namespace idapbc::detail {

/// How tightly a piece of code binds, loosest first. An operand is
/// parenthesized when it binds more loosely than its place requires.
enum class Binding { Sum, Negation, Product, Atom };

/// A printed (sub-)expression.
struct Code {
  std::string text;
  Binding binding = Binding::Atom;
};

/// A product split as printed: `constant * numerator / denominator`.
struct ProductParts {
  GiNaC::ex constant = 1;          ///< exact constant factors, times -1 per flipped sum
  GiNaC::exvector numerator;       ///< non-constant factors with non-negative exponent
  GiNaC::exvector denominator;     ///< factors x^-e as x^e
};

class CodePrinter {
 public:
  CodePrinter(Language language, const NameTable& names);
  virtual ~CodePrinter() = default;
  CodePrinter(const CodePrinter&) = delete;
  CodePrinter& operator=(const CodePrinter&) = delete;

  /// Code for the node `e` itself; its operands go through operand().
  Code render(const GiNaC::ex& e);

 protected:
  /// Splits a product (or a single power) as printed. A sum factor, alone or
  /// under an integer power, is given its canonical sign (see canonical_sum)
  /// and the constant absorbs the -1s: GiNaC keeps either (a - b)*c or
  /// -(b - a)*c depending on hash values that change from run to run.
  ProductParts split_product(const GiNaC::ex& e);
  /// True when `e` prints as a negation: a negative number, or a product
  /// whose constant (after split_product) is negative.
  bool is_negative_term(const GiNaC::ex& e);
  /// `sum` or `-sum`, whichever has a positive term of least order key among
  /// its non-constant terms; `flipped` tells which.
  GiNaC::ex canonical_sum(const GiNaC::ex& sum, bool& flipped);

  /// Code for an operand of the node being rendered.
  virtual Code operand(const GiNaC::ex& e) = 0;
  /// The text that divides a product's numerator by `denominator` (a product
  /// with positive exponents): "/(c*d)" here; the CSE multiplies by a shared
  /// reciprocal instead ("*t3" with t3 = 1.0/(c*d)), one division for all.
  virtual Code divide(const GiNaC::ex& denominator);
  /// The text that orders `e` among the operands of a sum or product: its
  /// plain code, without temporaries.
  virtual const std::string& order_key(const GiNaC::ex& e) = 0;

  Language language() const { return language_; }

  /// Powers x^5..x^kMaxMultipliedPower print as products of smaller powers
  /// when this is true (the CSE's printers: the smaller powers become
  /// temporaries), and as pow(x, n) otherwise (plain code stays short).
  static constexpr long kMaxMultipliedPower = 16;
  virtual bool multiplies_large_powers() const { return false; }

 private:
  Code render_symbol(const GiNaC::ex& e) const;
  Code render_sum(const GiNaC::ex& e);
  Code render_product(const GiNaC::ex& e);
  Code render_power(const GiNaC::ex& e);
  /// base^n for an integer n >= 1.
  Code integer_power(const GiNaC::ex& base, long n);
  Code render_call(const GiNaC::ex& e);
  /// base^-m (m = 1, 2, ..., 1/2, 3/2, ...) from the reciprocal 1/base.
  Code reciprocal(const GiNaC::ex& base, const GiNaC::numeric& m);
  /// `name(arguments...)`, with std:: in C++ for the math library.
  Code call(const std::string& math_function, const std::vector<Code>& arguments) const;
  /// Operands joined by '*' (each printed via operand(), in canonical order).
  Code join_factors(const GiNaC::exvector& factors);
  GiNaC::exvector in_canonical_order(const GiNaC::exvector& operands);

  Language language_;
  const NameTable& names_;
};

/// base^-m as a node printed from one reciprocal 1.0/base (m a positive
/// integer or half-integer): D^-2 prints as r*r, D^(-3/2) as
/// (sqrt(D)*r)*r, each piece through operand(), so the CSE computes 1/D
/// once for every negative power of D (see share_reciprocals()).
GiNaC::ex reciprocal_power(const GiNaC::ex& base, const GiNaC::numeric& m);
bool is_reciprocal_power(const GiNaC::ex& e);

/// c*S (c a positive number, S a sum) as a node printed c*(S), which GiNaC
/// does not distribute (see take_out_numbers()).
GiNaC::ex scaled_sum(const GiNaC::numeric& c, const GiNaC::ex& sum);
bool is_scaled_sum(const GiNaC::ex& e);

/// True for a call of the math library that costs a function call (sin,
/// asinh, ...), not for sqrt, fabs or the printer's own power nodes.
bool is_library_call(const GiNaC::ex& e);

/// Prints without temporaries; remembers the code of every node it printed,
/// so a DAG costs time proportional to the size of its text.
class PlainPrinter final : public CodePrinter {
 public:
  /// Operands are ordered by their code in order_language(language), read
  /// from `keys` when given (which must print in that language), else by a
  /// printer of its own.
  PlainPrinter(Language language, const NameTable& names, PlainPrinter* keys = nullptr);
  /// The plain code of `e` (memoized).
  const Code& code(const GiNaC::ex& e);
  const std::string& order_key(const GiNaC::ex& e) override;
  using CodePrinter::canonical_sum;

 protected:
  Code operand(const GiNaC::ex& e) override { return code(e); }

 private:
  std::map<GiNaC::ex, Code, GiNaC::ex_is_less> memo_;
  PlainPrinter* keys_;                   ///< nullptr: this printer's own code is the key
  std::unique_ptr<PlainPrinter> own_keys_;
};

/// The language whose text orders operands: C for C++, C and C in float, so
/// that every C-like target multiplies and adds in the same order and
/// rounds the same way (std::cos and cos sort differently against q[0]).
Language order_language(Language language);

}  // namespace idapbc::detail
