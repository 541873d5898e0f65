// The committed generated/cart_pole code, compiled here with -Werror (C++ and
// C99), against GiNaC's evaluation of the expressions it came from, against
// the physics it must implement, and against the controller of Acosta,
// Ortega, Astolfi, Mahindrakar (2005) written out by hand in the paper's
// normalized coordinates.
#include <Eigen/Dense>

#include <cmath>

#include "cart_pole_controller.h"
#include "cart_pole_controller.hpp"
#include "cart_pole_jacobian.hpp"
#include "cart_pole_plant.hpp"
#include "check/verification.hpp"
#include "codegen/function_table.hpp"
#include "generated_agreement.hpp"
#include "jacobian_agreement.hpp"
#include "spec/spec_loader.hpp"

using namespace idapbc;
namespace cp = idapbc::cart_pole;

namespace {

const Verification& verified() {
  static const Spec spec = load_spec(std::string(IDAPBC_SOURCE_DIR) + "/systems/cart_pole.toml");
  static const Verification v = verify(spec);
  return v;
}

// In long double: M_d is ill-conditioned for some admissible parameters
// (Jp small, mc large), and this formula inverts it where the generated code
// does not; the extra digits keep the comparison about the mathematics.
using Real = long double;
using Mat2 = Eigen::Matrix<Real, 2, 2>;
using Vec2 = Eigen::Matrix<Real, 2, 1>;

/// The paper's controller in its own coordinates: the model divided by Jp,
///   M = [[1, b c], [b c, m3]], V = a c  (c = cos q1, s = sin q1),
///   M_d = [[kd b^2 c^3/3, kd b c^2 (3 m3 - b^2 c^2)/6],
///          [.,            kd c (3 m3 - b^2 c^2)^2/12 + md/Jp]],
///   V_d = 3 a/(kd b^2) tan^2 q1 + P/2 z^2,  z = q2 + 3/b asinh(tan q1),
/// with every derivative taken by hand, and J2 = [[0, j], [-j, 0]] from the
/// kinetic PDE itself: its G_perp row is
///   d/dq1 (p^T M^-1 p) - (M_d M^-1)_11 d/dq1 (p^T M_d^-1 p) + 2 j (M_d^-1 p)_2 = 0.
/// The physical force is F = Jp u(q, p/Jp) (the spec's M, M_d, V, V_d are the
/// paper's times Jp), P = kp/Jp.
struct PaperController {
  Real a, b, m3, kd, m0, P, Jp, kv;

  explicit PaperController(const cp::Params& prm)
      : a(prm.mp * prm.g * prm.lp / prm.Jp),
        b(prm.mp * prm.lp / prm.Jp),
        m3((prm.mc + prm.mp) / prm.Jp),
        kd(prm.kd),
        m0(prm.md / prm.Jp),
        P(prm.kp / prm.Jp),
        Jp(prm.Jp),
        kv(prm.kv) {}

