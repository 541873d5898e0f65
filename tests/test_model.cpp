// The model stage on its own (generator/model): the left annihilator G_perp,
// the J2 solver's linear system (size, rank, free unknowns, consistency) in
// both derivations, and the shapes and identities of the derived control
// laws (docs/mathematics.md §5-§9).
#include <catch2/catch.hpp>

#include <string>

#include "model/control_laws.hpp"
#include "model/matching.hpp"
#include "model/symbolic_model.hpp"
#include "spec/spec_loader.hpp"

using namespace idapbc;
using GiNaC::ex;
using GiNaC::matrix;

namespace {

std::string shipped(const std::string& name) {
  return std::string(IDAPBC_SOURCE_DIR) + "/systems/" + name + ".toml";
}

std::string test_data(const std::string& name) { return std::string(IDAPBC_TEST_DATA) + "/" + name; }

ZeroTester tester_for(const SymbolicModel& s) {
  return ZeroTester(s.sample_boxes({true, true, true, true}), {}, s.dependent_symbols());
}

/// Every entry of `a` is zero by the zero tester.
bool all_zero(const ZeroTester& t, const matrix& a) {
  for (unsigned i = 0; i < a.rows(); ++i)
    for (unsigned j = 0; j < a.cols(); ++j)
      if (!t.test(a(i, j)).is_zero) return false;
  return true;
}

void require_shape(const matrix& a, unsigned rows, unsigned cols, const char* what) {
  INFO(what);
  CHECK(a.rows() == rows);
  CHECK(a.cols() == cols);
}

}  // namespace

TEST_CASE("G_perp for n = 3, m = 2 with G(q): the cross product of G's columns", "[model]") {
  const Spec spec = load_spec(test_data("synthetic_3dof.toml"));
  const SymbolicModel s = build_model(spec, Derivation::Symbolic);
  REQUIRE(s.G_perp.rows() == 1);
  REQUIRE(s.G_perp.cols() == 3);
  // (-1)^j det(G without row j) for G = [1 0; 0 cos q1; 0 sin q1].
  const ex q1 = s.q[0];
  CHECK((s.G_perp(0, 0)).is_zero());
  CHECK((s.G_perp(0, 1) + GiNaC::sin(q1)).is_zero());
  CHECK((s.G_perp(0, 2) - GiNaC::cos(q1)).is_zero());
  const ZeroTester t = tester_for(s);
  CHECK(all_zero(t, s.G_perp.mul(s.G)));
  // |G_perp|^2 = det(G^T G) = 1: it vanishes nowhere.
  CHECK(t.test(s.G_perp.mul(s.G_perp.transpose())(0, 0) - 1).is_zero);
}

TEST_CASE("G_perp of a constant G picks an invertible block, whatever the row order", "[model]") {
  GiNaC::realsymbol q1("q1"), q2("q2"), q3("q3");
  const Symbols q{q1, q2, q3};
  const GiNaC::exmap point{{q1, 0.1}, {q2, 0.2}, {q3, 0.3}};
  // G = [0; I_2]: the pivot rows are 2 and 3 (a singular block if misread).
  for (const matrix& G : {matrix{{0, 0}, {1, 0}, {0, 1}}, matrix{{1, 0}, {0, 0}, {0, 1}},
                          matrix{{1, 2}, {3, 4}, {5, 6}}}) {
    const matrix G_perp = left_annihilator(G, q, point);
    REQUIRE(G_perp.rows() == 1);
    REQUIRE(G_perp.cols() == 3);
    const matrix product = G_perp.mul(G);
    CHECK(product(0, 0).is_zero());
    CHECK(product(0, 1).is_zero());
    bool nonzero = false;
    for (unsigned j = 0; j < 3; ++j) nonzero = nonzero || !G_perp(0, j).is_zero();
    CHECK(nonzero);
  }
  // Fully actuated: nothing to annihilate.
  CHECK(left_annihilator(matrix{{1, 0}, {0, 1}}, Symbols{q1, q2}, point).rows() == 0);
}

