#include "spec/expression_parser.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "spec/ascii.hpp"
#include "spec/exact_number.hpp"
#include "spec/input_limits.hpp"
#include "spec/suggestion.hpp"

namespace idapbc {

namespace {

/// sec, csc and cot, which GiNaC does not have, as what GiNaC reads in
/// their place: sec(x) is written (1/cos(x)), so that derivatives, the zero
/// test and both printers see functions they know.
std::string_view reciprocal_function(std::string_view name) {
  if (name == "sec") return "cos";
  if (name == "csc") return "sin";
  if (name == "cot") return "tan";
  return {};
}

std::string plural(SymbolKind kind) {
  switch (kind) {
    case SymbolKind::Coordinate: return "coordinates";
    case SymbolKind::Velocity: return "velocities";
    case SymbolKind::Acceleration: return "accelerations";
    case SymbolKind::Momentum: return "momenta";
    case SymbolKind::Parameter: return "parameters";
    case SymbolKind::Gain: return "gains";
    case SymbolKind::Design: return "design constants";
    case SymbolKind::Uncertain: return "uncertain parameters";
    case SymbolKind::Estimate: return "estimates";
    case SymbolKind::Input: return "inputs";
    case SymbolKind::Definition: return "definitions";
  }
  return {};
}

/// "M may depend on coordinates and parameters only" or, for constants,
/// "q0 must be a constant expression".
std::string allowed_clause(const ExpressionField& field) {
  if (field.allowed.empty()) return field.name + " must be a constant expression";
  std::string list;
  for (std::size_t i = 0; i < field.allowed.size(); ++i) {
    if (i > 0) list += i + 1 == field.allowed.size() ? " and " : ", ";
    list += plural(field.allowed[i]);
  }
  return field.name + " may depend on " + list + " only";
}

/// Said when a plant field names a design constant.
constexpr const char* kDesignConstantHint =
    " (design constants are the controller's: the plant's M, V, G and Phi may not use them)";

/// Why a function that is not differentiable everywhere is refused in a
/// field the checks differentiate.
std::string not_differentiable_message(const std::string& field, const std::string& what) {
  return fmt::format("{} not differentiable at 0, and {} is differentiated (the matching "
                     "PDEs, the equilibrium and the linearization): sign() may appear in Phi "
                     "only", what, field);
}

// ---------------------------------------------------------------- tokens

enum class Tok { Number, Identifier, Operator, LParen, RParen, Comma };

struct Token {
  Tok kind;
  std::string_view text;
  std::size_t offset;
};

// A name starts with a letter or an underscore (identifiers.cpp decides which
// names a spec may declare).
bool is_name_start(char c) { return is_ascii_letter(c) || c == '_'; }

std::size_t number_end(std::string_view s, std::size_t i) {
  while (i < s.size() && is_ascii_digit(s[i])) ++i;
  if (i < s.size() && s[i] == '.') {
    ++i;
    while (i < s.size() && is_ascii_digit(s[i])) ++i;
  }
  // An exponent only when digits follow: "2e" is 2 then the name e.
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    std::size_t j = i + 1;
    if (j < s.size() && (s[j] == '+' || s[j] == '-')) ++j;
    if (j < s.size() && is_ascii_digit(s[j])) {
      while (j < s.size() && is_ascii_digit(s[j])) ++j;
      i = j;
    }
  }
  return i;
}

std::vector<Token> tokenize(std::string_view s) {
  std::vector<Token> tokens;
  std::size_t i = 0;
  while (i < s.size()) {
    const char c = s[i];
    if (c == ' ' || c == '\t') {
      ++i;
    } else if (is_name_start(c)) {
      std::size_t j = i;
      while (j < s.size() && (is_name_start(s[j]) || is_ascii_digit(s[j]))) ++j;
      tokens.push_back({Tok::Identifier, s.substr(i, j - i), i});
      i = j;
    } else if (is_ascii_digit(c) || (c == '.' && i + 1 < s.size() && is_ascii_digit(s[i + 1]))) {
      const std::size_t j = number_end(s, i);
      tokens.push_back({Tok::Number, s.substr(i, j - i), i});
      i = j;
    } else if (c == '*' && i + 1 < s.size() && s[i + 1] == '*') {
      throw ExpressionError(i, "'**' is not an operator; write '^' for powers");
    } else if (c == '+' || c == '-' || c == '*' || c == '/' || c == '^') {
      tokens.push_back({Tok::Operator, s.substr(i, 1), i++});
    } else if (c == '(' || c == ')' || c == ',') {
      tokens.push_back({c == '(' ? Tok::LParen : c == ')' ? Tok::RParen : Tok::Comma,
                        s.substr(i, 1), i++});
    } else {
      const auto byte = static_cast<unsigned char>(c);
      throw ExpressionError(i, byte >= 0x20 && byte < 0x7f
                                   ? fmt::format("unexpected character '{}'", c)
                                   : fmt::format("unexpected byte 0x{:02x}", byte));
    }
  }
  return tokens;
}

// ---------------------------------------------------------------- checks

/// Checks the token stream against the grammar GiNaC reads correctly and
/// against the names `field` may use; builds the text handed to GiNaC.
class Scanner {
 public:
  Scanner(std::string_view text, const ExpressionField& field, const SymbolTable& symbols)
      : field_(field), symbols_(symbols), tokens_(tokenize(text)) {}