  Mat2 M(Real q1) const {
    const Real c = std::cos(q1);
    return (Mat2() << 1, b * c, b * c, m3).finished();
  }
  Mat2 dM(Real q1) const {
    const Real s = std::sin(q1);
    return (Mat2() << 0, -b * s, -b * s, 0).finished();
  }
  Mat2 Md(Real q1) const {
    const Real c = std::cos(q1), r = 3 * m3 - b * b * c * c;
    const Real d1 = kd * b * b * c * c * c / 3, d2 = kd * b * c * c * r / 6;
    const Real d3 = kd * c * r * r / 12 + m0;
    return (Mat2() << d1, d2, d2, d3).finished();
  }
  Mat2 dMd(Real q1) const {
    const Real c = std::cos(q1), s = std::sin(q1), r = 3 * m3 - b * b * c * c;
    const Real d1 = -kd * b * b * c * c * s;
    const Real d2 = kd * b / 6 * (-6 * m3 * c * s + 4 * b * b * c * c * c * s);
    const Real d3 = kd / 12 * s * r * (5 * b * b * c * c - 3 * m3);
    return (Mat2() << d1, d2, d2, d3).finished();
  }
  Vec2 grad_V(Real q1) const { return Vec2(-a * std::sin(q1), 0); }
  Vec2 grad_Vd(const Vec2& q) const {
    const Real t = std::tan(q[0]), sec = 1 / std::cos(q[0]);
    const Real z = q[1] + 3 / b * std::asinh(t);
    return Vec2(3 * a / (kd * b * b) * 2 * t * sec * sec + P * z * 3 / b * sec, P * z);
  }
  /// d/dq1 of p^T A(q1)^-1 p, given A and dA/dq1.
  static Real d_quad(const Mat2& A, const Mat2& dA, const Vec2& p) {
    const Vec2 w = A.inverse() * p;
    return -w.dot(dA * w);
  }
  /// j = beta^T M_d^-1 p from the kinetic PDE. In w = M_d^-1 p its G_perp
  /// row reads w^T S w + 2 (beta^T w) w2 = 0 with
  /// S = -M_d M^-1 dM/dq1 M^-1 M_d + (M_d M^-1)_11 dM_d/dq1, so matching the
  /// w1 w2 and w2^2 coefficients gives beta = -(S12, S22/2) (and S11 = 0 is
  /// the one condition on M_d the paper's first row satisfies).
  Vec2 beta(Real q1) const {
    const Mat2 Mi = M(q1).inverse(), D = Md(q1);
    const Mat2 S = -D * Mi * dM(q1) * Mi * D + (D * Mi)(0, 0) * dMd(q1);
    return -Vec2(S(0, 1), S(1, 1) / 2);
  }
  Real S11(Real q1) const {
    const Mat2 Mi = M(q1).inverse(), D = Md(q1);
    return (-D * Mi * dM(q1) * Mi * D + (D * Mi)(0, 0) * dMd(q1))(0, 0);
  }
  Real j(Real q1, const Vec2& p) const { return beta(q1).dot(Md(q1).inverse() * p); }
  /// Normalized u_es = e2^T (grad H - M_d M^-1 grad H_d + J2 M_d^-1 p).
  Real u_es_normalized(const Vec2& q, const Vec2& p) const {
    const Mat2 Mq = M(q[0]), D = Md(q[0]);
    const Vec2 grad_H = Vec2(d_quad(Mq, dM(q[0]), p) / 2, 0) + grad_V(q[0]);
    const Vec2 grad_Hd = Vec2(d_quad(D, dMd(q[0]), p) / 2, 0) + grad_Vd(q);
    const Vec2 w = D.inverse() * p;
    const Real jj = j(q[0], p);
    const Vec2 J2w(jj * w[1], -jj * w[0]);
    return (grad_H - D * Mq.inverse() * grad_Hd + J2w)[1];
  }
  double u_es(const cp::VecN& q, const cp::VecN& p) const {
    return static_cast<double>(Jp * u_es_normalized(q.cast<Real>(), p.cast<Real>() / Jp));
  }
  /// u_di = -kv G^T (Jp M_d)^-1 p.
  double u_di(const cp::VecN& q, const cp::VecN& p) const {
    return static_cast<double>(-kv * ((Jp * Md(q[0])).inverse() * p.cast<Real>())[1]);
  }
};

}  // namespace

TEST_CASE("cart-pole C++ target agrees with GiNaC at 100 points", "[generated][agreement]") {
  const Verification& v = verified();
  REQUIRE(v.report.passed());
  agreement::require_agreement(function_table(v), v.model, AGREEMENT_CPP_IMPLS(cp), 100);
}

TEST_CASE("cart-pole C99 target agrees with GiNaC at 100 points", "[generated][agreement]") {
  const Verification& v = verified();
  agreement::require_agreement(function_table(v), v.model, AGREEMENT_C_IMPLS(cart_pole, 2, 1, 3), 100);
}

TEST_CASE("cart-pole u_es and u_di equal the paper's controller, written by hand",
          "[generated][paper]") {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> angle(-1.2, 1.2), cart(-5, 5), momentum(-2, 2);
  // Nominal values and a second design with other plant values, so that a
  // coincidence at one parameter set cannot pass.
  cp::Params other;
  other.mc = 2.5, other.mp = 0.3, other.lp = 0.4, other.Jp = 0.02, other.kd = 3, other.md = 0.4;
  other.kp = 0.7, other.kv = 5;
  for (const cp::Params& prm : {cp::Params{}, other}) {
    const PaperController c(prm);
    auto cprm = cart_pole_default_params();
    cprm.mc = prm.mc, cprm.mp = prm.mp, cprm.lp = prm.lp, cprm.Jp = prm.Jp, cprm.g = prm.g;
    cprm.kd = prm.kd, cprm.md = prm.md, cprm.kp = prm.kp, cprm.kv = prm.kv;
    for (int n = 0; n < 200; ++n) {
      const cp::VecN q(angle(rng), cart(rng)), p(momentum(rng), momentum(rng));
      INFO("q = " << q.transpose() << ", p = " << p.transpose());
      const double want_es = c.u_es(q, p), want_di = c.u_di(q, p);
      const double scale = 1e-10 * (1 + std::abs(want_es));
      CHECK(std::abs(cp::u_es(q, p, prm)[0] - want_es) <= scale);
      CHECK(cp::u_di(q, p, prm)[0] == Approx(want_di).epsilon(1e-11).margin(1e-12));
      double r = 0;
      cart_pole_u_es(q.data(), p.data(), &cprm, &r);
      CHECK(std::abs(r - want_es) <= scale);
      cart_pole_u_di(q.data(), p.data(), &cprm, &r);
      CHECK(r == Approx(want_di).epsilon(1e-11).margin(1e-12));
    }
  }
}

