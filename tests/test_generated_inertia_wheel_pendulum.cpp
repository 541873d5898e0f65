// The committed generated/inertia_wheel_pendulum code, compiled here with
// -Werror (C++ and C99), against GiNaC's evaluation of the expressions it came
// from, against the physics it must implement, and against the controller of
// Ortega, Spong, Gomez-Estern, Blankenstein (2002) written out by hand.
#include <Eigen/Dense>

#include <cmath>

#include "check/verification.hpp"
#include "codegen/function_table.hpp"
#include "generated_agreement.hpp"
#include "jacobian_agreement.hpp"
#include "inertia_wheel_pendulum_controller.h"
#include "inertia_wheel_pendulum_controller.hpp"
#include "inertia_wheel_pendulum_jacobian.hpp"
#include "inertia_wheel_pendulum_plant.hpp"
#include "spec/spec_loader.hpp"

using namespace idapbc;
namespace iwp = idapbc::inertia_wheel_pendulum;

namespace {

const Verification& verified() {
  static const Spec spec =
      load_spec(std::string(IDAPBC_SOURCE_DIR) + "/systems/inertia_wheel_pendulum.toml");
  static const Verification v = verify(spec);
  return v;
}

/// The paper's controller for M = [[I1, I2], [I2, I2]], M_d = [[a1, a2], [a2, a3]]
/// (both constant, J2 = 0), V = m3 (cos q1 - 1), G = (0, 1), and
/// V_d = m3 (I1 - I2)/(a2 - a1) (1 - cos q1) + kp/2 z^2,
/// z = q2 + (a2 I1 - a1 I2)/(I2 (a2 - a1)) q1. By hand,
/// u_es = e2^T (grad V - M_d M^-1 grad V_d) simplifies to
///   u_es = [(a3 - a2) m3 sin q1 + (a1 a3 - a2^2) kp z / I2] / (a2 - a1)
/// and u_di = -kv e2^T M_d^-1 p = -kv (a1 p2 - a2 p1) / (a1 a3 - a2^2).
struct PaperController {
  double I1, I2, m3, a1, a2, a3, kp, kv;

  double z(const iwp::VecN& q) const { return q[1] + (a2 * I1 - a1 * I2) / (I2 * (a2 - a1)) * q[0]; }
  double u_es(const iwp::VecN& q) const {
    return ((a3 - a2) * m3 * std::sin(q[0]) + (a1 * a3 - a2 * a2) * kp * z(q) / I2) / (a2 - a1);
  }
  double u_di(const iwp::VecN& p) const { return -kv * (a1 * p[1] - a2 * p[0]) / (a1 * a3 - a2 * a2); }
};

PaperController paper(const iwp::Params& prm) {
  return {prm.I1, prm.I2, prm.m3, prm.a1, prm.a2, prm.a3, prm.kp, prm.kv};
}

}  // namespace

TEST_CASE("inertia wheel pendulum C++ target agrees with GiNaC at 100 points",
          "[generated][agreement]") {
  const Verification& v = verified();
  REQUIRE(v.report.passed());
  agreement::require_agreement(function_table(v), v.model, AGREEMENT_CPP_IMPLS(iwp), 100);
}

TEST_CASE("inertia wheel pendulum C99 target agrees with GiNaC at 100 points",
          "[generated][agreement]") {
  const Verification& v = verified();
  agreement::require_agreement(function_table(v), v.model,
                               AGREEMENT_C_IMPLS(inertia_wheel_pendulum, 2, 1, 3), 100);
}

TEST_CASE("the published parameters are the ones the code was generated with", "[generated][paper]") {
  const iwp::Params prm;
  // swankun/MLBasedESC.jl's plant, in the paper's relative wheel coordinate.
  CHECK(prm.I1 == Approx(0.0455 + 0.00425).epsilon(1e-15));
  CHECK(prm.I2 == 0.00425);
  CHECK(prm.m3 == Approx(0.183 * 9.81).epsilon(1e-15));
  // The paper's design conditions: M_d > 0 and a2 > a1.
  CHECK(prm.a1 > 0);
  CHECK(prm.a1 * prm.a3 > prm.a2 * prm.a2);
  CHECK(prm.a2 > prm.a1);
}

