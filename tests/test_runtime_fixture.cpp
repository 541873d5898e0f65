// The hand-written ball and beam table checked against docs/mathematics.md §3-§9
// and 2, written out again independently here (M, V, M_d, V_d, J2, Phi) with
// finite differences for every gradient.
#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include <cmath>
#include <random>

#include "fixtures/hand_ball_and_beam.hpp"

namespace {

using Eigen::Matrix2d;
using Eigen::Vector2d;
using Eigen::Vector4d;
using Prm = Eigen::Matrix<double, 8, 1>;

const idapbc_system& sys() { return *hand_ball_and_beam(); }

// --- docs/mathematics.md §12, literally ---------------------------------------
Matrix2d M(const Vector2d& q, const Prm& prm) {
  return Eigen::Vector2d(1, prm[0] * prm[0] + q[0] * q[0]).asDiagonal();
}
double V(const Vector2d& q, const Prm& prm) { return prm[1] * q[0] * std::sin(q[1]); }
Matrix2d M_d(const Vector2d& q, const Prm& prm) {
  const double D = prm[0] * prm[0] + q[0] * q[0];
  Matrix2d m;
  m << std::sqrt(2.0) * std::sqrt(D), D, D, std::sqrt(2.0) * std::pow(D, 1.5);
  return m;
}
double V_d(const Vector2d& q, const Prm& prm) {
  const double z = q[1] - std::asinh(q[0] / prm[0]) / std::sqrt(2.0);
  return prm[1] * (1 - std::cos(q[1])) + prm[2] / 2 * z * z;
}
double H(const Vector2d& q, const Vector2d& p, const Prm& prm) {
  return 0.5 * p.dot(M(q, prm).inverse() * p) + V(q, prm);
}
double H_d(const Vector2d& q, const Vector2d& p, const Prm& prm) {
  return 0.5 * p.dot(M_d(q, prm).inverse() * p) + V_d(q, prm);
}
Matrix2d J2(const Vector2d& q, const Vector2d& p, const Prm& prm) {
  const double j = q[0] * p[0] - std::sqrt(2.0) * q[0] * p[1] /
                                     std::sqrt(prm[0] * prm[0] + q[0] * q[0]);
  Matrix2d m;
  m << 0, j, -j, 0;
  return m;
}
const Vector2d G(0, 1);
// Phi^T beta with the acceleration given.
Vector2d Phi_T(const Vector2d& q, const Vector2d& q_dot, const Vector2d& q_ddot,
               const Vector4d& beta) {
  return {beta[2] * std::sin(q[1]) + beta[0] * q_dot[0],
          beta[3] * (q_ddot[1] + q_dot[1]) + beta[2] * q[0] * std::cos(q[1]) +
              beta[1] * q_dot[1]};
}
// Phi w (k) for a vector w (n): the adaptive law's regressor.
Vector4d Phi_times(const Vector2d& q, const Vector2d& q_dot, const Vector2d& q_ddot,
                   const Vector2d& w) {
  return {q_dot[0] * w[0], q_dot[1] * w[1], std::sin(q[1]) * w[0] + q[0] * std::cos(q[1]) * w[1],
          (q_ddot[1] + q_dot[1]) * w[1]};
}

// Central differences in q at fixed p.
template <class F>
Vector2d gradient_q(F f, const Vector2d& q) {
  const double h = 1e-5;
  Vector2d g;
  for (int i = 0; i < 2; ++i) {
    Vector2d a = q, b = q;
    a[i] += h;
    b[i] -= h;
    g[i] = (f(a) - f(b)) / (2 * h);
  }
  return g;
}

// --- random points -----------------------------------------------------------
struct Point {
  Vector2d q, p, q_dot;
  Vector4d beta, beta_hat;
  Prm prm;
};

Point random_point(std::mt19937& rng, const double* prm) {
  std::uniform_real_distribution<double> U(-1, 1);
  Point x;
  x.prm = Eigen::Map<const Prm>(prm);
  x.q = Vector2d(2 * U(rng), 1.5 * U(rng));
  x.p = Vector2d(2 * U(rng), 2 * U(rng));
  x.q_dot = M(x.q, x.prm).inverse() * x.p;
  for (int i = 0; i < 4; ++i) {
    x.beta[i] = 0.5 + 0.4 * U(rng);
    x.beta_hat[i] = 0.5 + 0.4 * U(rng);
  }
  return x;
}

// Every test runs at the default parameters and at case 3's (L = 10, kv = 50).
template <class Check>
void at_random_points(Check check) {
  std::mt19937 rng(20240611);
  for (const double* prm : {sys().prm_default, sys().scenarios[2].prm})
    for (int trial = 0; trial < 50; ++trial) check(random_point(rng, prm));
}

struct PlantEval {
  Matrix2d mass;
  Vector2d f, G;
};
PlantEval plant(const Point& x, const Vector4d& beta) {
  PlantEval e;
  sys().plant(x.q.data(), x.q_dot.data(), beta.data(), x.prm.data(), e.mass.data(), e.f.data(),
              e.G.data());
  return e;
}

struct Energy {
  double H_d;
  double y_d;
  Vector2d grad, v;
};
Energy energy(const Point& x) {
  Energy e;
  sys().energy(x.q.data(), x.p.data(), x.prm.data(), &e.H_d, &e.y_d, e.grad.data(), e.v.data());
  return e;
}

Vector2d momentum_rate(const Point& x, const Vector2d& q_ddot) {
  Vector2d p_dot;
  sys().momentum_rate(x.q.data(), x.q_dot.data(), q_ddot.data(), x.prm.data(), p_dot.data());
  return p_dot;
}

// Adaptive control with the algebraic loop solved on the plant with `beta`.
struct AdaptiveEval {
  Vector2d q_ddot;
  double u;
  Vector4d beta_hat_dot;
};
AdaptiveEval adaptive_loop(const Point& x, int law, const Vector4d& beta) {
  double u0;
  Eigen::Matrix<double, 1, 2> U1;
  Vector4d b0;
  Eigen::Matrix<double, 4, 2> B1;
  sys().adaptive(law, x.q.data(), x.q_dot.data(), x.p.data(), x.beta_hat.data(), x.prm.data(),
                 &u0, U1.data(), b0.data(), B1.data());
  const PlantEval pl = plant(x, beta);
  AdaptiveEval a;
  a.q_ddot = (pl.mass - pl.G * U1).lu().solve(pl.G * u0 + pl.f);
  a.u = u0 + U1 * a.q_ddot;
  a.beta_hat_dot = b0 + B1 * a.q_ddot;
  return a;
}

double rel_diff(double a, double b) { return std::abs(a - b) / (1 + std::abs(a) + std::abs(b)); }
double rel_diff(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).norm() / (1 + a.norm() + b.norm());
}

}  // namespace