  /// A number of the text: its exact value and where it is.
  struct Number {
    GiNaC::numeric value;
    std::size_t offset;
  };

  /// The checked text for GiNaC::parser, numbers rewritten exactly.
  std::string run() {
    frames_.push_back({});
    for (pos_ = 0; pos_ < tokens_.size(); ++pos_) {
      const Token& t = tokens_[pos_];
      switch (t.kind) {
        case Tok::Number: number(t); break;
        case Tok::Identifier: identifier(t); break;
        case Tok::Operator: op(t); break;
        case Tok::LParen: operand_start(t); open(t, false, {}); break;
        case Tok::RParen: close(t); break;
        case Tok::Comma: comma(t); break;
      }
    }
    finish();
    return out_;
  }

  /// After run(): the checked text with number i replaced by the name
  /// placeholder(i), which GiNaC can read without computing anything.
  const std::string& shape() const { return shape_; }
  const std::vector<Number>& numbers() const { return numbers_; }
  const ExpressionUses& uses() const { return uses_; }
  /// The definitions the text names, each once per use.
  const std::vector<std::string>& used_definitions() const { return used_definitions_; }
  // User names cannot contain "__" (identifiers.hpp), so this is no name of theirs.
  static std::string placeholder(std::size_t i) { return "number__" + std::to_string(i); }

 private:
  /// One level of parentheses; the outermost one is the whole expression.
  struct Frame {
    bool call = false;          ///< the argument list of a function call
    std::string function;
    std::size_t offset = 0;     ///< of the '('
    int commas = 0;
    bool after_power = false;   ///< a '^' at this level with no other operator since
  };

  void emit(std::string_view s) { emit(s, s); }
  void emit(std::string_view exact, std::string_view shape) {
    if (!out_.empty()) out_ += ' ', shape_ += ' ';
    out_ += exact;
    shape_ += shape;
  }

  void operand_start(const Token& t) {
    if (!expect_operand_)
      throw ExpressionError(t.offset, fmt::format("missing operator before '{}'", t.text));
  }

  void number(const Token& t) {
    operand_start(t);
    try {
      const GiNaC::numeric value = exact_decimal(t.text);
      std::ostringstream exact;
      exact << value;
      emit("(" + exact.str() + ")", placeholder(numbers_.size()));
      numbers_.push_back({value, t.offset});
    } catch (const std::invalid_argument& e) {
      throw ExpressionError(t.offset, e.what());
    }
    operand_done();
  }

