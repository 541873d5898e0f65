#include "zero/zero_tester.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

#include "zero/expression_size.hpp"
#include "zero/magnitude.hpp"

namespace idapbc {
namespace {

using GiNaC::ex;
using GiNaC::numeric;

constexpr int kDrawsPerPoint = 4;

std::string to_text(const ex& e) {
  std::ostringstream out;
  out << e;
  return out.str();
}

/// Sets GiNaC::Digits for a scope and restores it, also on exceptions.
class ScopedDigits {
 public:
  explicit ScopedDigits(long digits) : saved_(GiNaC::Digits) { GiNaC::Digits = digits; }
  ~ScopedDigits() { GiNaC::Digits = saved_; }
  ScopedDigits(const ScopedDigits&) = delete;
  ScopedDigits& operator=(const ScopedDigits&) = delete;

 private:
  long saved_;
};

struct Evaluation {
  double value;     ///< r(x)
  double relative;  ///< |r(x)| / magnitude(x)
};

/// Whether every exponential of `e` (exp, sinh, cosh, and powers with a
/// non-constant exponent) has an argument of at most kMaxExponent in
/// magnitude at the point, innermost first. CLN computes exp(1e13) exactly
/// enough to size exp(exp(1e13)) in memory: an allocation of terabytes, so
/// such a point is treated as one where the residual is undefined.
constexpr double kMaxExponent = 1e4;

bool exponents_bounded(const ex& e, const GiNaC::exmap& point) {
  for (std::size_t i = 0; i < e.nops(); ++i)
    if (!exponents_bounded(e.op(i), point)) return false;
  ex argument;
  if (GiNaC::is_a<GiNaC::function>(e)) {
    const std::string name = GiNaC::ex_to<GiNaC::function>(e).get_name();
    if (name != "exp" && name != "sinh" && name != "cosh") return true;
    argument = e.op(0);
  } else if (GiNaC::is_exactly_a<GiNaC::power>(e) && !GiNaC::is_a<numeric>(e.op(1))) {
    argument = e.op(1) * GiNaC::log(GiNaC::abs(e.op(0)) + 1);
  } else {
    return true;
  }
  const ex value = argument.subs(point, GiNaC::subs_options::no_pattern).evalf();
  if (!GiNaC::is_a<numeric>(value)) return false;
  return GiNaC::abs(GiNaC::ex_to<numeric>(value)) <= numeric(kMaxExponent);
}

/// r at the point, or nothing where r is undefined, complex or not a number.
std::optional<Evaluation> evaluate(const ex& residual, const GiNaC::exmap& point) {
  try {
    if (!exponents_bounded(residual, point)) return std::nullopt;
    const ex value = residual.subs(point, GiNaC::subs_options::no_pattern).evalf();
    if (!GiNaC::is_a<numeric>(value) || !GiNaC::ex_to<numeric>(value).is_real()) {
      return std::nullopt;
    }
    const numeric& r = GiNaC::ex_to<numeric>(value);
    double relative = 0;
    if (!r.is_zero()) {
      const numeric scale = magnitude(residual, point);
      relative = scale.is_zero() ? std::numeric_limits<double>::infinity()
                                 : (GiNaC::abs(r) / scale).to_double();
    }
    return Evaluation{r.to_double(), relative};
  } catch (const std::exception&) {  // pole_error, domain_error, CLN overflow
    return std::nullopt;
  }
}

void validate(const std::vector<SampleBox>& boxes, const ZeroOptions& options) {
  std::set<ex, GiNaC::ex_is_less> seen;
  for (const SampleBox& box : boxes) {
    if (!GiNaC::is_a<GiNaC::symbol>(box.symbol)) {
      throw std::invalid_argument(
          fmt::format("zero test: a sample box needs a symbol, got {}", to_text(box.symbol)));
    }
    if (!std::isfinite(box.lo) || !std::isfinite(box.hi) || !(box.lo < box.hi)) {
      throw std::invalid_argument(fmt::format(
          "zero test: sample box for {} must be a finite interval lo < hi, got [{}, {}]",
          to_text(box.symbol), box.lo, box.hi));
    }
    if (!seen.insert(box.symbol).second) {
      throw std::invalid_argument(
          fmt::format("zero test: two sample boxes for {}", to_text(box.symbol)));
    }
  }
  if (options.points < 1) {
    throw std::invalid_argument(
        fmt::format("zero test: expected points >= 1, got {}", options.points));
  }
  if (options.digits < 1) {
    throw std::invalid_argument(
        fmt::format("zero test: expected digits >= 1, got {}", options.digits));
  }
  if (!(options.tolerance >= 0)) {
    throw std::invalid_argument(
        fmt::format("zero test: expected tolerance >= 0, got {}", options.tolerance));
  }
}

bool has_box(const std::vector<SampleBox>& boxes, const ex& symbol) {
  return std::any_of(boxes.begin(), boxes.end(),
                     [&](const SampleBox& box) { return box.symbol.is_equal(symbol); });
}

void require_boxes(const std::vector<SampleBox>& boxes, const DependentSymbols& dependent,
                   const ex& residual) {
  // Sorted by name: GiNaC's ex_is_less orders symbols by a hash that mixes
  // in an address, so its order (and a message built from it) changes
  // from run to run.
  std::set<std::string> missing;
  for (auto it = residual.preorder_begin(); it != residual.preorder_end(); ++it) {
    if (GiNaC::is_a<GiNaC::symbol>(*it) && !has_box(boxes, *it) &&
        std::none_of(dependent.symbols.begin(), dependent.symbols.end(),
                     [&](const ex& d) { return d.is_equal(*it); }))
      missing.insert(to_text(*it));
  }
  if (missing.empty()) return;
  std::string names;
  for (const std::string& name : missing) names += (names.empty() ? "" : ", ") + name;
  throw std::invalid_argument(fmt::format("zero test: no sample box for {}", names));
}

}  // namespace

ZeroTester::ZeroTester(std::vector<SampleBox> boxes, ZeroOptions options,
                       DependentSymbols dependent)
    : boxes_(std::move(boxes)), options_(options), dependent_(std::move(dependent)) {
  validate(boxes_, options_);
}

ZeroVerdict ZeroTester::test(const ex& residual) const {
  require_boxes(boxes_, dependent_, residual);
  ZeroVerdict verdict;
  if (!within_budget(residual, options_.symbolic_budget)) {
    verdict.simplified = residual;
    verdict.over_budget = true;
    return certify(residual, std::move(verdict));
  }
  verdict.simplified = simplify_radicals(residual);
  if (verdict.simplified.is_zero()) {
    verdict.is_zero = true;
    verdict.method = ZeroMethod::Symbolic;
    return verdict;
  }
  return certify(residual, std::move(verdict));
}

ZeroVerdict ZeroTester::certify(const ex& residual, ZeroVerdict verdict) const {
  const ScopedDigits precision(options_.digits);
  verdict.method = ZeroMethod::Numeric;
  verdict.digits = options_.digits;

  // A dependent symbol (an entry of M^-1, say) varies with every boxed
  // symbol, so then every box counts.
  const bool has_dependent = std::any_of(dependent_.symbols.begin(), dependent_.symbols.end(),
                                         [&](const ex& d) { return residual.has(d); });
  std::vector<std::size_t> present;  // boxes of the residual's free symbols
  for (std::size_t i = 0; i < boxes_.size(); ++i) {
    if (has_dependent || residual.has(boxes_[i].symbol)) present.push_back(i);
  }
  // Every point would be the same one.
  const int wanted = present.empty() ? 1 : options_.points;
  const int max_draws = kDrawsPerPoint * wanted;

  PointSampler sampler(boxes_, options_.seed);
  for (int draws = 0; draws < max_draws && verdict.points < wanted; ++draws) {
    const std::vector<numeric> coordinates = sampler.next();
    GiNaC::exmap point;
    for (std::size_t i = 0; i < boxes_.size(); ++i) point[boxes_[i].symbol] = coordinates[i];
    if (dependent_.complete && !dependent_.complete(point)) continue;  // e.g. M singular here

    const std::optional<Evaluation> at = evaluate(residual, point);
    if (!at) continue;
    ++verdict.points;
    verdict.max_relative_residual = std::max(verdict.max_relative_residual, at->relative);
    if (!(at->relative <= options_.tolerance)) {
      for (std::size_t i : present) {
        verdict.counterexample.emplace_back(boxes_[i].symbol, coordinates[i].to_double());
      }
      verdict.counterexample_value = at->value;
      return verdict;
    }
  }
  if (verdict.points < wanted) {
    verdict.note = fmt::format(
        "the residual could be evaluated at only {} of {} points ({} drawn; it is undefined or "
        "complex at the others)",
        verdict.points, wanted, max_draws);
    return verdict;
  }
  verdict.is_zero = true;
  return verdict;
}

std::string describe(const ZeroVerdict& verdict) {
  if (verdict.method == ZeroMethod::Symbolic) return "symbolic";
  return fmt::format("numeric certificate ({} point{}, {} digits)", verdict.points,
                     verdict.points == 1 ? "" : "s", verdict.digits);
}

std::string explain(const ZeroVerdict& verdict) {
  if (verdict.is_zero && verdict.method == ZeroMethod::Symbolic) return "zero (symbolic)";
  if (verdict.is_zero) {
    return fmt::format("zero ({}, max relative residual {:.2g})", describe(verdict),
                       verdict.max_relative_residual);
  }
  const std::string residual = to_text(verdict.simplified);
  if (!verdict.note.empty()) return fmt::format("not decided: {}: {}", residual, verdict.note);
  std::string where;
  for (const auto& [symbol, value] : verdict.counterexample) {
    where += fmt::format("{}{} = {}", where.empty() ? " at " : ", ", to_text(symbol), value);
  }
  return fmt::format("not zero: {} = {:.6g}{} ({})", residual, verdict.counterexample_value, where,
                     describe(verdict));
}

}  // namespace idapbc
