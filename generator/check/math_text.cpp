#include "check/math_text.hpp"

#include "zero/expression_size.hpp"

#include <sstream>
#include <vector>

#include "emit/codegen_error.hpp"
#include "emit/expression_printer.hpp"

namespace idapbc {

namespace {

void collect_symbols(const GiNaC::ex& e, NameTable& names) {
  if (GiNaC::is_a<GiNaC::symbol>(e)) {
    names.emplace(e, GiNaC::ex_to<GiNaC::symbol>(e).get_name());
    return;
  }
  for (const GiNaC::ex& operand : e) collect_symbols(operand, names);
}

}  // namespace

std::string math_text(const GiNaC::ex& e) {
  NameTable names;
  collect_symbols(e, names);
  try {
    return print_expression(e, Language::Math, names);
  } catch (const CodegenError&) {
    // A node the printer does not know (an unevaluated derivative, say):
    // GiNaC's text is still correct, only its order may vary between runs.
    std::ostringstream out;
    out << e;
    return out.str();
  }
}

namespace {

/// Each factor of a product (and the base of a power) expanded: factor()
/// returns its factors collected in an order of its own choosing, which is
/// GiNaC's run-dependent term order.
GiNaC::ex expand_factors(const GiNaC::ex& e) {
  if (GiNaC::is_exactly_a<GiNaC::mul>(e)) {
    GiNaC::ex out = 1;
    for (std::size_t i = 0; i < e.nops(); ++i) out *= expand_factors(e.op(i));
    return out;
  }
  if (GiNaC::is_exactly_a<GiNaC::power>(e)) return GiNaC::pow(expand_factors(e.op(0)), e.op(1));
  return GiNaC::expand(e);
}

}  // namespace

namespace {

/// b^e -> s^(e/a) wherever e/a is an integer, for a pattern b^a that s
/// names (GiNaC's algebraic subs misses b^(-3/2) for b^(1/2)).
struct FoldPower : GiNaC::map_function {
  GiNaC::ex base, exponent, symbol;
  GiNaC::ex operator()(const GiNaC::ex& e) override {
    if (GiNaC::is_exactly_a<GiNaC::power>(e) && e.op(0).is_equal(base)) {
      const GiNaC::ex ratio = e.op(1) / exponent;
      if (GiNaC::is_a<GiNaC::numeric>(ratio) && GiNaC::ex_to<GiNaC::numeric>(ratio).is_integer())
        return GiNaC::pow(symbol, ratio);
    }
    return e.map(*this);
  }
};

}  // namespace

GiNaC::ex fold_definitions(const GiNaC::ex& e, const std::vector<Definition>& definitions) {
  // In file order, each value itself folded by those above it: once r2
  // stands for L^2 + q1^2, r = sqrt(L^2 + q1^2) is found as sqrt(r2).
  GiNaC::ex out = e;
  GiNaC::exmap above;
  for (const Definition& d : definitions) {
    GiNaC::ex pattern;
    try {
      pattern = d.value.subs(above, GiNaC::subs_options::algebraic);
    } catch (const std::exception&) {
      pattern = d.value;
    }
    if (GiNaC::is_a<GiNaC::numeric>(pattern)) continue;  // 2 -> c everywhere would mislead
    try {
      // GiNaC matches whole positive powers of a pattern: 1/r^3 needs 1/r.
      const GiNaC::exmap both{{pattern, d.symbol}, {GiNaC::pow(pattern, -1), GiNaC::pow(d.symbol, -1)}};
      out = out.subs(both, GiNaC::subs_options::algebraic);
      if (GiNaC::is_exactly_a<GiNaC::power>(pattern)) {
        FoldPower fold;
        fold.base = pattern.op(0);
        fold.exponent = pattern.op(1);
        fold.symbol = d.symbol;
        out = fold(out);
      }
      above[pattern] = d.symbol;
    } catch (const std::exception&) {
      // GiNaC may refuse a pattern it cannot match: leave that one out.
    }
  }
  return out;
}

GiNaC::ex readable(const GiNaC::ex& input, const std::vector<Definition>& definitions) {
  if (definitions.empty()) return readable(input);
  if (!within_budget(input, kSimplifyBudget)) return fold_definitions(input, definitions);
  std::vector<GiNaC::ex> forms{input, readable(input)};
  // The forms readable() compares, each folded: a factored one may show a
  // definition that the shortest unfolded form has expanded away.
  try {
    forms.push_back(expand_factors(GiNaC::factor(GiNaC::normal(input))));
  } catch (const std::exception&) {
  }
  try {
    forms.push_back(GiNaC::collect_common_factors(input));
  } catch (const std::exception&) {
  }
  GiNaC::ex best;
  std::string best_text;
  for (const GiNaC::ex& form : forms) {
    if (!within_budget(form, kSimplifyBudget)) continue;
    const GiNaC::ex folded = fold_definitions(form, definitions);
    const std::string text = math_text(folded);
    if (best_text.empty() || text.size() < best_text.size() ||
        (text.size() == best_text.size() && text < best_text)) {
      best = folded;
      best_text = text;
    }
  }
  return best_text.empty() ? input : best;
}

GiNaC::ex readable(const GiNaC::ex& input) {
  // factor() and normal() can grow without bound on large expressions.
  if (!within_budget(input, kSimplifyBudget)) return input;
  // Start from a form that does not depend on how the expression was built:
  // the expanded numerator over the expanded denominator. The rewritings
  // below follow GiNaC's internal term order, which changes with memory
  // addresses from run to run; from the same expanded terms they reach the
  // same results, and ties are broken by the printed text.
  GiNaC::ex e = input;
  try {
    const GiNaC::ex fraction = GiNaC::numer_denom(GiNaC::normal(input));
    const GiNaC::ex canonical = GiNaC::expand(fraction.op(0)) / GiNaC::expand(fraction.op(1));
    if (within_budget(canonical, kSimplifyBudget)) e = canonical;
  } catch (const std::exception&) {
  }
  std::vector<GiNaC::ex> forms{e};
  // Each rewriting is an identity; GiNaC may decline one (throwing) on
  // expressions it cannot treat as polynomials, and then that form is skipped.
  const auto attempt = [&](auto&& rewrite) {
    try {
      forms.push_back(rewrite());
    } catch (const std::exception&) {
    }
  };
  attempt([&] { return GiNaC::collect_common_factors(e); });
  attempt([&] {
    const GiNaC::ex fraction = GiNaC::numer_denom(e);
    return GiNaC::collect_common_factors(fraction.op(0)) / GiNaC::collect_common_factors(fraction.op(1));
  });
  attempt([&] { return expand_factors(GiNaC::factor(e)); });
  GiNaC::ex best = e;
  std::string best_text = math_text(e);
  for (const GiNaC::ex& form : forms) {
    const std::string text = math_text(form);
    if (text.size() < best_text.size() || (text.size() == best_text.size() && text < best_text)) {
      best = form;
      best_text = text;
    }
  }
  return best;
}

std::string math_text(const GiNaC::matrix& a) {
  std::string out = "[";
  for (unsigned i = 0; i < a.rows(); ++i) {
    if (i) out += "; ";
    for (unsigned j = 0; j < a.cols(); ++j) out += (j ? ", " : "") + math_text(a(i, j));
  }
  return out + "]";
}

}  // namespace idapbc
