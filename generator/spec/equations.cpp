// Step 3 of loading: the expressions of [model], [design] and [uncertainty],
// each parsed against the symbols its field may use (docs/mathematics.md §2-§4),
// then the matrix checks.
#include <fmt/format.h>

#include <tuple>

#include "spec/loader_steps.hpp"
#include "spec/matrix_checks.hpp"
#include "spec/numeric_probe.hpp"
#include "spec/suggestion.hpp"
#include "spec/value_reader.hpp"

namespace idapbc {
namespace {

using K = SymbolKind;

// Which symbols each field may use, and whether the checks differentiate it
// (then sign() is refused). Design constants are the controller's: never in
// the plant (M, V, G, Phi).
const ExpressionField kM{"M", {K::Coordinate, K::Parameter}, true};
const ExpressionField kV{"V", {K::Coordinate, K::Parameter}, true};
const ExpressionField kG{"G", {K::Coordinate, K::Parameter}, true};
const ExpressionField kMd{"M_d", {K::Coordinate, K::Parameter, K::Design}, true};
const ExpressionField kVd{"V_d", {K::Coordinate, K::Parameter, K::Gain, K::Design}, true};
const ExpressionField kJ2{"J2", {K::Coordinate, K::Momentum, K::Parameter, K::Gain, K::Design}, true};
const ExpressionField kKv{"Kv", {K::Coordinate, K::Parameter, K::Gain, K::Design}, true};
const ExpressionField kQStar{"q_star", {K::Parameter, K::Design}};
const ExpressionField kPhi{"Phi", {K::Coordinate, K::Velocity, K::Acceleration, K::Parameter}};

/// The number of checking points: the 1e-12 comparisons need few, the rank
/// test wants more than one.
constexpr std::size_t kProbePoints = 20;

void load_model(LoadContext& ctx, const TableReader& t, const ValueReader& values,
                const NumericProbe& probe) {
  Spec& spec = ctx.spec;
  const ParsedMatrix M = values.matrix(t.get("M"), kM, "model.M", spec.n(), spec.n(), "n x n");
  check_symmetric(spec, M, "M", probe);
  spec.M = M.matrix;
  spec.V = values.scalar(t.get("V"), kV, "model.V");
  const ParsedMatrix G = values.matrix(t.get("G"), kG, "model.G", spec.n(), spec.m(), "n x m");
  check_full_column_rank(spec, G, probe);
  spec.G = G.matrix;
}

void load_design(LoadContext& ctx, const TableReader& t, const ValueReader& values,
                 const NumericProbe& probe) {
  Spec& spec = ctx.spec;
  const ParsedMatrix Md = values.matrix(t.get("M_d"), kMd, "design.M_d", spec.n(), spec.n(), "n x n");
  check_symmetric(spec, Md, "M_d", probe);
  spec.M_d = Md.matrix;
  spec.V_d = values.scalar(t.get("V_d"), kVd, "design.V_d");

  const toml::node* J2 = t.find("J2");
  spec.solve_J2 = !J2 || J2->is_string();
  if (J2 && J2->is_string() && J2->as_string()->get() != "solve")
    spec.fail(loc_of(spec, *J2), "'J2' must be \"solve\" or a matrix");
  if (J2 && !spec.solve_J2) {
    const ParsedMatrix j2 = values.matrix(*J2, kJ2, "design.J2", spec.n(), spec.n(), "n x n");
    check_skew(spec, j2, "J2", probe);
    spec.J2 = j2.matrix;
  } else {
    spec.J2.key = "design.J2";
    if (J2) spec.J2.loc = loc_of(spec, *J2);
  }

  const ParsedMatrix Kv = values.matrix(t.get("Kv"), kKv, "design.Kv", spec.m(), spec.m(), "m x m");
  check_symmetric(spec, Kv, "Kv", probe);
  spec.Kv = Kv.matrix;

  const toml::node& q_star = t.get("q_star");
  spec.q_star = values.vector(q_star, kQStar, spec.n(), "n");
  spec.q_star_loc = loc_of(spec, q_star);
}

void load_uncertainty(LoadContext& ctx, const ValueReader& values, const NumericProbe& probe) {
  Spec& spec = ctx.spec;
  const toml::table* table = section(ctx, "uncertainty", false);
  if (!table) {
    spec.Phi.value = GiNaC::matrix(0, static_cast<unsigned>(spec.n()));
    spec.Phi.key = "uncertainty.Phi";
    return;
  }
  const TableReader t(spec, *table, "[uncertainty]", uncertainty_keys());
  const ParsedMatrix Phi =
      values.matrix(t.get("Phi"), kPhi, "uncertainty.Phi", spec.k(), spec.n(), "k x n");
  check_affine_in_accelerations(spec, Phi, probe);
  spec.Phi = Phi.matrix;

  const toml::node& gamma = t.get("gamma");
  spec.gamma = values.constants(gamma, "gamma", spec.k(), "k");
  check_adaptation_gains(spec, gamma, spec.gamma);

  if (const toml::node* law = t.find("law")) {
    const std::string& name = expect_string(spec, *law, "law");
    if (name == "paper")
      spec.law = AdaptiveLaw::Paper;
    else if (name == "matched")
      spec.law = AdaptiveLaw::Matched;
    else
      spec.fail(loc_of(spec, *law), "'law' must be \"paper\" or \"matched\", got \"" + name + "\"" +
                                        did_you_mean(name, {"paper", "matched"}));
  }
}

}  // namespace

void check_adaptation_gains(const Spec& spec, const toml::node& node,
                            const std::vector<double>& gamma) {
  for (std::size_t i = 0; i < gamma.size(); ++i)
    if (!(gamma[i] > 0))
      spec.fail(loc_of(spec, *node.as_array()->get(i)),
                fmt::format("'gamma' entries must be positive (Gamma = diag(gamma) > 0), "
                            "entry {} is {}", i + 1, gamma[i]));
}

void load_equations(LoadContext& ctx) {
  Spec& spec = ctx.spec;
  const ValueReader values(spec, ctx.symbols);
  const TableReader model(spec, *section(ctx, "model", true), "[model]", {"M", "V", "G"});
  const TableReader design(spec, *section(ctx, "design", true), "[design]",
                           {"M_d", "V_d", "J2", "Kv", "q_star", "momentum_domain"});
  // momentum_domain is read first: it bounds the p of every checking point.
  if (const toml::node* box = design.find("momentum_domain"))
    std::tie(spec.p_lo, spec.p_hi) = values.interval(*box, "momentum_domain");
  const NumericProbe probe(spec, kProbePoints);

  load_model(ctx, model, values, probe);
  load_design(ctx, design, values, probe);
  load_uncertainty(ctx, values, probe);
}

}  // namespace idapbc