TEST_CASE("cart-pole: the paper's M_d satisfies the kinetic ODE, and a perturbed one does not",
          "[generated][paper]") {
  // S11 = 0 is the one condition J2 cannot absorb (the w1^2 coefficient).
  cp::Params prm;
  for (double q1 = -1.2; q1 <= 1.2; q1 += 0.05) {
    const PaperController c(prm);
    CHECK(std::abs(static_cast<double>(c.S11(q1))) <= 1e-12 * static_cast<double>(c.Md(q1).norm()));
  }
  // With M_d(1,1) scaled by 1.1 the condition fails away from q1 = 0: the
  // check is not vacuous.
  const PaperController c(prm);
  const Real q1 = 0.6;
  const Mat2 Mi = c.M(q1).inverse();
  Mat2 D = c.Md(q1), dD = c.dMd(q1);
  D(0, 0) *= 1.1, dD(0, 0) *= 1.1;
  const Real s11 = (-D * Mi * c.dM(q1) * Mi * D + (D * Mi)(0, 0) * dD)(0, 0);
  CHECK(std::abs(static_cast<double>(s11)) > 1e-6 * static_cast<double>(D.norm()));
}

TEST_CASE("cart-pole J2 is not zero: dropping it breaks the controller", "[generated][paper]") {
  // The kinetic PDE needs J2 here (unlike the inertia wheel pendulum): the
  // paper's u_es without the J2 term differs from the generated one.
  const cp::Params prm;
  const PaperController c(prm);
  const cp::VecN q(0.7, 0.3), p(0.5, -0.8);
  const Vec2 pn = p.cast<Real>() / prm.Jp;
  CHECK(std::abs(static_cast<double>(c.j(q[0], pn))) > 1e-3);
  const Vec2 w = c.Md(q[0]).inverse() * pn;
  const double j_term = static_cast<double>(prm.Jp * (-c.j(q[0], pn) * w[0]));  // e2^T J2 M_d^-1 p
  CHECK(std::abs(j_term) > 1e-3 * (1 + std::abs(cp::u_es(q, p, prm)[0])));
  CHECK(cp::u_es(q, p, prm)[0] == Approx(c.u_es(q, p)).epsilon(1e-10));
}

TEST_CASE("cart-pole: nominal closed loop equals the target dynamics", "[generated][physics]") {
  const Verification& v = verified();
  agreement::require_target_dynamics(v.model, cp::Params{}, &cp::plant::dynamics,
                                     &cp::plant::momentum_rate, &cp::u_standard, &cp::energy);
}

TEST_CASE("cart-pole: H_d has its strict minimum at q* on the domain", "[generated][physics]") {
  const cp::Params prm;
  const cp::VecN zero = cp::VecN::Zero();
  CHECK(cp::energy(zero, zero, prm).H_d == Approx(0).margin(1e-15));
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> angle(-1.2, 1.2), cart(-5, 5);
  for (int n = 0; n < 200; ++n) {
    const cp::VecN q(angle(rng), cart(rng));
    INFO("q = " << q.transpose());
    CHECK(cp::energy(q, zero, prm).H_d > 0);
  }
}

TEST_CASE("cart-pole: the adaptive split solves the acceleration loop", "[generated][split]") {
  // u* depends on q_ddot through beta3_hat q2_ddot (the cart mass estimate):
  // u* = u0 + U1 q_ddot with U1 = (0, beta3_hat), the loop coefficient the
  // spec comments announce.
  const Verification& v = verified();
  std::mt19937_64 rng(11);
  const cp::Params prm;
  for (int n = 0; n < 100; ++n) {
    const agreement::Point x = agreement::random_point(v.model, rng);
    const cp::VecN q = agreement::vec<cp::VecN>(x.q), q_dot = agreement::vec<cp::VecN>(x.q_dot);
    const cp::VecN q_ddot = agreement::vec<cp::VecN>(x.q_ddot), p = agreement::vec<cp::VecN>(x.p);
    const cp::VecK beta_hat = agreement::vec<cp::VecK>(x.beta_hat);
    const cp::AdaptiveStep s = cp::adaptive_matched(q, q_dot, p, beta_hat, prm);
    CHECK(s.U1(0, 0) == Approx(0).margin(1e-14));
    CHECK(s.U1(0, 1) == Approx(beta_hat[2]).epsilon(1e-12));
    const cp::VecM u = cp::u_star(q, q_dot, q_ddot, p, beta_hat, prm);
    CHECK((s.u0 + s.U1 * q_ddot - u).norm() <= 1e-12 * (1 + u.norm()));
    CHECK(u[0] - cp::u_standard(q, p, prm)[0] ==
          Approx(beta_hat[1] * q_dot[1] + beta_hat[2] * q_ddot[1]).epsilon(1e-10).margin(1e-12));
  }
}

TEST_CASE("cart pole Jacobian pieces agree with GiNaC at 20 points", "[generated][jacobian]") {
  const Verification& v = verified();
  REQUIRE(v.report.passed());
  agreement::require_agreement(jacobian_table(v), v.model, JACOBIAN_CPP_IMPLS(cp), 20);
}