  void identifier(const Token& t) {
    operand_start(t);
    const auto& functions = expression_functions();
    const bool called = pos_ + 1 < tokens_.size() && tokens_[pos_ + 1].kind == Tok::LParen;
    if (called) {
      if (functions.find(t.text) == functions.end()) {
        if (symbols_.find(t.text) || t.text == "pi")
          throw ExpressionError(t.offset, fmt::format("'{}' is not a function", t.text));
        throw ExpressionError(t.offset, fmt::format("unknown function '{}'{}", t.text,
                                                    did_you_mean(t.text, function_names())));
      }
      if (t.text == "sign") {
        // Not differentiable at 0: refused where the field is differentiated.
        if (field_.differentiated)
          throw ExpressionError(t.offset, not_differentiable_message(field_.name, "sign() is"));
        uses_.not_differentiable = "sign";
      }
      const std::string_view reciprocal = reciprocal_function(t.text);
      emit(t.text == "sign" ? std::string("csgn")
           : reciprocal.empty() ? std::string(t.text)
                                : "(1/" + std::string(reciprocal));
      open(tokens_[++pos_], true, std::string(t.text));
      return;
    }
    if (functions.find(t.text) != functions.end())
      throw ExpressionError(t.offset,
                            fmt::format("'{0}' is a function; write {0}(...)", t.text));
    if (t.text != "pi") check_symbol(t);
    emit(t.text);
    operand_done();
  }

  void check_symbol(const Token& t) {
    const SymbolTable::Entry* entry = symbols_.find(t.text);
    if (entry && entry->kind == SymbolKind::Definition) {
      check_definition(t, *entry);
      return;
    }
    if (!entry) {
      std::vector<std::string> candidates = symbols_.names_of(field_.allowed);
      for (const std::string& d : symbols_.names_of({SymbolKind::Definition}))
        if (symbols_.find(d)->defined) candidates.push_back(d);  // those it may use
      candidates.push_back("pi");
      const auto functions = function_names();
      candidates.insert(candidates.end(), functions.begin(), functions.end());
      throw ExpressionError(t.offset, fmt::format("unknown symbol '{}' in {}{}", t.text,
                                                  field_.name, did_you_mean(t.text, candidates)));
    }
    if (std::find(field_.allowed.begin(), field_.allowed.end(), entry->kind) ==
        field_.allowed.end())
      throw ExpressionError(t.offset, fmt::format("{}; '{}' is {}{}", allowed_clause(field_),
                                                  t.text, describe(entry->kind),
                                                  entry->kind == SymbolKind::Design
                                                      ? kDesignConstantHint : ""));
    record(entry->kind, std::string(t.text));
  }

  /// A definition may stand where every name it uses may.
  void check_definition(const Token& t, const SymbolTable::Entry& entry) {
    if (!entry.defined)
      throw ExpressionError(
          t.offset, field_.definition == t.text
                        ? fmt::format("definition '{}' uses itself", t.text)
                        : fmt::format("'{}' is defined later in [definitions] (line {}); a "
                                      "definition may only use those above it, so none can "
                                      "depend on itself",
                                      t.text, entry.line));
    for (const auto& [kind, name] : entry.uses.kinds) {
      if (std::find(field_.allowed.begin(), field_.allowed.end(), kind) == field_.allowed.end())
        throw ExpressionError(t.offset, fmt::format("{}; '{}' is a definition that uses '{}', {}{}",
                                                    allowed_clause(field_), t.text, name,
                                                    describe(kind),
                                                    kind == SymbolKind::Design
                                                        ? kDesignConstantHint : ""));
      record(kind, name);
    }
    if (!entry.uses.not_differentiable.empty()) {
      if (field_.differentiated)
        throw ExpressionError(t.offset, not_differentiable_message(
                                            field_.name, fmt::format("'{}' calls {}(), which is", t.text,
                                                                     entry.uses.not_differentiable)));
      uses_.not_differentiable = entry.uses.not_differentiable;
    }
    used_definitions_.emplace_back(t.text);
  }