TEST_CASE("the table describes ball and beam and its three scenarios") {
  const idapbc_system& s = sys();
  CHECK(s.abi_version == IDAPBC_ABI_VERSION);
  CHECK(std::string(s.name) == "ball_and_beam");
  CHECK(s.n == 2);
  CHECK(s.m == 1);
  CHECK(s.k == 4);
  CHECK(s.n_prm == 8);
  CHECK(s.n_parameters + s.n_gains + s.k == s.n_prm);
  CHECK(std::string(s.prm_info[4].name) == "gamma1");
  CHECK(s.needs_acceleration == 1);
  REQUIRE(s.n_scenarios == 3);
  CHECK(std::string(s.scenarios[0].name) == "case1");
  CHECK(s.scenarios[0].q0[1] == Approx(91.7 * 3.14159265358979 / 180).epsilon(1e-12));
  CHECK(s.scenarios[2].q0[0] == 10);
  CHECK(s.scenarios[2].prm[0] == 10);   // L
  CHECK(s.scenarios[2].prm[3] == 50);   // kv
  CHECK(s.scenarios[1].prm[6] == 1);    // gamma3 of case 2
  CHECK(s.scenarios[2].beta_hat0[2] == 0.05);
}

TEST_CASE("energy(): H_d, its q-gradient, M_d^-1 p and y_d agree with docs/mathematics.md") {
  at_random_points([](const Point& x) {
    const Energy e = energy(x);
    const Vector2d v = M_d(x.q, x.prm).inverse() * x.p;
    CHECK(rel_diff(e.H_d, H_d(x.q, x.p, x.prm)) < 1e-12);
    CHECK(rel_diff(e.v, v) < 1e-12);
    CHECK(rel_diff(e.y_d, G.dot(v)) < 1e-12);
    const Vector2d grad = gradient_q([&](const Vector2d& q) { return H_d(q, x.p, x.prm); }, x.q);
    CHECK(rel_diff(e.grad, grad) < 1e-8);
  });
}