TEST_CASE("u_es and u_di equal the paper's controller, written by hand", "[generated][paper]") {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), wheel(-50, 50), momentum(-1, 1);
  // Nominal values and a second, arbitrary admissible design, so that a
  // coincidence at one parameter set cannot pass.
  iwp::Params other;
  other.a1 = 0.3, other.a2 = 0.7, other.a3 = 4, other.kp = 0.02, other.kv = 2.5, other.I1 = 0.06;
  for (const iwp::Params& prm : {iwp::Params{}, other}) {
    const PaperController c = paper(prm);
    const auto cp = [&] {
      auto x = inertia_wheel_pendulum_default_params();
      x.I1 = prm.I1, x.I2 = prm.I2, x.m3 = prm.m3, x.a1 = prm.a1, x.a2 = prm.a2, x.a3 = prm.a3;
      x.kp = prm.kp, x.kv = prm.kv;
      return x;
    }();
    for (int n = 0; n < 200; ++n) {
      const iwp::VecN q(angle(rng), wheel(rng)), p(momentum(rng), momentum(rng));
      INFO("q = " << q.transpose() << ", p = " << p.transpose());
      const double want_es = c.u_es(q), want_di = c.u_di(p);
      CHECK(iwp::u_es(q, p, prm)[0] == Approx(want_es).epsilon(1e-12).margin(1e-12));
      CHECK(iwp::u_di(q, p, prm)[0] == Approx(want_di).epsilon(1e-12).margin(1e-12));
      double r = 0;
      inertia_wheel_pendulum_u_es(q.data(), p.data(), &cp, &r);
      CHECK(r == Approx(want_es).epsilon(1e-12).margin(1e-12));
      inertia_wheel_pendulum_u_di(q.data(), p.data(), &cp, &r);
      CHECK(r == Approx(want_di).epsilon(1e-12).margin(1e-12));
    }
  }
}

TEST_CASE("inertia wheel pendulum: nominal closed loop equals the target dynamics",
          "[generated][physics]") {
  const Verification& v = verified();
  // Constant M and M_d: the kinetic PDE needs no J2.
  CHECK(v.model.J2.is_zero_matrix());
  agreement::require_target_dynamics(v.model, iwp::Params{}, &iwp::plant::dynamics,
                                     &iwp::plant::momentum_rate, &iwp::u_standard, &iwp::energy);
}

TEST_CASE("inertia wheel pendulum: H_d has its strict minimum at q* = 0", "[generated][physics]") {
  const iwp::Params prm;
  const iwp::VecN zero = iwp::VecN::Zero();
  const double at_star = iwp::energy(zero, zero, prm).H_d;
  CHECK(at_star == Approx(0).margin(1e-15));
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> angle(-M_PI / 2, M_PI / 2), wheel(-50, 50);
  for (int n = 0; n < 200; ++n) {
    const iwp::VecN q(angle(rng), wheel(rng));
    INFO("q = " << q.transpose());
    CHECK(iwp::energy(q, zero, prm).H_d > at_star);
  }
}

TEST_CASE("inertia wheel pendulum: only the wheel friction is matched", "[generated][adaptive]") {
  // Pi_G Phi^T beta = (0, beta2 q2_dot): the matched law adapts beta2 only,
  // and the compensation is G (G^T G)^-1 G^T Phi^T beta_hat = beta2_hat q2_dot.
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> x(-1, 1);
  const iwp::Params prm;
  for (int n = 0; n < 50; ++n) {
    const iwp::VecN q(x(rng), x(rng)), q_dot(x(rng), x(rng)), q_ddot(x(rng), x(rng)), p(x(rng), x(rng));
    const iwp::VecK beta_hat(x(rng), x(rng), x(rng));
    CHECK(iwp::compensation(q, q_dot, q_ddot, beta_hat, prm)[0] ==
          Approx(beta_hat[1] * q_dot[1]).epsilon(1e-14).margin(1e-15));
    const iwp::VecK rate = iwp::beta_hat_dot_matched(q, q_dot, q_ddot, p, prm);
    CHECK(rate[0] == 0);
    CHECK(rate[2] == 0);
    const iwp::Energy e = iwp::energy(q, p, prm);
    CHECK(rate[1] == Approx(-prm.gamma[1] * q_dot[1] * e.y_d[0]).epsilon(1e-12).margin(1e-15));
  }
}

TEST_CASE("inertia wheel pendulum Jacobian pieces agree with GiNaC at 20 points", "[generated][jacobian]") {
  const Verification& v = verified();
  REQUIRE(v.report.passed());
  agreement::require_agreement(jacobian_table(v), v.model, JACOBIAN_CPP_IMPLS(iwp), 20);
}