  void record(SymbolKind kind, const std::string& name) {
    for (const auto& [k, n] : uses_.kinds)
      if (k == kind) return;
    uses_.kinds.emplace_back(kind, name);
  }

  void op(const Token& t) {
    Frame& frame = frames_.back();
    if (expect_operand_) {
      if (t.text != "+" && t.text != "-")
        throw ExpressionError(t.offset, fmt::format("expected an operand before '{}'", t.text));
      // GiNaC reads a sign as "0 - <rest of the expression>", which is only
      // right where the rest is the whole operand: at the start of an
      // expression, after '(' and after ','.
      const bool sign_allowed = pos_ == 0 || tokens_[pos_ - 1].kind == Tok::LParen ||
                                tokens_[pos_ - 1].kind == Tok::Comma;
      if (!sign_allowed)
        throw ExpressionError(t.offset,
                              fmt::format("a sign right after '{0}' needs parentheses: "
                                          "write '{0}({1}...)'",
                                          tokens_[pos_ - 1].text, t.text));
    } else if (t.text == "^") {
      if (frame.after_power)
        throw ExpressionError(t.offset, "'a^b^c' is ambiguous; add parentheses");
      frame.after_power = true;
    } else {
      frame.after_power = false;
    }
    emit(t.text);
    expect_operand_ = true;
  }

  void open(const Token& paren, bool call, std::string function) {
    // GiNaC's parser recurses once per level: bound the depth of its stack.
    if (frames_.size() > static_cast<std::size_t>(limits::kNestingDepth))
      throw ExpressionError(paren.offset, fmt::format("parentheses and function calls nested "
                                                      "deeper than {} levels",
                                                      limits::kNestingDepth));
    Frame frame;
    frame.call = call;
    frame.function = std::move(function);
    frame.offset = paren.offset;
    frames_.push_back(frame);
    emit("(");
    expect_operand_ = true;
  }

  void close(const Token& t) {
    if (frames_.size() == 1) throw ExpressionError(t.offset, "unmatched ')'");
    const Frame frame = frames_.back();
    const bool empty = tokens_[pos_ - 1].kind == Tok::LParen;
    if (expect_operand_ && !(frame.call && empty))
      throw ExpressionError(t.offset, "expected an operand before ')'");
    if (frame.call) {
      const int args = empty ? 0 : frame.commas + 1;
      const int arity = expression_functions().find(frame.function)->second;
      if (args != arity)
        throw ExpressionError(t.offset, fmt::format("{} takes {} argument{}, got {}",
                                                    frame.function, arity,
                                                    arity == 1 ? "" : "s", args));
    } else if (empty) {
      throw ExpressionError(t.offset, "expected an operand before ')'");
    }
    frames_.pop_back();
    emit(frame.call && !reciprocal_function(frame.function).empty() ? "))" : ")");
    operand_done();
  }

  void comma(const Token& t) {
    Frame& frame = frames_.back();
    if (!frame.call)
      throw ExpressionError(t.offset, "',' outside the argument list of a function");
    if (expect_operand_) throw ExpressionError(t.offset, "expected an operand before ','");
    ++frame.commas;
    frame.after_power = false;
    emit(",");
    expect_operand_ = true;
  }

  void finish() const {
    if (tokens_.empty()) throw ExpressionError(0, "empty expression");
    if (frames_.size() > 1) throw ExpressionError(frames_.back().offset, "unclosed '('");
    if (expect_operand_) {
      const Token& last = tokens_.back();
      throw ExpressionError(last.offset, fmt::format("expression ends after '{}'", last.text));
    }
  }

  void operand_done() { expect_operand_ = false; }

  static std::vector<std::string> function_names() {
    std::vector<std::string> names;
    for (const auto& [name, arity] : expression_functions()) names.push_back(name);
    return names;
  }

