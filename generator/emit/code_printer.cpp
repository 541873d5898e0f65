#include "emit/code_printer.hpp"

#include <algorithm>
#include <cctype>
#include <climits>
#include <cmath>
#include <sstream>

#include "emit/codegen_error.hpp"
#include "emit/exact_constant.hpp"
#include "emit/number_literal.hpp"

namespace idapbc::detail {
namespace {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;
using GiNaC::is_exactly_a;
using GiNaC::numeric;

// printed_power(b, n) is b^n for a sum b and an integer n >= 1 exactly as
// written: GiNaC would turn pow(b - a, 3) back into -(a - b)^3 if it prefers
// a - b, so the canonical sign of b (CodePrinter::canonical_sum) cannot be
// kept in a power node. Only split_product() creates it.
DECLARE_FUNCTION_2P(idapbc_printed_power)
REGISTER_FUNCTION(idapbc_printed_power, dummy())

// reciprocal_power(D, m) is D^-m for m = 1, 2, ... or 1/2, 3/2, ..., printed
// from one reciprocal 1.0/D (see share_reciprocals): D^-2 = r*r,
// D^(-1/2) = sqrt(D)*r, D^(-3/2) = D^(-1/2)*r. GiNaC would fold a power of
// a power back into D^-m, so the node is a function of its own.
DECLARE_FUNCTION_2P(idapbc_reciprocal_power)
REGISTER_FUNCTION(idapbc_reciprocal_power, dummy())

// scaled_sum(c, S) is c*S for a positive number c and a sum S, printed as
// c*(S): GiNaC would distribute c over S again (see take_out_numbers).
// Numerically it is c*S (evalf only: an eval would distribute).
DECLARE_FUNCTION_2P(idapbc_scaled_sum)
ex scaled_sum_evalf(const ex& c, const ex& sum) { return (c * sum).evalf(); }
REGISTER_FUNCTION(idapbc_scaled_sum, evalf_func(scaled_sum_evalf))

bool is_printed_power(const ex& e) {
  return is_a<GiNaC::function>(e) &&
         ex_to<GiNaC::function>(e).get_serial() == idapbc_printed_power_SERIAL::serial;
}

std::string describe(const ex& e) {
  std::ostringstream out;
  out << e;
  return out.str();
}

const char* language_name(Language language) {
  switch (language) {
    case Language::Cpp: return "C++";
    case Language::C: return "C";
    case Language::CFloat: return "C (float)";
    case Language::Math: break;
  }
  return "plain text";
}

/// An exact constant as report text: 2, -1/3, sqrt(2), Pi (GiNaC's spelling).
Code exact_text(const ex& c) {
  std::ostringstream out;
  out << c;
  const std::string text = out.str();
  const bool negative = std::signbit(fold_constant(c));
  if (text.find_first_of("+-*/^") == std::string::npos || (negative && text.find_first_of("+*/^", 1) == std::string::npos))
    return {text, negative ? Binding::Negation : Binding::Atom};
  return {text, negative ? Binding::Negation : Binding::Product};
}

/// The GiNaC functions that have a counterpart in <cmath> / <math.h>.
struct MathFunction {
  const char* ginac;
  const char* cpp;  ///< without the std:: prefix
  const char* c;
};
constexpr MathFunction kMathFunctions[] = {
    {"sin", "sin", "sin"},       {"cos", "cos", "cos"},       {"tan", "tan", "tan"},
    {"exp", "exp", "exp"},       {"log", "log", "log"},       {"asin", "asin", "asin"},
    {"acos", "acos", "acos"},    {"atan", "atan", "atan"},    {"atan2", "atan2", "atan2"},
    {"sinh", "sinh", "sinh"},    {"cosh", "cosh", "cosh"},    {"tanh", "tanh", "tanh"},
    {"asinh", "asinh", "asinh"}, {"acosh", "acosh", "acosh"}, {"atanh", "atanh", "atanh"},
    {"abs", "abs", "fabs"},
};

const MathFunction* find_math_function(const std::string& ginac_name) {
  for (const MathFunction& f : kMathFunctions)
    if (ginac_name == f.ginac) return &f;
  return nullptr;
}

/// How the printer writes a numeric exponent.
struct Exponent {
  enum class Kind { Integer, HalfInteger, CubeRoot, Other };
  Kind kind = Kind::Other;
  long value = 0;  ///< Integer: the exponent; HalfInteger: twice the exponent (odd)
};

Exponent classify_exponent(const numeric& x) {
  constexpr long kLimit = 1L << 30;  // larger exponents print as pow(x, literal)
  using Kind = Exponent::Kind;
  if (!x.is_real()) return {};
  if (x.is_rational()) {
    if (x == numeric(1, 3)) return {Kind::CubeRoot, 0};
    const numeric twice = 2 * x;
    if (!twice.is_integer() || abs(twice) > kLimit) return {};
    const long t = twice.to_long();
    if (t % 2 == 0) return {Kind::Integer, t / 2};
    return {Kind::HalfInteger, t};
  }
  // A float exponent such as 2.0 written in a spec is still an integer power.
  const double twice = 2 * x.to_double();
  if (twice != std::floor(twice) || std::fabs(twice) > kLimit) return {};
  const long t = static_cast<long>(twice);
  if (t % 2 == 0) return {Kind::Integer, t / 2};
  return {Kind::HalfInteger, t};
}

bool is_identifier_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool is_identifier_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

/// True for `name`, `a.b`, `a->b`, `a[0]`, `a(0)` and chains of those: text
/// that cannot change how the code around it parses.
bool is_primary_expression(const std::string& s) {
  size_t i = 0;
  const auto identifier = [&] {
    if (i >= s.size() || !is_identifier_start(s[i])) return false;
    while (i < s.size() && is_identifier_char(s[i])) ++i;
    return true;
  };
  const auto index = [&](char close) {
    const size_t first = ++i;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
    if (i == first) return false;
    // An Eigen matrix element a(i, j): a second index after ", ".
    if (close == ')' && s.compare(i, 2, ", ") == 0) {
      i += 2;
      const size_t second = i;
      while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
      if (i == second) return false;
    }
    if (i >= s.size() || s[i] != close) return false;
    ++i;
    return true;
  };
  if (!identifier()) return false;
  while (i < s.size()) {
    bool ok = false;
    if (s[i] == '.') {
      ++i;
      ok = identifier();
    } else if (s.compare(i, 2, "->") == 0) {
      i += 2;
      ok = identifier();
    } else if (s[i] == '[') {
      ok = index(']');
    } else if (s[i] == '(') {
      ok = index(')');
    }
    if (!ok) return false;
  }
  return true;
}

/// `code`, parenthesized when it binds more loosely than `required`.
std::string wrap(const Code& code, Binding required) {
  return code.binding < required ? "(" + code.text + ")" : code.text;
}

Code literal(double value, Language language) {
  const std::string text = language == Language::CFloat ? format_float(static_cast<float>(value))
                                                        : format_double(value);
  return {text, std::signbit(value) ? Binding::Negation : Binding::Atom};
}

ex product_of(const GiNaC::exvector& factors) {
  if (factors.size() == 1) return factors.front();
  return GiNaC::mul(factors);
}

}  // namespace

CodePrinter::CodePrinter(Language language, const NameTable& names)
    : language_(language), names_(names) {}

ProductParts CodePrinter::split_product(const ex& e) {
  ProductParts parts;
  const GiNaC::exvector factors =
      is_exactly_a<GiNaC::mul>(e) ? GiNaC::exvector(e.begin(), e.end()) : GiNaC::exvector{e};
  for (const ex& factor : factors) {
    if (is_exact_constant(factor)) {
      parts.constant *= factor;
      continue;
    }
    const bool is_power = is_exactly_a<GiNaC::power>(factor) && is_exactly_a<numeric>(factor.op(1));
    const ex& base = is_power ? factor.op(0) : factor;
    const numeric exponent = is_power ? ex_to<numeric>(factor.op(1)) : numeric(1);
    const Exponent kind = classify_exponent(exponent);
    if (is_exactly_a<GiNaC::add>(base) && kind.kind == Exponent::Kind::Integer && kind.value != 0) {
      bool flipped = false;
      const ex canonical = canonical_sum(base, flipped);
      if (flipped && kind.value % 2 != 0) parts.constant *= -1;
      const long n = std::abs(kind.value);
      const ex printed = n == 1 ? canonical : ex(idapbc_printed_power(canonical, n));
      (kind.value < 0 ? parts.denominator : parts.numerator).push_back(printed);
    } else if (exponent.is_real() && exponent.is_negative()) {
      parts.denominator.push_back(GiNaC::pow(base, -exponent));
    } else {
      parts.numerator.push_back(factor);
    }
  }
  return parts;
}

bool CodePrinter::is_negative_term(const ex& e) {
  if (is_exactly_a<numeric>(e)) return ex_to<numeric>(e).is_negative();
  if (!is_exactly_a<GiNaC::mul>(e) && !is_exactly_a<GiNaC::power>(e)) return false;
  return std::signbit(fold_constant(split_product(e).constant));
}

ex CodePrinter::canonical_sum(const ex& sum, bool& flipped) {
  const std::string* least_key = nullptr;
  flipped = false;
  for (const ex& term : sum) {
    if (is_exact_constant(term)) continue;
    const bool negative = is_negative_term(term);
    const std::string& key = order_key(negative ? -term : term);
    if (least_key == nullptr || key < *least_key) {
      least_key = &key;
      flipped = negative;
    }
  }
  return flipped ? -sum : sum;
}

Code CodePrinter::render(const ex& e) {
  if (is_a<GiNaC::symbol>(e)) return render_symbol(e);
  if (is_exact_constant(e)) return language_ == Language::Math ? exact_text(e) : literal(fold_constant(e), language_);
  if (is_exactly_a<GiNaC::add>(e)) return render_sum(e);
  if (is_exactly_a<GiNaC::mul>(e)) return render_product(e);
  if (is_exactly_a<GiNaC::power>(e)) {
    // 1/x^n prints as a fraction, and (b - a)^n as (a - b)^n with a sign.
    const ProductParts parts = split_product(e);
    const bool as_is = parts.numerator.size() == 1 && parts.numerator.front().is_equal(e);
    return as_is ? render_power(e) : render_product(e);
  }
  if (is_printed_power(e)) return integer_power(e.op(0), ex_to<numeric>(e.op(1)).to_long());
  if (is_a<GiNaC::fderivative>(e))
    throw CodegenError("cannot print " + describe(e) +
                       ": derivatives of functions have no code; compute them before code generation");
  if (is_a<GiNaC::function>(e)) return render_call(e);
  throw CodegenError("cannot print " + describe(e) + ": a " + GiNaC::ex_to<GiNaC::basic>(e).class_name() +
                     " is not an expression the code printer supports");
}

Code CodePrinter::render_symbol(const ex& e) const {
  const auto found = names_.find(e);
  if (found == names_.end())
    throw CodegenError("cannot print symbol '" + describe(e) + "': it has no entry in the name table");
  if (!is_primary_expression(found->second))
    throw CodegenError("cannot print symbol '" + describe(e) + "': its name table entry \"" +
                       found->second + "\" is not a variable, member or indexed element");
  return {found->second, Binding::Atom};
}

Code CodePrinter::render_sum(const ex& e) {
  struct Term {
    ex magnitude;
    bool negative;
    const std::string* key;
  };
  std::vector<Term> terms;
  ex constant = 0;
  for (const ex& term : e) {
    if (is_exact_constant(term)) {
      constant += term;
      continue;
    }
    const bool negative = is_negative_term(term);
    const ex magnitude = negative ? -term : term;
    terms.push_back({magnitude, negative, &order_key(magnitude)});
  }
  // Positive terms first: a sum starts with a minus sign only when it has no
  // positive term. The exact constant comes last, as one literal.
  std::stable_sort(terms.begin(), terms.end(), [](const Term& a, const Term& b) {
    if (a.negative != b.negative) return b.negative;
    return *a.key < *b.key;
  });
  Code sum{"", Binding::Sum};
  for (const Term& term : terms) {
    const Code code = operand(term.magnitude);
    if (!sum.text.empty()) {
      sum.text += (term.negative ? " - " : " + ") + wrap(code, Binding::Product);
    } else if (term.negative) {
      sum.text = "-" + wrap(code, Binding::Product);
    } else {
      sum.text = wrap(code, Binding::Negation);
    }
  }
  const double value = constant.is_zero() ? 0.0 : fold_constant(constant);
  if (value != 0) {
    const std::string magnitude = language_ == Language::Math
                                      ? wrap(exact_text(std::signbit(value) ? -constant : constant), Binding::Product)
                                      : literal(std::fabs(value), language_).text;
    sum.text += (std::signbit(value) ? " - " : " + ") + magnitude;
  } else if (terms.size() == 1) {
    // The constant was mathematically zero (GiNaC did not see it): one term remains.
    sum.binding = terms.front().negative ? Binding::Negation : Binding::Product;
  }
  return sum;
}

Code CodePrinter::render_product(const ex& e) {
  const ProductParts parts = split_product(e);
  const double constant = fold_constant(parts.constant);
  if (std::signbit(constant)) {
    // -x prints as the negation of x, so that x and -x share code.
    return {"-" + wrap(operand(-e), Binding::Product), Binding::Negation};
  }
  if (constant == 1 && parts.denominator.empty()) {
    if (parts.numerator.size() == 1 && parts.numerator.front().is_equal(e))
      throw CodegenError("internal error: the product " + describe(e) + " does not split");
    return join_factors(parts.numerator);
  }

  const auto constant_text = [&] {
    return language_ == Language::Math ? wrap(exact_text(parts.constant), Binding::Product)
                                       : literal(constant, language_).text;
  };
  std::string text;
  if (parts.numerator.empty()) {
    text = constant_text();
  } else {
    if (constant != 1) text = constant_text() + "*";
    text += wrap(operand(product_of(parts.numerator)), Binding::Product);
  }
  if (!parts.denominator.empty()) {
    const ex denominator = product_of(parts.denominator);
    // 1/D itself is the definition of a reciprocal; anything else may use one.
    text += parts.numerator.empty() && constant == 1 ? CodePrinter::divide(denominator).text
                                                     : divide(denominator).text;
  }
  return {text, Binding::Product};
}

Code CodePrinter::divide(const ex& denominator) {
  return {"/" + wrap(operand(denominator), Binding::Atom), Binding::Product};
}

Code CodePrinter::join_factors(const GiNaC::exvector& factors) {
  const GiNaC::exvector ordered = in_canonical_order(factors);
  if (ordered.size() == 1) return operand(ordered.front());
  std::string text;
  for (const ex& factor : ordered) {
    if (!text.empty()) text += "*";
    text += wrap(operand(factor), Binding::Product);
  }
  return {text, Binding::Product};
}

Code CodePrinter::render_power(const ex& e) {
  const ex& base = e.op(0);
  const ex& exponent = e.op(1);
  if (!is_exactly_a<numeric>(exponent)) return call("pow", {operand(base), operand(exponent)});

  using Kind = Exponent::Kind;
  const Exponent kind = classify_exponent(ex_to<numeric>(exponent));
  if (kind.kind == Kind::Integer && kind.value >= 1) return integer_power(base, kind.value);
  if (kind.kind == Kind::HalfInteger && kind.value == 1) return call("sqrt", {operand(base)});
  if (kind.kind == Kind::HalfInteger && kind.value > 1) {
    // x^(k+1/2) = x^k*sqrt(x): shares sqrt(x) with the other powers of x.
    const Code whole = operand(GiNaC::pow(base, (kind.value - 1) / 2));
    const Code root = operand(GiNaC::pow(base, numeric(1, 2)));
    return {wrap(whole, Binding::Product) + "*" + wrap(root, Binding::Product), Binding::Product};
  }
  if (kind.kind == Kind::CubeRoot) return call("cbrt", {operand(base)});
  if (language_ == Language::Math)
    return {wrap(operand(base), Binding::Atom) + "^(" + operand(exponent).text + ")", Binding::Product};
  return call("pow", {operand(base), operand(exponent)});
}

namespace {

/// base^k as a node the printer prints as an integer power (a sum keeps the
/// sign it was given, see idapbc_printed_power).
ex power_node(const ex& base, long k) {
  if (k == 1) return base;
  if (is_exactly_a<GiNaC::add>(base)) return idapbc_printed_power(base, k);
  return GiNaC::pow(base, k);
}

}  // namespace

Code CodePrinter::integer_power(const ex& base, long n) {
  if (n == 1) return operand(base);
  if (language_ == Language::Math)
    return {wrap(operand(base), Binding::Atom) + "^" + std::to_string(n), Binding::Product};
  if (n == 2) {
    const std::string factor = wrap(operand(base), Binding::Atom);
    return {factor + "*" + factor, Binding::Product};
  }
  // Larger powers are built from smaller ones, x^(2j) = x^j*x^j and
  // x^(2j+1) = x^(2j)*x, through operand(): the CSE then computes x^2 once
  // for x^2, x^3 and x^4 (L^4 prints as t0*t0 when t0 = L*L), and a power
  // up to x^kMaxMultipliedPower costs a few multiplications instead of
  // pow(). As accurate as pow() to a few units in the last place.
  if (n <= 4 || (n <= kMaxMultipliedPower && multiplies_large_powers())) {
    const Code a = operand(power_node(base, n % 2 == 0 ? n / 2 : n - 1));
    const Code b = operand(n % 2 == 0 ? power_node(base, n / 2) : base);
    return {wrap(a, Binding::Product) + "*" + wrap(b, Binding::Product), Binding::Product};
  }
  return call("pow", {operand(base), Code{std::to_string(n), Binding::Atom}});
}

Code CodePrinter::reciprocal(const ex& base, const numeric& m) {
  if (language_ == Language::Math) {
    std::ostringstream exponent;
    exponent << -m;
    return {wrap(operand(base), Binding::Atom) + "^(" + exponent.str() + ")", Binding::Product};
  }
  if (m == 1)
    return {literal(1.0, language_).text + "/" + wrap(operand(base), Binding::Atom),
            Binding::Product};
  Code a, b;
  if (m.is_integer()) {
    const long n = m.to_long();
    a = operand(reciprocal_power(base, n % 2 == 0 ? numeric(n / 2) : numeric(n - 1)));
    b = operand(reciprocal_power(base, n % 2 == 0 ? numeric(n / 2) : numeric(1)));
  } else if (m == numeric(1, 2)) {
    a = operand(GiNaC::pow(base, numeric(1, 2)));
    b = operand(reciprocal_power(base, 1));
  } else {
    a = operand(reciprocal_power(base, m - numeric(1, 2)));
    b = operand(reciprocal_power(base, numeric(1, 2)));
  }
  return {wrap(a, Binding::Product) + "*" + wrap(b, Binding::Product), Binding::Product};
}

Code CodePrinter::render_call(const ex& e) {
  if (is_reciprocal_power(e)) return reciprocal(e.op(0), ex_to<numeric>(e.op(1)));
  if (is_scaled_sum(e)) {
    const Code c = language_ == Language::Math ? exact_text(e.op(0))
                                               : literal(fold_constant(e.op(0)), language_);
    return {wrap(c, Binding::Product) + "*" + wrap(operand(e.op(1)), Binding::Atom),
            Binding::Product};
  }
  const std::string name = ex_to<GiNaC::function>(e).get_name();
  // The spec's sign(x) (GiNaC's csgn, allowed in Phi only): -1, 0 or 1, as
  // the difference of two comparisons in C and C++, which have no sign().
  if (name == "csgn" && e.nops() == 1) {
    const Code x = operand(e.op(0));
    if (language_ == Language::Math) return call("sign", {x});
    return {"((" + x.text + " > 0) - (" + x.text + " < 0))", Binding::Atom};
  }
  const MathFunction* f = find_math_function(name);
  if (f == nullptr && language_ != Language::Math)
    throw CodegenError("cannot print " + describe(e) + ": the function '" + name + "' has no " +
                       language_name(language_) + " counterpart");
  std::vector<Code> arguments;
  for (const ex& argument : e) arguments.push_back(operand(argument));
  if (language_ == Language::Math) return call(name, arguments);
  return call(language_ == Language::Cpp ? f->cpp : f->c, arguments);
}

Code CodePrinter::call(const std::string& math_function, const std::vector<Code>& arguments) const {
  // C's single-precision functions are the double ones with an f: sinf, powf.
  std::string text = (language_ == Language::Cpp ? "std::" : "") + math_function +
                     (language_ == Language::CFloat ? "f" : "") + "(";
  for (size_t i = 0; i < arguments.size(); ++i) text += (i ? ", " : "") + arguments[i].text;
  return {text + ")", Binding::Atom};
}

GiNaC::exvector CodePrinter::in_canonical_order(const GiNaC::exvector& operands) {
  std::vector<std::pair<const std::string*, ex>> keyed;
  for (const ex& operand : operands) keyed.emplace_back(&order_key(operand), operand);
  std::stable_sort(keyed.begin(), keyed.end(),
                   [](const auto& a, const auto& b) { return *a.first < *b.first; });
  GiNaC::exvector ordered;
  for (const auto& entry : keyed) ordered.push_back(entry.second);
  return ordered;
}

ex reciprocal_power(const ex& base, const numeric& m) { return idapbc_reciprocal_power(base, m); }

bool is_reciprocal_power(const ex& e) {
  return is_a<GiNaC::function>(e) &&
         ex_to<GiNaC::function>(e).get_serial() == idapbc_reciprocal_power_SERIAL::serial;
}

ex scaled_sum(const numeric& c, const ex& sum) { return idapbc_scaled_sum(c, sum); }

bool is_scaled_sum(const ex& e) {
  return is_a<GiNaC::function>(e) &&
         ex_to<GiNaC::function>(e).get_serial() == idapbc_scaled_sum_SERIAL::serial;
}

bool is_library_call(const ex& e) {
  if (!is_a<GiNaC::function>(e) || is_a<GiNaC::fderivative>(e) || is_printed_power(e) ||
      is_reciprocal_power(e) || is_scaled_sum(e))
    return false;
  const std::string name = ex_to<GiNaC::function>(e).get_name();
  return name != "abs" && find_math_function(name) != nullptr;
}

Language order_language(Language language) {
  return language == Language::Math ? Language::Math : Language::C;
}

PlainPrinter::PlainPrinter(Language language, const NameTable& names, PlainPrinter* keys)
    : CodePrinter(language, names), keys_(keys) {
  if (keys_ == nullptr && order_language(language) != language) {
    own_keys_ = std::make_unique<PlainPrinter>(order_language(language), names);
    keys_ = own_keys_.get();
  }
}

const std::string& PlainPrinter::order_key(const ex& e) {
  return keys_ != nullptr ? keys_->code(e).text : code(e).text;
}

const Code& PlainPrinter::code(const ex& e) {
  const auto found = memo_.find(e);
  if (found != memo_.end()) return found->second;
  Code printed = render(e);
  return memo_.emplace(e, std::move(printed)).first->second;
}

}  // namespace idapbc::detail