TEST_CASE("u_es is (G^T G)^-1 G^T (grad H - M_d M^-1 grad H_d + J2 M_d^-1 p)") {
  at_random_points([](const Point& x) {
    double u_es, u_di;
    sys().standard(x.q.data(), x.p.data(), x.prm.data(), &u_es, &u_di);
    const Vector2d grad_H = gradient_q([&](const Vector2d& q) { return H(q, x.p, x.prm); }, x.q);
    const Vector2d grad_Hd = gradient_q([&](const Vector2d& q) { return H_d(q, x.p, x.prm); }, x.q);
    const Vector2d v = M_d(x.q, x.prm).inverse() * x.p;
    const Vector2d bracket = grad_H - M_d(x.q, x.prm) * M(x.q, x.prm).inverse() * grad_Hd +
                             J2(x.q, x.p, x.prm) * v;
    CHECK(rel_diff(u_es, G.dot(bracket) / G.dot(G)) < 1e-8);
    CHECK(rel_diff(u_di, -x.prm[3] * G.dot(v)) < 1e-12);
    // The matching PDEs: the bracket has no component outside span(G).
    CHECK(std::abs(bracket[0]) < 1e-7 * (1 + bracket.norm()));
  });
}

TEST_CASE("the plant is (M + A) q_ddot = G u - M_dot q_dot + 1/2 grad(q_dot^T M q_dot) - grad V - b") {
  std::mt19937 rng(7);
  std::normal_distribution<double> N;
  at_random_points([&](const Point& x) {
    const PlantEval pl = plant(x, x.beta);
    const Vector2d q_ddot(N(rng), N(rng));
    const double u = N(rng);
    // Lagrange's equation with the uncertainty term, written from p = M q_dot.
    const double h = 1e-6;
    const Vector2d q_next = x.q + h * x.q_dot, q_prev = x.q - h * x.q_dot;
    const Matrix2d M_dot = (M(q_next, x.prm) - M(q_prev, x.prm)) / (2 * h);
    const Vector2d grad_T = gradient_q(
        [&](const Vector2d& q) { return 0.5 * x.q_dot.dot(M(q, x.prm) * x.q_dot); }, x.q);
    const Vector2d grad_V = gradient_q([&](const Vector2d& q) { return V(q, x.prm); }, x.q);
    const Vector2d lagrange = M(x.q, x.prm) * q_ddot + M_dot * x.q_dot - grad_T + grad_V +
                              Phi_T(x.q, x.q_dot, q_ddot, x.beta) - G * u;
    const Vector2d table = pl.mass * q_ddot - pl.G * u - pl.f;
    CHECK(rel_diff(table, lagrange) < 1e-8);
    CHECK(rel_diff(pl.G, G) == 0);
    // momentum_rate is d/dt (M q_dot).
    CHECK(rel_diff(momentum_rate(x, q_ddot), M(x.q, x.prm) * q_ddot + M_dot * x.q_dot) < 1e-8);
  });
}

TEST_CASE("standard IDA-PBC on the nominal plant gives the target port-Hamiltonian dynamics") {
  at_random_points([](const Point& x) {
    double u_es, u_di;
    sys().standard(x.q.data(), x.p.data(), x.prm.data(), &u_es, &u_di);
    const PlantEval pl = plant(x, Vector4d::Zero());
    const Vector2d q_ddot = pl.mass.lu().solve(pl.G * (u_es + u_di) + pl.f);
    const Vector2d p_dot = momentum_rate(x, q_ddot);

    const Vector2d grad_Hd = gradient_q([&](const Vector2d& q) { return H_d(q, x.p, x.prm); }, x.q);
    const Vector2d v = M_d(x.q, x.prm).inverse() * x.p;
    const Vector2d target = -M_d(x.q, x.prm) * M(x.q, x.prm).inverse() * grad_Hd +
                            (J2(x.q, x.p, x.prm) - G * x.prm[3] * G.transpose()) * v;
    INFO("q = " << x.q.transpose() << ", p = " << x.p.transpose());
    CHECK(rel_diff(p_dot, target) < 1e-7);

    // d/dt H_d = grad_q H_d . q_dot + (M_d^-1 p) . p_dot = -y_d^T Kv y_d.
    const Energy e = energy(x);
    const double measured = e.grad.dot(x.q_dot) + e.v.dot(p_dot);
    CHECK(rel_diff(measured, -x.prm[3] * e.y_d * e.y_d) < 1e-10);
    const Vector4d zero = Vector4d::Zero();
    CHECK(rel_diff(measured, sys().dHd_dt(x.q.data(), x.q_dot.data(), q_ddot.data(), x.p.data(),
                                          zero.data(), x.prm.data())) < 1e-10);
  });
}