  const ExpressionField& field_;
  const SymbolTable& symbols_;
  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
  std::vector<Frame> frames_;
  bool expect_operand_ = true;
  std::string out_, shape_;
  std::vector<Number> numbers_;
  ExpressionUses uses_;
  std::vector<std::string> used_definitions_;
};

/// Estimates, on the expression GiNaC read from Scanner::shape() (numbers as
/// placeholder symbols, so nothing was computed), what evaluating and
/// expanding the real expression would cost, and refuses what exceeds
/// input_limits.hpp. Estimates are upper bounds of the kind "expanding a
/// power of a sum of t terms to the e gives C(t + e - 1, e) terms".
class CostEstimate {
 public:
  CostEstimate(const std::vector<Scanner::Number>& numbers, const GiNaC::exmap& placeholders,
               std::map<GiNaC::ex, ExpressionCost, GiNaC::ex_is_less> definitions,
               const std::string& field)
      : numbers_(numbers), field_(field), definitions_(std::move(definitions)) {
    for (const auto& [symbol, index] : placeholders)
      index_[symbol] = static_cast<std::size_t>(GiNaC::ex_to<GiNaC::numeric>(index).to_int());
  }

  ExpressionCost check(const GiNaC::ex& shape) { return visit(shape); }

 private:
  struct Info : ExpressionCost {
    std::size_t offset = kNowhere;  ///< of its first number
    std::size_t at = kNowhere;      ///< where to point when it is too much, if not there
  };
  static constexpr std::size_t kNowhere = std::numeric_limits<std::size_t>::max();

  static Info merge_offsets(Info info, const Info& other) {
    info.offset = std::min(info.offset, other.offset);
    return info;
  }

  Info visit(const GiNaC::ex& e) {
    Info info = node(e);
    if (info.degree > limits::kDegree)
      fail(info, fmt::format("{} would have degree about {:.0f} if expanded; the limit is {:.0f}",
                             field_, info.degree, limits::kDegree));
    if (info.terms > limits::kExpandedTerms)
      fail(info, fmt::format("{} would have about {:.6g} terms if expanded; the limit is {:.0f}",
                             field_, info.terms, limits::kExpandedTerms));
    if (info.constant && info.digits > limits::kConstantDigits)
      fail(info, fmt::format("a constant in {} would have about {:.6g} digits; the limit is {:.0f}",
                             field_, info.digits, limits::kConstantDigits));
    if (info.exponentials > limits::kExponentialNesting)
      fail(info, fmt::format("{} nests exponentials (exp, sinh, cosh, x^y) {} deep; the limit "
                             "is {}", field_, info.exponentials, limits::kExponentialNesting));
    if (info.nodes > limits::kWrittenOutNodes)
      fail(info, fmt::format("{} would have about {:.6g} nodes with its definitions written "
                             "out; the limit is {:.0f}", field_, info.nodes,
                             limits::kWrittenOutNodes));
    return info;
  }

  [[noreturn]] static void fail(const Info& info, const std::string& message) {
    const std::size_t at = info.at != kNowhere ? info.at : info.offset;
    throw ExpressionError(at != kNowhere ? at : 0, message);
  }

  /// About log10 of the larger of the numerator and denominator of `x`: the
  /// size of its exact form.
  static double digits_of(const GiNaC::numeric& x) {
    if (!x.is_rational()) return x.is_zero() ? 0 : std::log10(std::abs(x.to_double()));
    const auto digits = [](const GiNaC::numeric& n) {
      // int_length is the number of bits; below 1000 bits a double is exact enough.
      const double bits = static_cast<double>(n.int_length());
      return bits < 1000 ? std::log10(std::max(1.0, std::abs(n.to_double())))
                         : bits * std::log10(2.0);
    };
    return std::max(digits(x.numer()), digits(x.denom()));
  }