TEST_CASE("J2 for n = 3, m = 2: 6 equations in 9 unknowns, rank 5, 4 left free", "[model]") {
  const Spec spec = load_spec(test_data("synthetic_3dof.toml"));
  for (Derivation derivation : {Derivation::Symbolic, Derivation::Structured}) {
    INFO((derivation == Derivation::Symbolic ? "symbolic" : "structured"));
    SymbolicModel s = build_model(spec, derivation);
    const ZeroTester t = tester_for(s);
    const J2Solution sol = solve_J2(s, t);
    REQUIRE(sol.consistent);
    // n(n-1)/2 entries above the diagonal, each linear in n momenta.
    CHECK(sol.unknowns == 9);
    // (n - m) rows, each a quadratic form in p with n(n+1)/2 coefficients.
    CHECK(sol.equations == 6);
    // With G_perp = (0, g2, g3), the unknowns enter only through the three
    // combinations g2 beta_12 + g3 beta_13 and the three beta_23, and the
    // z2z2, z2z3, z3z3 equations hold two of the latter: rank 3 + 2
    // (docs/mathematics.md §6.1), one consistency condition.
    CHECK(sol.rank == 5);
    CHECK(sol.free_unknowns.size() == 4);
    // M_d = M: the kinetic PDE holds with J2 = 0, the member the solver picks.
    CHECK(all_zero(t, sol.J2));
    CHECK(all_zero(t, sol.J2.add(sol.J2.transpose())));
    CHECK(all_zero(t, kinetic_residual(s, sol.J2)));
    CHECK(all_zero(t, potential_residual(s)));
  }
}

TEST_CASE("J2 of the ball and beam: the closed form, in both derivations", "[model]") {
  const Spec spec = load_spec(shipped("ball_and_beam"));
  for (Derivation derivation : {Derivation::Symbolic, Derivation::Structured}) {
    INFO((derivation == Derivation::Symbolic ? "symbolic" : "structured"));
    SymbolicModel s = build_model(spec, derivation);
    const ZeroTester t = tester_for(s);
    const J2Solution sol = solve_J2(s, t);
    REQUIRE(sol.consistent);
    CHECK(sol.unknowns == 2);
    CHECK(sol.equations == 3);
    CHECK(sol.rank == 2);
    CHECK(sol.free_unknowns.empty());
    // docs/mathematics.md §12: J2_12 = q1 p1 - sqrt(2) q1 p2 / sqrt(L^2 + q1^2).
    const ex q1 = s.q[0], p1 = s.p[0], p2 = s.p[1];
    ex L;
    for (const Constant& c : spec.parameters)
      if (c.name == "L") L = c.symbol;
    REQUIRE(!L.is_zero());
    const ex expected = q1 * p1 - GiNaC::sqrt(ex(2)) * q1 * p2 / GiNaC::sqrt(L * L + q1 * q1);
    CHECK(t.test(sol.J2(0, 1) - expected).is_zero);
    CHECK(t.test(sol.J2(1, 0) + expected).is_zero);
    CHECK(all_zero(t, kinetic_residual(s, sol.J2)));
  }
}

TEST_CASE("an M_d that cannot match makes the J2 system inconsistent, naming the equation",
          "[model]") {
  // M_d = diag(1 + q1^2, 1) against the ball and beam's M = diag(1, L^2 + q1^2):
  // the kinetic row gets a p1^2 term, 2 q1 p1^2 / (1 + q1^2), and J2 M_d^-1 p
  // has none (its first entry is J2_12 p2), so no J2 linear in p matches.
  std::string text = load_spec(shipped("ball_and_beam")).text;
  const auto at = text.find("M_d = ");
  REQUIRE(at != std::string::npos);
  const auto end = text.find("]]", at) + 2;  // M_d spans two lines
  text.replace(at, end - at, "M_d = [[\"1 + q1^2\", \"0\"], [\"0\", \"1\"]]");
  const Spec spec = load_spec_text(text, "inconsistent_ball_and_beam.toml");
  SymbolicModel s = build_model(spec, Derivation::Symbolic);
  const J2Solution sol = solve_J2(s, tester_for(s));
  INFO(sol.failing_equation);
  CHECK_FALSE(sol.consistent);
  CHECK(sol.failing_equation == "coefficient of p1*p1 in kinetic row 1");
  CHECK_FALSE(sol.failing_residual.is_zero());
}

