// The committed generated/pvtol code, compiled here with -Werror (C++ and
// C99), against GiNaC's evaluation of the expressions it came from, against
// the physics it must implement, and against the PVTOL controller of Acosta,
// Ortega, Astolfi, Mahindrakar (2005) written out by hand.
#include <Eigen/Dense>

#include <cmath>

#include "check/verification.hpp"
#include "codegen/function_table.hpp"
#include "generated_agreement.hpp"
#include "jacobian_agreement.hpp"
#include "pvtol_controller.h"
#include "pvtol_controller.hpp"
#include "pvtol_jacobian.hpp"
#include "pvtol_plant.hpp"
#include "spec/spec_loader.hpp"

using namespace idapbc;
namespace pv = idapbc::pvtol;

namespace {

const Verification& verified() {
  static const Spec spec = load_spec(std::string(IDAPBC_SOURCE_DIR) + "/systems/pvtol.toml");
  static const Verification v = verify(spec);
  return v;
}

using Real = long double;  // extra digits keep the comparison about the mathematics
using Mat3 = Eigen::Matrix<Real, 3, 3>;
using Vec3 = Eigen::Matrix<Real, 3, 1>;
using Mat32 = Eigen::Matrix<Real, 3, 2>;
using Vec2 = Eigen::Matrix<Real, 2, 1>;

/// The paper's PVTOL design, by hand. M = I, V = g y,
/// G = [[-s, eps c], [c, eps s], [0, 1]] (c = cos q3, s = sin q3),
/// M_d = [[k1 eps c^2 + k3, k1 eps c s, k1 c], [k1 eps c s, -k1 eps c^2 + k3, k1 s],
///        [k1 c, k1 s, k2]],
/// V_d = g/K (1 - c) + kp1/2 z1^2 + kp2/2 z2^2, K = k1 - eps k2,
/// z1 = x - k3/K s, z2 = y + (k3 - eps k1)/K (c - 1).
///
/// J2: with M = I the kinetic PDE is K w^T M_d' w + 2 G_perp J2 w = 0 for all
/// w = M_d^-1 p (G_perp = (c, s, -eps), G_perp M_d e3 = K). For the member of
/// the J2 family with J2(1,3) = J2(2,3) = 0 (the one the generator reports),
/// G_perp J2 w = j b^T w with b = (-s, c, 0), j = a^T w, so
/// a b^T + b a^T = -K M_d'. In the orthonormal frame (b, u = (c, s, 0), e3):
/// a.b = -K b^T M_d' b / 2, a.u = -K b^T M_d' u, a.e3 = -K b^T M_d' e3, and the
/// frame's other entries of M_d' (uu, ue3, e3e3) must vanish -- the condition
/// on the paper's M_d, tested below.
struct PaperController {
  Real eps, g, k1, k2, k3, kp1, kp2, kv1, kv2;

  explicit PaperController(const pv::Params& p)
      : eps(p.eps), g(p.g), k1(p.k1), k2(p.k2), k3(p.k3), kp1(p.kp1), kp2(p.kp2), kv1(p.kv1),
        kv2(p.kv2) {}

  Real K() const { return k1 - eps * k2; }
  Mat32 G(Real q3) const {
    const Real c = std::cos(q3), s = std::sin(q3);
    return (Mat32() << -s, eps * c, c, eps * s, 0, 1).finished();
  }
  Mat3 Md(Real q3) const {
    const Real c = std::cos(q3), s = std::sin(q3);
    return (Mat3() << k1 * eps * c * c + k3, k1 * eps * c * s, k1 * c,
            k1 * eps * c * s, -k1 * eps * c * c + k3, k1 * s,
            k1 * c, k1 * s, k2).finished();
  }
  Mat3 dMd(Real q3) const {
    const Real c = std::cos(q3), s = std::sin(q3);
    return (Mat3() << -2 * k1 * eps * c * s, k1 * eps * (c * c - s * s), -k1 * s,
            k1 * eps * (c * c - s * s), 2 * k1 * eps * c * s, k1 * c,
            -k1 * s, k1 * c, 0).finished();
  }
  Vec3 b(Real q3) const { return Vec3(-std::sin(q3), std::cos(q3), 0); }
  Vec3 u(Real q3) const { return Vec3(std::cos(q3), std::sin(q3), 0); }
  /// The entries of M_d' that J2 (with J2(1,3) = J2(2,3) = 0) cannot absorb.
  Vec3 obstruction(Real q3) const {
    const Mat3 D = dMd(q3);
    const Vec3 e3(0, 0, 1);
    return Vec3(u(q3).dot(D * u(q3)), u(q3).dot(D * e3), e3.dot(D * e3));
  }
  Vec3 a(Real q3) const {
    const Mat3 D = dMd(q3);
    const Vec3 bb = b(q3), uu = u(q3), e3(0, 0, 1);
    return -K() * (bb.dot(D * bb) / 2 * bb + bb.dot(D * uu) * uu + bb.dot(D * e3) * e3);
  }
  Vec3 grad_Vd(const Vec3& q) const {
    const Real c = std::cos(q[2]), s = std::sin(q[2]);
    const Real z1 = q[0] - k3 / K() * s, z2 = q[1] + (k3 - eps * k1) / K() * (c - 1);
    return Vec3(kp1 * z1, kp2 * z2, g / K() * s - kp1 * z1 * k3 / K() * c - kp2 * z2 * (k3 - eps * k1) / K() * s);
  }
  /// u_es = (G^T G)^-1 G^T (grad V - M_d grad_q H_d + J2 M_d^-1 p), M = I.
  Vec2 u_es(const Vec3& q, const Vec3& p) const {
    const Mat3 D = Md(q[2]);
    const Vec3 w = D.inverse() * p;
    const Vec3 grad_Hd = grad_Vd(q) - Vec3(0, 0, w.dot(dMd(q[2]) * w) / 2);
    const Real j = a(q[2]).dot(w);
    const Vec3 J2w(j * w[1], -j * w[0], 0);
    const Mat32 Gq = G(q[2]);
    const Vec3 r = Vec3(0, g, 0) - D * grad_Hd + J2w;
    return (Gq.transpose() * Gq).inverse() * Gq.transpose() * r;
  }
  Vec2 u_di(const Vec3& q, const Vec3& p) const {
    const Vec2 y = G(q[2]).transpose() * Md(q[2]).inverse() * p;  // y_d
    return Vec2(-kv1 * y[0], -kv2 * y[1]);
  }
};

}  // namespace