  Info node(const GiNaC::ex& e) {
    Info info = node_of_tree(e);
    if (!GiNaC::is_a<GiNaC::symbol>(e) && !GiNaC::is_a<GiNaC::numeric>(e)) {
      info.nodes = 1;
      for (const auto& child : e) info.nodes += nodes_.at(child);
    }
    nodes_[e] = info.nodes;
    return info;
  }

  Info node_of_tree(const GiNaC::ex& e) {
    Info info;
    if (GiNaC::is_a<GiNaC::numeric>(e)) {
      const auto& x = GiNaC::ex_to<GiNaC::numeric>(e);  // GiNaC's own: 1/2 of sqrt, -1
      info.digits = digits_of(x);
      info.value = info.digits < 300 ? x.real().to_double() : HUGE_VAL;
      return info;
    }
    if (GiNaC::is_a<GiNaC::symbol>(e)) {
      if (const auto it = definitions_.find(e); it != definitions_.end()) {
        static_cast<ExpressionCost&>(info) = it->second;
        return info;
      }
      if (const auto it = index_.find(e); it != index_.end()) {
        const Scanner::Number& n = numbers_.at(it->second);
        info.digits = digits_of(n.value);
        info.value = info.digits < 300 ? n.value.to_double() : HUGE_VAL;
        info.offset = n.offset;
        return info;
      }
      info.constant = false;
      info.degree = 1;
      return info;
    }
    if (GiNaC::is_a<GiNaC::constant>(e)) {  // pi
      info.value = M_PI;
      return info;
    }
    std::vector<Info> args;
    for (const auto& child : e) args.push_back(visit(child));
    for (const Info& a : args) info = merge_offsets(info, a);
    const auto all_constant = [&] {
      return std::all_of(args.begin(), args.end(), [](const Info& a) { return a.constant; });
    };
    if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
      const bool sum = GiNaC::is_a<GiNaC::add>(e);
      info.constant = all_constant();
      info.value = sum ? 0 : 1;
      info.terms = sum ? 0 : 1;
      for (const Info& a : args) {
        info.value = sum ? info.value + a.value : info.value * a.value;
        info.digits = sum ? std::max(info.digits, a.digits) : info.digits + a.digits;
        info.degree = sum ? std::max(info.degree, a.degree) : info.degree + a.degree;
        info.terms = sum ? info.terms + a.terms : info.terms * a.terms;
        info.exponentials = std::max(info.exponentials, a.exponentials);
      }
      if (sum) info.digits += std::log10(static_cast<double>(args.size()));
      return info;
    }
    if (GiNaC::is_a<GiNaC::power>(e)) {
      const Info& base = args.at(0);
      const Info& exponent = args.at(1);
      info.exponentials = std::max(base.exponentials, exponent.exponentials);
      if (!exponent.constant) {  // x^y = exp(y log x)
        info.constant = false;
        info.degree = 1;
        ++info.exponentials;
        return info;
      }
      // Point at the exponent, the number that decides.
      info.at = exponent.offset;
      const double power = std::abs(exponent.value);
      if (!(power <= limits::kExponent))
        fail(info, fmt::format("the exponent of a power in {} must be at most {:.0f} in "
                               "magnitude, got {:.6g}", field_, limits::kExponent,
                               exponent.value));
      info.constant = base.constant;
      info.value = std::pow(base.value, exponent.value);
      info.digits = base.digits * power;
      info.degree = base.degree * power;
      const bool whole = power == std::floor(power);
      // Terms of an expanded power of a sum of t terms: C(t + e - 1, e).
      info.terms = whole && power >= 2 && base.terms > 1
                       ? std::exp(std::lgamma(base.terms + power) - std::lgamma(power + 1) -
                                  std::lgamma(base.terms))
                       : base.terms;
      return info;
    }
    // A function of one or two arguments: opaque, unless its argument is
    // constant.
    const std::string name = GiNaC::is_a<GiNaC::function>(e)
                                 ? GiNaC::ex_to<GiNaC::function>(e).get_name()
                                 : std::string();
    info.constant = all_constant();
    info.degree = info.constant ? 0 : 1;
    for (const Info& a : args) info.exponentials = std::max(info.exponentials, a.exponentials);
    if (name == "exp" || name == "sinh" || name == "cosh") ++info.exponentials;
    if (info.constant && args.size() == 1) {
      const double x = args[0].value;
      static const std::map<std::string, double (*)(double)> functions = {
          {"sin", std::sin},   {"cos", std::cos},     {"tan", std::tan},   {"asin", std::asin},
          {"acos", std::acos}, {"atan", std::atan},   {"sinh", std::sinh}, {"cosh", std::cosh},
          {"tanh", std::tanh}, {"asinh", std::asinh}, {"acosh", std::acosh},
          {"atanh", std::atanh}, {"exp", std::exp},   {"log", std::log},   {"abs", std::fabs}};
      const auto f = functions.find(name);
      // Not an exact number: GiNaC keeps exp(3) as it is.
      info.value = f != functions.end() ? f->second(x) : std::numeric_limits<double>::quiet_NaN();
      info.digits = 0;
    }
    return info;
  }

