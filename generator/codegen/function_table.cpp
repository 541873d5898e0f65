#include "codegen/function_table.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

namespace idapbc {

using GiNaC::ex;
using GiNaC::matrix;

namespace {

matrix scalar(const ex& e) {
  matrix a(1, 1);
  a(0, 0) = e;
  return a;
}

/// A call of `callee`, defined earlier in `table`, with `args`; each entry of
/// its outputs becomes a fresh symbol.
Call call(const std::vector<FunctionSpec>& table, const std::string& callee,
          const std::string& result, std::vector<std::string> args) {
  const auto f = std::find_if(table.begin(), table.end(),
                              [&](const FunctionSpec& g) { return g.name == callee; });
  if (f == table.end()) throw std::logic_error("composed function calls undefined " + callee);
  Call c{callee, result, std::move(args), {}, f->outputs.size() > 1 ? f->result_type : ""};
  for (const FunctionOutput& o : f->outputs) {
    matrix entries(o.value.rows(), o.value.cols());
    for (unsigned i = 0; i < entries.rows(); ++i)
      for (unsigned j = 0; j < entries.cols(); ++j)
        entries(i, j) = GiNaC::symbol(fmt::format("{}.{}({},{})", result, o.name, i, j));
    c.outputs.push_back({o.name, o.shape, entries});
  }
  return c;
}

/// The output `name` of a call, as symbols.
const matrix& result_of(const Call& c, const std::string& name) {
  for (const FunctionOutput& o : c.outputs)
    if (o.name == name) return o.value;
  throw std::logic_error(c.function + " has no output " + name);
}

/// a0 + A1 q_ddot from the call's symbols a0 and A1, leaving out the
/// entries of A1 that the design says are zero (`pattern`).
matrix affine(const matrix& a0, const matrix& A1, const matrix& pattern, const Symbols& q_ddot) {
  matrix out = a0;
  for (unsigned i = 0; i < A1.rows(); ++i)
    for (unsigned j = 0; j < A1.cols(); ++j)
      if (!pattern(i, j).is_zero()) out(i, 0) += A1(i, j) * q_ddot[j];
  return out;
}

/// The symbols of `a` where `pattern` is not zero, and 0 where it is.
matrix masked(const matrix& a, const matrix& pattern) {
  matrix out(a.rows(), a.cols());
  for (unsigned i = 0; i < a.rows(); ++i)
    for (unsigned j = 0; j < a.cols(); ++j) out(i, j) = pattern(i, j).is_zero() ? ex(0) : a(i, j);
  return out;
}

/// -y_d^T Kv y_d - (M_d^-1 p)^T W Phi^T beta, from energy()'s y_d and M_d^-1 p.
ex rate_from_energy(const Call& e, const SymbolicModel& s, const matrix& W, const Symbols& beta) {
  const matrix& y = result_of(e, "y_d");
  const matrix& v = result_of(e, "Md_inv_p");
  const matrix w = W.mul(s.Phi.transpose()).mul(column(beta));
  ex rate = -y.transpose().mul(s.Kv).mul(y)(0, 0);
  for (unsigned i = 0; i < v.rows(); ++i) rate -= v(i, 0) * w(i, 0);
  return rate;
}

/// The laws that read M_d^-1 p written around it, as docs/mathematics.md
/// §7-§9 states them: v = M_d^-1 p is one node of every output (the design's
/// expanded forms spread it over each entry), so the CSE computes it once
/// and u_di, the adaptive laws and their affine split are a few products
/// each: u_di = -Kv G^T v, beta_hat_dot = -Gamma Phi v (paper) or
/// -Gamma Phi Pi_G v (matched), b0 and B1 from Phi at q_ddot = 0 and its
/// derivatives by q_ddot. The tests compare the code with the design's own
/// expressions.
struct AroundMdInvP {
  matrix u_di;
  matrix beta_hat_dot[2];  ///< paper, matched
  matrix b0[2], B1[2];
  matrix u0;               ///< u_es + u_di + the compensation at q_ddot = 0
};

AroundMdInvP around_md_inv_p(const SymbolicModel& s, const ControlDesign& d) {
  AroundMdInvP a;
  const matrix& v = d.Md_inv_p;
  GiNaC::exmap no_acceleration;
  for (const ex& x : s.q_ddot) no_acceleration[x] = 0;
  const matrix minus_gamma = s.Gamma.mul_scalar(-1);
  a.u_di = s.Kv.mul(s.G.transpose()).mul(v).mul_scalar(-1);
  const matrix projectors[2] = {GiNaC::ex_to<matrix>(GiNaC::unit_matrix(s.n)), d.Pi_G};
  const matrix Phi0 = subs(s.Phi, no_acceleration);
  for (int law = 0; law < 2; ++law) {
    const matrix pv = projectors[law].mul(v);
    a.beta_hat_dot[law] = minus_gamma.mul(s.Phi).mul(pv);
    a.b0[law] = minus_gamma.mul(Phi0).mul(pv);
    a.B1[law] = matrix(s.k, s.n);
    for (std::size_t j = 0; j < s.n; ++j) {
      const matrix Phi_j = map_entries(s.Phi, [&](const ex& e) {
        return e.diff(GiNaC::ex_to<GiNaC::symbol>(s.q_ddot[j]));
      });
      const matrix column_j = minus_gamma.mul(Phi_j).mul(pv);
      for (std::size_t i = 0; i < s.k; ++i) a.B1[law](i, j) = column_j(i, 0);
    }
  }
  a.u0 = d.u_es.add(a.u_di).add(subs(d.compensation, no_acceleration));
  return a;
}

}  // namespace

std::vector<FunctionSpec> function_table(const Verification& v) {
  const ControlDesign& d = v.design;
  const SymbolicModel& s = v.model;
  using A = Arg;
  std::vector<FunctionSpec> f;
  const AroundMdInvP around = around_md_inv_p(s, d);

  f.push_back({"momentum", "Momentum of the nominal model.", "p = M(q) q_dot (docs/mathematics.md §1)",
               {A::Q, A::QDot}, {{"p", "n", d.momentum}}, "", false});
  f.push_back({"u_es", "Energy-shaping control of standard IDA-PBC.",
               "u_es = (G^T G)^-1 G^T (grad_q H - M_d M^-1 grad_q H_d + J2 M_d^-1 p) (docs/mathematics.md §7)",
               {A::Q, A::P}, {{"u_es", "m", d.u_es}}, "", false});
  f.push_back({"u_di", "Damping injection of standard IDA-PBC.",
               "u_di = -Kv G^T M_d^-1 p (docs/mathematics.md §7)",
               {A::Q, A::P}, {{"u_di", "m", d.u_di}}, "", false});
  f.back().code = {around.u_di};
  f.push_back({"u_standard", "Standard IDA-PBC control (Ortega et al. 2002).",
               "u = u_es + u_di (docs/mathematics.md §7)",
               {A::Q, A::P}, {{"u", "m", d.u_es.add(d.u_di)}}, "", false});
  // Composed functions call the ones that compute their parts, so that each
  // expression is printed once (u_es in u_standard, u_star and the steps).
  f.back().calls = {call(f, "u_es", "shaping", {"q", "p"}), call(f, "u_di", "damping", {"q", "p"})};
  f.back().code = {result_of(f.back().calls[0], "u_es").add(result_of(f.back().calls[1], "u_di"))};
  f.push_back({"compensation", "Adaptive compensation of the matched uncertainty.",
               "(G^T G)^-1 G^T Phi^T beta_hat (docs/mathematics.md §7)",
               {A::Q, A::QDot, A::QDdot, A::BetaHat}, {{"u_c", "m", d.compensation}}, "", false});
  f.push_back({"u_star", "Adaptive IDA-PBC control.",
               "u* = u_es + u_di + (G^T G)^-1 G^T Phi^T beta_hat (docs/mathematics.md §7)",
               {A::Q, A::QDot, A::QDdot, A::P, A::BetaHat}, {{"u", "m", d.u_star}}, "", false});
  f.back().calls = {call(f, "u_es", "shaping", {"q", "p"}), call(f, "u_di", "damping", {"q", "p"}),
                    call(f, "compensation", "adaptation", {"q", "q_dot", "q_ddot", "beta_hat"})};
  f.back().code = {result_of(f.back().calls[0], "u_es")
                       .add(result_of(f.back().calls[1], "u_di"))
                       .add(result_of(f.back().calls[2], "u_c"))};
  f.push_back({"beta_hat_dot_paper", "Adaptive law \"paper\" (the seed paper's eq. 26, sign derived).",
               "beta_hat_dot = -Gamma Phi M_d^-1 p (docs/mathematics.md §8)",
               {A::Q, A::QDot, A::QDdot, A::P}, {{"beta_hat_dot", "k", d.paper.beta_hat_dot}}, "", false});
  f.back().code = {around.beta_hat_dot[0]};
  f.push_back({"beta_hat_dot_matched", "Adaptive law \"matched\".",
               "beta_hat_dot = -Gamma Phi Pi_G M_d^-1 p, Pi_G = G (G^T G)^-1 G^T (docs/mathematics.md §8)",
               {A::Q, A::QDot, A::QDdot, A::P}, {{"beta_hat_dot", "k", d.matched.beta_hat_dot}}, "", false});
  f.back().code = {around.beta_hat_dot[1]};
  for (const auto& [name, law] : {std::pair<std::string, const AdaptiveLawDesign*>{"paper", &d.paper},
                                  {"matched", &d.matched}})
    f.push_back({"adaptive_" + name,
                 "u* and the \"" + name + "\" law, split affinely in the acceleration.",
                 "u* = u0 + U1 q_ddot, beta_hat_dot = b0 + B1 q_ddot (docs/mathematics.md §9)",
                 {A::Q, A::QDot, A::P, A::BetaHat},
                 {{"u0", "m", d.u0}, {"U1", "mn", d.U1}, {"b0", "k", law->b0}, {"B1", "kn", law->B1}},
                 "AdaptiveStep", false});
  f[f.size() - 2].code = {around.u0, d.U1, around.b0[0], around.B1[0]};  // adaptive_paper
  // adaptive_matched shares u0 and U1 with adaptive_paper (the laws differ
  // in b0 and B1 only); adaptive_paper is one CSE over all its outputs.
  {
    FunctionSpec& matched = f.back();  // adaptive_matched, the loop's last
    matched.calls = {call(f, "adaptive_paper", "paper", {"q", "q_dot", "p", "beta_hat"})};
    matched.code = {result_of(matched.calls[0], "u0"), result_of(matched.calls[0], "U1"),
                    around.b0[1], around.B1[1]};
  }
  // One call per control period, from what the sensors give (q, q_dot and,
  // when Phi needs it, an estimate of q_ddot): p = M(q) q_dot is formed
  // inside, and u and the law come from one CSE (the adaptive split's).
  GiNaC::exmap p_from_q_dot;
  const matrix p_of_q_dot = s.M.mul(column(s.q_dot));
  for (std::size_t i = 0; i < s.n; ++i) p_from_q_dot[s.p[i]] = p_of_q_dot(i, 0);
  f.push_back({"step_standard", "One control step of standard IDA-PBC from the measured state.",
               "u = u_es + u_di with p = M(q) q_dot (docs/mathematics.md §1, §7)",
               {A::Q, A::QDot}, {{"u", "m", subs(d.u_es.add(d.u_di), p_from_q_dot)}}, "", false});
  f.back().calls = {call(f, "momentum", "p", {"q", "q_dot"}),
                    call(f, "u_standard", "standard", {"q", "p"})};
  f.back().code = {result_of(f.back().calls[1], "u")};
  for (const auto& [name, law] : {std::pair<std::string, const AdaptiveLawDesign*>{"paper", &d.paper},
                                  {"matched", &d.matched}}) {
    // U1 and B1 let a caller with a better q_ddot (a simulator solving the
    // algebraic loop) correct u and the law: u = u0 + U1 q_ddot. They are zero
    // when Phi has no accelerations, and the signature is the same for every
    // system.
    f.push_back({"step_" + name,
                 "One control step of adaptive IDA-PBC with the \"" + name +
                     "\" law, from measured q, q_dot and an estimate of q_ddot.",
                 "u* and beta_hat_dot with p = M(q) q_dot, and their derivatives U1 and B1 by q_ddot "
                 "(docs/mathematics.md §7-9)",
                 {A::Q, A::QDot, A::QDdot, A::BetaHat},
                 {{"u", "m", subs(d.u_star, p_from_q_dot)},
                  {"beta_hat_dot", "k", subs(law->beta_hat_dot, p_from_q_dot)},
                  {"U1", "mn", subs(d.U1, p_from_q_dot)},
                  {"B1", "kn", subs(law->B1, p_from_q_dot)}},
                 "ControllerStep", false});
    // p = M(q) q_dot, then the adaptive split (one CSE over u0, U1, b0 and
    // B1), then u = u0 + U1 q_ddot and beta_hat_dot = b0 + B1 q_ddot for the
    // entries of U1 and B1 that are not zero.
    FunctionSpec& step = f.back();
    step.calls = {call(f, "momentum", "p", {"q", "q_dot"}),
                  call(f, "adaptive_" + name, "split", {"q", "q_dot", "p", "beta_hat"})};
    const Call& split = step.calls[1];
    step.code = {affine(result_of(split, "u0"), result_of(split, "U1"), d.U1, s.q_ddot),
                 affine(result_of(split, "b0"), result_of(split, "B1"), law->B1, s.q_ddot),
                 masked(result_of(split, "U1"), d.U1), masked(result_of(split, "B1"), law->B1)};
  }
  f.push_back({"energy", "Desired energy and its derivatives.",
               "H_d = 1/2 p^T M_d^-1 p + V_d, y_d = G^T M_d^-1 p, grad_q H_d, M_d^-1 p (docs/mathematics.md §4)",
               {A::Q, A::P},
               {{"H_d", "scalar", scalar(d.H_d)}, {"y_d", "m", d.y_d},
                {"grad_q_Hd", "n", d.grad_q_Hd}, {"Md_inv_p", "n", d.Md_inv_p}},
               "Energy", false});
  f.push_back({"dHd_star_dt_paper", "Predicted d/dt H_d* of the adaptive loop with law \"paper\".",
               "-y_d^T Kv y_d - (M_d^-1 p)^T (I - Pi_G) Phi^T beta_hat (docs/mathematics.md §8)",
               {A::Q, A::QDot, A::QDdot, A::P, A::BetaHat},
               {{"rate", "scalar", scalar(-d.damping + d.paper.remainder)}}, "", false});
  // The three rates from energy()'s y_d and M_d^-1 p.
  const matrix identity = GiNaC::ex_to<matrix>(GiNaC::unit_matrix(s.n));
  const matrix unmatched = identity.sub(d.Pi_G);
  f.back().calls = {call(f, "energy", "e", {"q", "p"})};
  f.back().code = {scalar(rate_from_energy(f.back().calls[0], s, unmatched, s.beta_hat))};
  f.push_back({"dHd_star_dt_matched", "Predicted d/dt H_d* of the adaptive loop with law \"matched\".",
               "-y_d^T Kv y_d - (M_d^-1 p)^T (I - Pi_G) Phi^T beta (docs/mathematics.md §8)",
               {A::Q, A::QDot, A::QDdot, A::P, A::Beta},
               {{"rate", "scalar", scalar(-d.damping + d.matched.remainder)}}, "", false});
  f.back().calls = {call(f, "energy", "e", {"q", "p"})};
  f.back().code = {scalar(rate_from_energy(f.back().calls[0], s, unmatched, s.beta))};
  f.push_back({"dHd_dt_standard", "Predicted d/dt H_d of the standard loop on the true plant.",
               "-y_d^T Kv y_d - (M_d^-1 p)^T Phi^T beta (docs/mathematics.md §8)",
               {A::Q, A::QDot, A::QDdot, A::P, A::Beta},
               {{"rate", "scalar", scalar(d.dHd_dt_standard)}}, "", false});
  f.back().calls = {call(f, "energy", "e", {"q", "p"})};
  f.back().code = {scalar(rate_from_energy(f.back().calls[0], s, identity, s.beta))};

  f.push_back({"dynamics", "The true plant in Lagrangian form: mass q_ddot = G u + force.",
               "(M + A(beta)) q_ddot = G u - M_dot q_dot + 1/2 grad_q(q_dot^T M q_dot) - grad_q V - b(beta), "
               "Phi^T beta = A q_ddot + b (docs/mathematics.md §3)",
               {A::Q, A::QDot, A::Beta},
               {{"mass", "nn", d.plant_mass}, {"force", "n", d.plant_force}, {"G", "nm", s.G}},
               "Dynamics", true});
  f.push_back({"momentum_rate", "Rate of the momentum along a motion.",
               "p_dot = d/dt(M(q) q_dot) = M q_ddot + M_dot q_dot (docs/mathematics.md §3)",
               {A::Q, A::QDot, A::QDdot}, {{"p_dot", "n", d.momentum_rate}}, "", true});
  return f;
}

}  // namespace idapbc