TEST_CASE("PVTOL C++ target agrees with GiNaC at 100 points", "[generated][agreement]") {
  const Verification& v = verified();
  REQUIRE(v.report.passed());
  agreement::require_agreement(function_table(v), v.model, AGREEMENT_CPP_IMPLS(pv), 100);
}

TEST_CASE("PVTOL C99 target agrees with GiNaC at 100 points", "[generated][agreement]") {
  const Verification& v = verified();
  agreement::require_agreement(function_table(v), v.model, AGREEMENT_C_IMPLS(pvtol, 3, 2, 3), 100);
}

TEST_CASE("PVTOL: the paper's M_d leaves J2 nothing it cannot absorb", "[generated][paper]") {
  const PaperController c{pv::Params{}};
  for (Real q3 = -1.2L; q3 <= 1.2L; q3 += 0.05L)
    CHECK(static_cast<double>(c.obstruction(q3).norm()) <= 1e-15);
  // Not vacuous: a different (1,3) entry breaks it.
  PaperController bent = c;
  const Real q3 = 0.4L;
  Mat3 D = bent.dMd(q3);
  D(0, 2) = D(2, 0) = -2 * bent.k1 * std::sin(q3);
  CHECK(static_cast<double>(std::abs(bent.u(q3).dot(D * Vec3(0, 0, 1)))) > 0.1);
}

TEST_CASE("PVTOL u_es and u_di equal the paper's controller, written by hand",
          "[generated][paper]") {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> pos(-10, 10), roll(-1.2, 1.2), momentum(-2, 2);
  pv::Params other;
  other.eps = 0.3, other.g = 9.81, other.k1 = 2, other.k2 = 3, other.k3 = 4;
  other.kp1 = 0.8, other.kp2 = 2, other.kv1 = 0.5, other.kv2 = 4;
  for (const pv::Params& prm : {pv::Params{}, other}) {
    const PaperController c(prm);
    auto cprm = pvtol_default_params();
    cprm.eps = prm.eps, cprm.g = prm.g, cprm.k1 = prm.k1, cprm.k2 = prm.k2, cprm.k3 = prm.k3;
    cprm.kp1 = prm.kp1, cprm.kp2 = prm.kp2, cprm.kv1 = prm.kv1, cprm.kv2 = prm.kv2;
    for (int n = 0; n < 200; ++n) {
      const pv::VecN q(pos(rng), pos(rng), roll(rng)), p(momentum(rng), momentum(rng), momentum(rng));
      INFO("q = " << q.transpose() << ", p = " << p.transpose());
      const Vec2 want_es = c.u_es(q.cast<Real>(), p.cast<Real>());
      const Vec2 want_di = c.u_di(q.cast<Real>(), p.cast<Real>());
      const pv::VecM es = pv::u_es(q, p, prm), di = pv::u_di(q, p, prm);
      double es_c[2], di_c[2];
      pvtol_u_es(q.data(), p.data(), &cprm, es_c);
      pvtol_u_di(q.data(), p.data(), &cprm, di_c);
      for (int i = 0; i < 2; ++i) {
        const double tol_es = 1e-10 * (1 + std::abs(static_cast<double>(want_es[i])));
        const double tol_di = 1e-10 * (1 + std::abs(static_cast<double>(want_di[i])));
        CHECK(std::abs(es[i] - static_cast<double>(want_es[i])) <= tol_es);
        CHECK(std::abs(es_c[i] - static_cast<double>(want_es[i])) <= tol_es);
        CHECK(std::abs(di[i] - static_cast<double>(want_di[i])) <= tol_di);
        CHECK(std::abs(di_c[i] - static_cast<double>(want_di[i])) <= tol_di);
      }
    }
  }
}

TEST_CASE("PVTOL hovers: u = (g, 0) at the target", "[generated][physics]") {
  const pv::Params prm;
  const pv::VecN zero = pv::VecN::Zero();
  const pv::VecM u = pv::u_standard(zero, zero, prm);
  CHECK(u[0] == Approx(prm.g).epsilon(1e-14));
  CHECK(u[1] == Approx(0).margin(1e-14));
}

TEST_CASE("PVTOL: nominal closed loop equals the target dynamics", "[generated][physics]") {
  const Verification& v = verified();
  agreement::require_target_dynamics(v.model, pv::Params{}, &pv::plant::dynamics,
                                     &pv::plant::momentum_rate, &pv::u_standard, &pv::energy);
}

TEST_CASE("pvtol Jacobian pieces agree with GiNaC at 20 points", "[generated][jacobian]") {
  const Verification& v = verified();
  REQUIRE(v.report.passed());
  agreement::require_agreement(jacobian_table(v), v.model, JACOBIAN_CPP_IMPLS(pv), 20);
}