  const std::vector<Scanner::Number>& numbers_;
  const std::string& field_;
  std::map<GiNaC::ex, std::size_t, GiNaC::ex_is_less> index_;
  /// The definitions' placeholders and what each costs written out.
  std::map<GiNaC::ex, ExpressionCost, GiNaC::ex_is_less> definitions_;
  /// Tree nodes of each subexpression visited (its children are visited first).
  std::map<GiNaC::ex, double, GiNaC::ex_is_less> nodes_;
};

/// GiNaC's message without its "parse error at line 0, column 0" prefix,
/// its "[GiNaC::...]" C++ location suffix and a "function(): " prefix.
std::string clean_ginac_message(std::string message) {
  if (const auto bracket = message.find("\n["); bracket != std::string::npos)
    message.erase(bracket);
  const std::string parse_prefix = "parse error at line ";
  if (const auto at = message.find(parse_prefix); at != std::string::npos) {
    const auto colon = message.find(": ", at);
    if (colon != std::string::npos) message.erase(0, colon + 2);
  }
  if (const auto call = message.find("(): "); call != std::string::npos &&
                                              message.find(' ') > call)
    message.erase(0, call + 4);
  while (!message.empty() && (message.back() == '\n' || message.back() == ' '))
    message.pop_back();
  return message;
}

}  // namespace

std::string describe(SymbolKind kind) {
  switch (kind) {
    case SymbolKind::Coordinate: return "a coordinate";
    case SymbolKind::Velocity: return "a velocity";
    case SymbolKind::Acceleration: return "an acceleration";
    case SymbolKind::Momentum: return "a momentum";
    case SymbolKind::Parameter: return "a parameter";
    case SymbolKind::Gain: return "a gain";
    case SymbolKind::Design: return "a design constant";
    case SymbolKind::Uncertain: return "an uncertain parameter";
    case SymbolKind::Estimate: return "the estimate of an uncertain parameter";
    case SymbolKind::Input: return "an input";
    case SymbolKind::Definition: return "a definition";
  }
  return {};
}

void SymbolTable::add(const std::string& name, const GiNaC::ex& symbol, SymbolKind kind) {
  Entry entry;
  entry.symbol = symbol;
  entry.kind = kind;
  entries_.emplace_back(name, entry);
}

void SymbolTable::declare_definition(const std::string& name, int line) {
  Entry entry;
  entry.kind = SymbolKind::Definition;
  entry.line = line;
  entries_.emplace_back(name, entry);
}

void SymbolTable::define(const std::string& name, const GiNaC::ex& value,
                         const ExpressionUses& uses, const ExpressionCost& cost) {
  for (auto& [entry_name, entry] : entries_)
    if (entry_name == name) {
      entry.symbol = value;
      entry.uses = uses;
      entry.cost = cost;
      entry.defined = true;
    }
}