TEST_CASE("control laws have the shapes of n, m, k and satisfy their identities", "[model]") {
  struct Case {
    std::string path;
    unsigned n, m, k;
    bool needs_acceleration;
  };
  for (const Case& c : {Case{shipped("ball_and_beam"), 2, 1, 4, true},
                        Case{test_data("synthetic_3dof.toml"), 3, 2, 3, false}}) {
    INFO(c.path);
    const Spec spec = load_spec(c.path);
    SymbolicModel s = build_model(spec);
    const ZeroTester t = tester_for(s);
    s.J2 = solve_J2(s, t).J2;
    const ControlDesign d = derive_control(s);
    const unsigned n = c.n, m = c.m, k = c.k;
    require_shape(d.u_es, m, 1, "u_es");
    require_shape(d.u_di, m, 1, "u_di");
    require_shape(d.compensation, m, 1, "compensation");
    require_shape(d.u_star, m, 1, "u*");
    require_shape(d.u0, m, 1, "u0");
    require_shape(d.U1, m, n, "U1");
    require_shape(d.y_d, m, 1, "y_d");
    require_shape(d.Pi_G, n, n, "Pi_G");
    require_shape(d.grad_q_Hd, n, 1, "grad_q H_d");
    require_shape(d.Md_inv_p, n, 1, "M_d^-1 p");
    for (const AdaptiveLawDesign* law : {&d.paper, &d.matched}) {
      require_shape(law->beta_hat_dot, k, 1, "beta_hat_dot");
      require_shape(law->b0, k, 1, "b0");
      require_shape(law->B1, k, n, "B1");
    }
    require_shape(d.momentum, n, 1, "p = M q_dot");
    require_shape(d.plant_mass, n, n, "M + A(beta)");
    require_shape(d.plant_force, n, 1, "force");
    CHECK(d.needs_acceleration == c.needs_acceleration);

    const matrix q_ddot = column(s.q_ddot);
    // The affine split is exact: u* = u0 + U1 q_ddot, beta_hat_dot = b0 + B1 q_ddot.
    CHECK(all_zero(t, d.u_star.sub(d.u0.add(d.U1.mul(q_ddot)))));
    for (const AdaptiveLawDesign* law : {&d.paper, &d.matched})
      CHECK(all_zero(t, law->beta_hat_dot.sub(law->b0.add(law->B1.mul(q_ddot)))));
    // Pi_G is the orthogonal projector onto range G.
    CHECK(all_zero(t, d.Pi_G.mul(d.Pi_G).sub(d.Pi_G)));
    CHECK(all_zero(t, d.Pi_G.sub(d.Pi_G.transpose())));
    CHECK(all_zero(t, d.Pi_G.mul(s.G).sub(s.G)));
    // u_di = -Kv y_d, and the matched and unmatched parts add up to Phi^T beta.
    CHECK(all_zero(t, d.u_di.add(s.Kv.mul(d.y_d))));
    CHECK(all_zero(t, d.matched_part.add(d.unmatched_part).sub(s.Phi.transpose().mul(column(s.beta)))));
    // The predicted remainders equal the chain rule on H_d* (docs/mathematics.md §8).
    for (AdaptiveLaw law : {AdaptiveLaw::Paper, AdaptiveLaw::Matched}) {
      const ex predicted = subs(column({d.law(law).remainder}), s.q_dot_from_p)(0, 0);
      CHECK(t.test(derived_remainder(s, d, law) - predicted).is_zero);
    }
  }
}

TEST_CASE("both remainders vanish exactly when the uncertainty is matched", "[model]") {
  const auto remainders_vanish = [](const Spec& spec) {
    SymbolicModel s = build_model(spec);
    const ZeroTester t = tester_for(s);
    s.J2 = solve_J2(s, t).J2;
    const ControlDesign d = derive_control(s);
    // "paper" leaves a term in beta_hat, "matched" one in beta.
    CHECK_FALSE(depends_on(d.paper.remainder, s.beta));
    CHECK_FALSE(depends_on(d.matched.remainder, s.beta_hat));
    const bool matched = all_zero(t, d.unmatched_part);
    CHECK(t.test(d.paper.remainder).is_zero == matched);
    CHECK(t.test(d.matched.remainder).is_zero == matched);
    return matched;
  };
  // Friction on q2 and q3 acts outside range G(q): unmatched.
  CHECK_FALSE(remainders_vanish(load_spec(test_data("synthetic_3dof.toml"))));
  // Friction on the directly actuated q1 only: matched.
  std::string text = load_spec(test_data("synthetic_3dof.toml")).text;
  for (const auto& [from, to] : {std::pair<std::string, std::string>{
                                     "parameters = [\"b1\", \"b2\", \"b3\"]", "parameters = [\"b1\"]"},
                                 {"Phi = [[\"q1_dot\", \"0\", \"0\"], [\"0\", \"q2_dot\", \"0\"], "
                                  "[\"0\", \"0\", \"q3_dot\"]]",
                                  "Phi = [[\"q1_dot\", \"0\", \"0\"]]"},
                                 {"gamma = [0.5, 0.5, 0.5]", "gamma = [0.5]"},
                                 {"beta_hat0 = [0, 0, 0]", "beta_hat0 = [0]"},
                                 {"beta_true = [0.1, 0.1, 0.1]", "beta_true = [0.1]"}}) {
    const auto at = text.find(from);
    REQUIRE(at != std::string::npos);
    text.replace(at, from.size(), to);
  }
  CHECK(remainders_vanish(load_spec_text(text, "matched_3dof.toml")));
}