TEST_CASE("dHd_dt predicts d/dt H_d of the standard loop on the uncertain plant") {
  at_random_points([](const Point& x) {
    double u_es, u_di;
    sys().standard(x.q.data(), x.p.data(), x.prm.data(), &u_es, &u_di);
    const PlantEval pl = plant(x, x.beta);
    const Vector2d q_ddot = pl.mass.lu().solve(pl.G * (u_es + u_di) + pl.f);
    const Energy e = energy(x);
    const double measured = e.grad.dot(x.q_dot) + e.v.dot(momentum_rate(x, q_ddot));
    const double predicted = sys().dHd_dt(x.q.data(), x.q_dot.data(), q_ddot.data(), x.p.data(),
                                          x.beta.data(), x.prm.data());
    CHECK(rel_diff(measured, predicted) < 1e-10);
    CHECK(rel_diff(predicted, -x.prm[3] * e.y_d * e.y_d -
                                  e.v.dot(Phi_T(x.q, x.q_dot, q_ddot, x.beta))) < 1e-12);
  });
}

TEST_CASE("adaptive control and both laws follow docs/mathematics.md, loop solved") {
  for (int law : {IDAPBC_LAW_PAPER, IDAPBC_LAW_MATCHED}) {
    INFO("law " << law);
    at_random_points([law](const Point& x) {
      const AdaptiveEval a = adaptive_loop(x, law, x.beta);
      double u_es, u_di;
      sys().standard(x.q.data(), x.p.data(), x.prm.data(), &u_es, &u_di);
      // u* = u_es + u_di + (G^T G)^-1 G^T Phi^T beta_hat, at the acceleration it causes.
      const double u_star =
          u_es + u_di + G.dot(Phi_T(x.q, x.q_dot, a.q_ddot, x.beta_hat)) / G.dot(G);
      CHECK(rel_diff(a.u, u_star) < 1e-12);
      // The plant is satisfied by that acceleration.
      const PlantEval pl = plant(x, x.beta);
      CHECK(rel_diff(pl.mass * a.q_ddot, pl.G * a.u + pl.f) < 1e-12);

      const Vector2d v = M_d(x.q, x.prm).inverse() * x.p;
      const Matrix2d Pi_G = G * G.transpose() / G.dot(G);
      const Vector2d w = law == IDAPBC_LAW_MATCHED ? Vector2d(Pi_G * v) : v;
      const Vector4d gamma = x.prm.tail<4>();
      const Vector4d law_rate = -gamma.cwiseProduct(Phi_times(x.q, x.q_dot, a.q_ddot, w));
      CHECK(rel_diff(a.beta_hat_dot, law_rate) < 1e-12);
    });
  }
}

TEST_CASE("dHd_star_dt predicts the measured d/dt H_d* of the adaptive loop") {
  for (int law : {IDAPBC_LAW_PAPER, IDAPBC_LAW_MATCHED}) {
    INFO("law " << law);
    at_random_points([law](const Point& x) {
      const AdaptiveEval a = adaptive_loop(x, law, x.beta);
      const Energy e = energy(x);
      const Vector4d gamma = x.prm.tail<4>();
      const double measured =
          e.grad.dot(x.q_dot) + e.v.dot(momentum_rate(x, a.q_ddot)) -
          (x.beta - x.beta_hat).cwiseQuotient(gamma).dot(a.beta_hat_dot);
      const double predicted =
          sys().dHd_star_dt(law, x.q.data(), x.q_dot.data(), a.q_ddot.data(), x.p.data(),
                            x.beta_hat.data(), x.beta.data(), x.prm.data());
      CHECK(rel_diff(measured, predicted) < 1e-10);
      // The remainder is -(M_d^-1 p)^T (I - Pi_G) Phi^T c: first row only here.
      const Vector4d& c = law == IDAPBC_LAW_MATCHED ? x.beta : x.beta_hat;
      const double remainder = -e.v[0] * Phi_T(x.q, x.q_dot, a.q_ddot, c)[0];
      CHECK(rel_diff(predicted, -x.prm[3] * e.y_d * e.y_d + remainder) < 1e-12);
    });
  }
}