const SymbolTable::Entry* SymbolTable::find(std::string_view name) const {
  for (const auto& [entry_name, entry] : entries_)
    if (entry_name == name) return &entry;
  return nullptr;
}

std::vector<std::string> SymbolTable::names_of(const std::vector<SymbolKind>& kinds) const {
  std::vector<std::string> names;
  for (const auto& [name, entry] : entries_)
    if (std::find(kinds.begin(), kinds.end(), entry.kind) != kinds.end()) names.push_back(name);
  return names;
}

const std::map<std::string, int, std::less<>>& expression_functions() {
  static const std::map<std::string, int, std::less<>> functions = {
      {"sin", 1},   {"cos", 1},   {"tan", 1},   {"asin", 1},  {"acos", 1},  {"atan", 1},
      {"sinh", 1},  {"cosh", 1},  {"tanh", 1},  {"asinh", 1}, {"acosh", 1}, {"atanh", 1},
      {"exp", 1},   {"log", 1},   {"sqrt", 1},  {"abs", 1},   {"pow", 2},
      {"sec", 1},   {"csc", 1},   {"cot", 1},   {"sign", 1}};
  return functions;
}



GiNaC::ex parse_expression(std::string_view text, const ExpressionField& field,
                           const SymbolTable& symbols, ExpressionUses* uses,
                           ExpressionCost* cost) {
  if (text.size() > limits::kExpressionBytes)
    throw ExpressionError(0, fmt::format("{} is {} bytes long; the limit is {} (64 KiB)",
                                         field.name, text.size(), limits::kExpressionBytes));
  Scanner scanner(text, field, symbols);
  const std::string checked = scanner.run();

  GiNaC::symtab table;
  for (const auto& name : symbols.names_of(field.allowed))
    table[name] = symbols.find(name)->symbol;
  table["pi"] = GiNaC::Pi;

  // First the shape, numbers and definitions as symbols: what would the real
  // thing cost?
  {
    GiNaC::symtab shape_table = table;
    std::map<GiNaC::ex, ExpressionCost, GiNaC::ex_is_less> definitions;
    for (const std::string& name : scanner.used_definitions()) {
      if (shape_table.count(name)) continue;
      const SymbolTable::Entry& entry = *symbols.find(name);
      const GiNaC::symbol placeholder("definition__" + name);
      shape_table[name] = placeholder;
      definitions[placeholder] = entry.cost;
      table[name] = entry.symbol;  // the real expression: its value written out
    }
    GiNaC::exmap placeholders;
    for (std::size_t i = 0; i < scanner.numbers().size(); ++i) {
      const GiNaC::symbol placeholder(Scanner::placeholder(i));
      shape_table[Scanner::placeholder(i)] = placeholder;
      placeholders[placeholder] = static_cast<long>(i);
    }
    GiNaC::parser shape_reader(shape_table, /*strict=*/true);
    GiNaC::ex shape;
    try {
      shape = shape_reader(scanner.shape());
    } catch (const std::exception& e) {
      throw ExpressionError(0, "invalid expression: " + clean_ginac_message(e.what()));
    }
    const ExpressionCost estimate =
        CostEstimate(scanner.numbers(), placeholders, std::move(definitions), field.name)
            .check(shape);
    if (cost) *cost = estimate;
  }
  if (uses) *uses = scanner.uses();

  GiNaC::parser reader(table, /*strict=*/true);
  // The scan above leaves GiNaC only evaluation errors: poles (1/0, log(0))
  // and whatever a later GiNaC may add.
  try {
    return reader(checked);
  } catch (const GiNaC::pole_error& e) {
    throw ExpressionError(0, "singular expression: " + clean_ginac_message(e.what()));
  } catch (const std::exception& e) {
    throw ExpressionError(0, "invalid expression: " + clean_ginac_message(e.what()));
  }
}

}  // namespace idapbc
