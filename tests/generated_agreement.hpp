// Shared machinery of the agreement tests: every function emitted for a system
// is called, compiled (C++ and C), at seeded random points and compared with
// GiNaC's evaluation of the symbolic expression it was generated from.
#pragma once

#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <functional>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "codegen/function_table.hpp"
#include "model/calculus.hpp"
#include "zero/magnitude.hpp"

namespace agreement {

/// The inputs of one call, as doubles and as GiNaC substitutions.
struct Point {
  std::vector<double> q, q_dot, q_ddot, p, beta_hat, beta;
  GiNaC::exmap values;
};

/// Every entry of every output, in function-table order, row by row.
using Outputs = std::vector<double>;
using Impl = std::function<Outputs(const Point&)>;

template <class Matrix>
void append(Outputs& out, const Matrix& a) {
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    for (Eigen::Index j = 0; j < a.cols(); ++j) out.push_back(a(i, j));
}
inline void append(Outputs& out, double x) { out.push_back(x); }

/// A column-major C array of rows x cols, appended row by row.
template <class Real>
void append_c(Outputs& out, const Real* a, int rows, int cols) {
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) out.push_back(a[i + j * rows]);
}

/// Inputs in the C target's precision (a temporary that lives as long as
/// the call it is passed to).
template <class Real>
std::vector<Real> as(const std::vector<double>& x) {
  return std::vector<Real>(x.begin(), x.end());
}

template <class V>
V vec(const std::vector<double>& x) {
  return Eigen::Map<const V>(x.data());
}

/// A seeded point: q in the domain box, everything else in [-1, 1], the
/// parameters at their nominal values (what Params{} holds).
inline Point random_point(const idapbc::SymbolicModel& s, std::mt19937_64& rng) {
  Point x;
  x.values = s.nominal();
  auto fill = [&](const idapbc::Symbols& syms, std::vector<double>& out, double lo, double hi,
                  bool is_q) {
    for (std::size_t i = 0; i < syms.size(); ++i) {
      const double a = is_q ? s.spec->coordinates[i].lo : lo;
      const double b = is_q ? s.spec->coordinates[i].hi : hi;
      const double v = std::uniform_real_distribution<double>(a, b)(rng);
      out.push_back(v);
      x.values[syms[i]] = v;
    }
  };
  fill(s.q, x.q, 0, 0, true);
  fill(s.q_dot, x.q_dot, -1, 1, false);
  fill(s.q_ddot, x.q_ddot, -1, 1, false);
  fill(s.p, x.p, -1, 1, false);
  fill(s.beta_hat, x.beta_hat, -1, 1, false);
  fill(s.beta, x.beta, -1, 1, false);
  // The structured derivation's M^-1 and M_d^-1 entries, numerically at q.
  REQUIRE(s.complete(x.values));
  return x;
}

/// Calls every function of `table` through `impls` at `points` seeded points
/// and requires agreement with GiNaC to 1e-12 of the expression's magnitude
/// (the size it has without cancellation: relative, or absolute near zero).
inline void require_agreement(const std::vector<idapbc::FunctionSpec>& table,
                              const idapbc::SymbolicModel& model,
                              const std::map<std::string, Impl>& impls, int points,
                              double tolerance = 1e-12, double* max_error = nullptr) {
  std::mt19937_64 rng(20261212);
  double worst = 0;
  for (const idapbc::FunctionSpec& f : table) {
    INFO("function " << f.name);
    const auto impl = impls.find(f.name);
    REQUIRE(impl != impls.end());
    for (int n = 0; n < points; ++n) {
      const Point x = random_point(model, rng);
      const Outputs got = impl->second(x);
      std::size_t at = 0;
      for (const idapbc::FunctionOutput& o : f.outputs)
        for (unsigned i = 0; i < o.value.rows(); ++i)
          for (unsigned j = 0; j < o.value.cols(); ++j, ++at) {
            REQUIRE(at < got.size());
            const GiNaC::ex e = o.value(i, j);
            const double want = idapbc::to_double(e, x.values);
            const double scale =
                std::max(1e-300, GiNaC::ex_to<GiNaC::numeric>(idapbc::magnitude(e, x.values))
                                     .to_double());
            INFO(o.name << "(" << i << "," << j << ") = " << e);
            INFO("generated " << got[at] << ", GiNaC " << want << ", magnitude " << scale);
            const double error = std::abs(got[at] - want) / std::max(scale, 1e-3);
            worst = std::max(worst, error);
            REQUIRE(error <= tolerance);
          }
      REQUIRE(at == got.size());
    }
  }
  if (max_error) *max_error = worst;
}

/// The nominal plant (beta = 0) driven by the standard controller u_es + u_di
/// follows the target port-Hamiltonian dynamics of docs/mathematics.md §4,
///   p_dot = -M_d M^-1 grad_q H_d + (J2 - G Kv G^T) M_d^-1 p,
/// with M_d, J2 and Kv evaluated by GiNaC; q_dot = M^-1 M_d (M_d^-1 p); and
/// d/dt H_d = -y_d^T Kv y_d. Checked at `points` seeded points. The
/// arguments are the generated functions of one system namespace.
template <class VecN, class VecK, class VecM, class Params, class Dynamics, class Energy>
void require_target_dynamics(const idapbc::SymbolicModel& s, const Params& prm,
                             Dynamics (*dynamics)(const VecN&, const VecN&, const VecK&, const Params&),
                             VecN (*momentum_rate)(const VecN&, const VecN&, const VecN&, const Params&),
                             VecM (*u_standard)(const VecN&, const VecN&, const Params&),
                             Energy (*energy)(const VecN&, const VecN&, const Params&),
                             int points = 100) {
  std::mt19937_64 rng(7);
  const VecK no_beta = VecK::Zero();
  for (int n = 0; n < points; ++n) {
    const Point x = random_point(s, rng);
    const VecN q = vec<VecN>(x.q), p = vec<VecN>(x.p);
    const VecN q_dot = dynamics(q, VecN::Zero(), no_beta, prm).mass.lu().solve(p);
    const Dynamics d = dynamics(q, q_dot, no_beta, prm);
    const VecN q_ddot = d.mass.lu().solve(d.G * u_standard(q, p, prm) + d.force);
    const VecN p_dot = momentum_rate(q, q_dot, q_ddot, prm);
    const Energy e = energy(q, p, prm);
    const Eigen::MatrixXd Md = idapbc::to_eigen(s.M_d, x.values);
    const Eigen::MatrixXd J2 = idapbc::to_eigen(s.J2, x.values);
    const Eigen::MatrixXd Kv = idapbc::to_eigen(s.Kv, x.values);
    const Eigen::VectorXd target =
        -Md * d.mass.lu().solve(e.grad_q_Hd) + (J2 - d.G * Kv * d.G.transpose()) * e.Md_inv_p;
    INFO("q = " << q.transpose() << ", p = " << p.transpose());
    CHECK((p_dot - target).norm() <= 1e-9 * (1 + target.norm()));
    CHECK((q_dot - d.mass.lu().solve(Md * e.Md_inv_p)).norm() <= 1e-12 * (1 + q_dot.norm()));
    const double dHd = e.grad_q_Hd.dot(q_dot) + e.Md_inv_p.dot(p_dot);
    CHECK(dHd == Approx(-e.y_d.dot(Kv * e.y_d)).epsilon(1e-9).margin(1e-12));
  }
}

}  // namespace agreement

/// The C++ target's functions of system namespace N, at Params{} defaults.
#define AGREEMENT_CPP_IMPLS(N)                                                                  \
  std::map<std::string, agreement::Impl> {                                                     \
    {"momentum", [](const agreement::Point& x) { agreement::Outputs o; agreement::append(o, N::momentum(agreement::vec<N::VecN>(x.q), agreement::vec<N::VecN>(x.q_dot), N::Params{})); return o; }}, \
    {"u_es", [](const agreement::Point& x) { agreement::Outputs o; agreement::append(o, N::u_es(agreement::vec<N::VecN>(x.q), agreement::vec<N::VecN>(x.p), N::Params{})); return o; }}, \
    {"u_di", [](const agreement::Point& x) { agreement::Outputs o; agreement::append(o, N::u_di(agreement::vec<N::VecN>(x.q), agreement::vec<N::VecN>(x.p), N::Params{})); return o; }}, \
    {"u_standard", [](const agreement::Point& x) { agreement::Outputs o; agreement::append(o, N::u_standard(agreement::vec<N::VecN>(x.q), agreement::vec<N::VecN>(x.p), N::Params{})); return o; }}, \
    {"compensation", [](const agreement::Point& x) { agreement::Outputs o; agreement::append(o, N::compensation(agreement::vec<N::VecN>(x.q), agreement::vec<N::VecN>(x.q_dot), agreement::vec<N::VecN>(x.q_ddot), agreement::vec<N::VecK>(x.beta_hat), N::Params{})); return o; }}, \
    {"u_star", [](const agreement::Point& x) { agreement::Outputs o; agreement::append(o, N::u_star(agreement::vec<N::VecN>(x.q), agreement::vec<N::VecN>(x.q_dot), agreement::vec<N::VecN>(x.q_ddot), agreement::vec<N::VecN>(x.p), agreement::vec<N::VecK>(x.beta_hat), N::Params{})); return o; }}, \
    {"beta_hat_dot_paper", [](const agreement::Point& x) { agreement::Outputs o; agreement::append(o, N::beta_hat_dot_paper(agreement::vec<N::VecN>(x.q), agreement::vec<N::VecN>(x.q_dot), agreement::vec<N::VecN>(x.q_ddot), agreement::vec<N::VecN>(x.p), N::Params{})); return o; }}, \
    {"beta_hat_dot_matched", [](const agreement::Point& x) { agreement::Outputs o; agreement::append(o, N::beta_hat_dot_matched(agreement::vec<N::VecN>(x.q), agreement::vec<N::VecN>(x.q_dot), agreement::vec<N::VecN>(x.q_ddot), agreement::vec<N::VecN>(x.p), N::Params{})); return o; }}, \
    {"adaptive_paper", [](const agreement::Point& x) { const auto s = N::adaptive_paper(agreement::vec<N::VecN>(x.q), agreement::vec<N::VecN>(x.q_dot), agreement::vec<N::VecN>(x.p), agreement::vec<N::VecK>(x.beta_hat), N::Params{}); agreement::Outputs o; agreement::append(o, s.u0); agreement::append(o, s.U1); agreement::append(o, s.b0); agreement::append(o, s.B1); return o; }}, \
    {"adaptive_matched", [](const agreement::Point& x) { const auto s = N::adaptive_matched(agreement::vec<N::VecN>(x.q), agreement::vec<N::VecN>(x.q_dot), agreement::vec<N::VecN>(x.p), agreement::vec<N::VecK>(x.beta_hat), N::Params{}); agreement::Outputs o; agreement::append(o, s.u0); agreement::append(o, s.U1); agreement::append(o, s.b0); agreement::append(o, s.B1); return o; }}, \
    {"step_standard", [](const agreement::Point& x) { agreement::Outputs o; agreement::append(o, N::step_standard(agreement::vec<N::VecN>(x.q), agreement::vec<N::VecN>(x.q_dot), N::Params{})); return o; }}, \
    {"step_paper", [](const agreement::Point& x) { const auto s = N::step_paper(agreement::vec<N::VecN>(x.q), agreement::vec<N::VecN>(x.q_dot), agreement::vec<N::VecN>(x.q_ddot), agreement::vec<N::VecK>(x.beta_hat), N::Params{}); agreement::Outputs o; agreement::append(o, s.u); agreement::append(o, s.beta_hat_dot); agreement::append(o, s.U1); agreement::append(o, s.B1); return o; }}, \
    {"step_matched", [](const agreement::Point& x) { const auto s = N::step_matched(agreement::vec<N::VecN>(x.q), agreement::vec<N::VecN>(x.q_dot), agreement::vec<N::VecN>(x.q_ddot), agreement::vec<N::VecK>(x.beta_hat), N::Params{}); agreement::Outputs o; agreement::append(o, s.u); agreement::append(o, s.beta_hat_dot); agreement::append(o, s.U1); agreement::append(o, s.B1); return o; }}, \
    {"energy", [](const agreement::Point& x) { const auto e = N::energy(agreement::vec<N::VecN>(x.q), agreement::vec<N::VecN>(x.p), N::Params{}); agreement::Outputs o; agreement::append(o, e.H_d); agreement::append(o, e.y_d); agreement::append(o, e.grad_q_Hd); agreement::append(o, e.Md_inv_p); return o; }}, \
    {"dHd_star_dt_paper", [](const agreement::Point& x) { agreement::Outputs o; agreement::append(o, N::dHd_star_dt_paper(agreement::vec<N::VecN>(x.q), agreement::vec<N::VecN>(x.q_dot), agreement::vec<N::VecN>(x.q_ddot), agreement::vec<N::VecN>(x.p), agreement::vec<N::VecK>(x.beta_hat), N::Params{})); return o; }}, \
    {"dHd_star_dt_matched", [](const agreement::Point& x) { agreement::Outputs o; agreement::append(o, N::dHd_star_dt_matched(agreement::vec<N::VecN>(x.q), agreement::vec<N::VecN>(x.q_dot), agreement::vec<N::VecN>(x.q_ddot), agreement::vec<N::VecN>(x.p), agreement::vec<N::VecK>(x.beta), N::Params{})); return o; }}, \
    {"dHd_dt_standard", [](const agreement::Point& x) { agreement::Outputs o; agreement::append(o, N::dHd_dt_standard(agreement::vec<N::VecN>(x.q), agreement::vec<N::VecN>(x.q_dot), agreement::vec<N::VecN>(x.q_ddot), agreement::vec<N::VecN>(x.p), agreement::vec<N::VecK>(x.beta), N::Params{})); return o; }}, \
    {"dynamics", [](const agreement::Point& x) { const auto d = N::plant::dynamics(agreement::vec<N::VecN>(x.q), agreement::vec<N::VecN>(x.q_dot), agreement::vec<N::VecK>(x.beta), N::Params{}); agreement::Outputs o; agreement::append(o, d.mass); agreement::append(o, d.force); agreement::append(o, d.G); return o; }}, \
    {"momentum_rate", [](const agreement::Point& x) { agreement::Outputs o; agreement::append(o, N::plant::momentum_rate(agreement::vec<N::VecN>(x.q), agreement::vec<N::VecN>(x.q_dot), agreement::vec<N::VecN>(x.q_ddot), N::Params{})); return o; }}, \
  }

/// The C target's functions of system S (prefix S_), at S_default_params().
/// N, M, K are the sizes.
#define AGREEMENT_C_IMPLS_T(S, N, M, K, REAL)                                                           \
  std::map<std::string, agreement::Impl> {                                                     \
    {"momentum", [](const agreement::Point& x) { const auto prm = S##_default_params(); REAL r[N]; S##_momentum(agreement::as<REAL>(x.q).data(), agreement::as<REAL>(x.q_dot).data(), &prm, r); agreement::Outputs o; agreement::append_c(o, r, N, 1); return o; }}, \
    {"u_es", [](const agreement::Point& x) { const auto prm = S##_default_params(); REAL r[M]; S##_u_es(agreement::as<REAL>(x.q).data(), agreement::as<REAL>(x.p).data(), &prm, r); agreement::Outputs o; agreement::append_c(o, r, M, 1); return o; }}, \
    {"u_di", [](const agreement::Point& x) { const auto prm = S##_default_params(); REAL r[M]; S##_u_di(agreement::as<REAL>(x.q).data(), agreement::as<REAL>(x.p).data(), &prm, r); agreement::Outputs o; agreement::append_c(o, r, M, 1); return o; }}, \
    {"u_standard", [](const agreement::Point& x) { const auto prm = S##_default_params(); REAL r[M]; S##_u_standard(agreement::as<REAL>(x.q).data(), agreement::as<REAL>(x.p).data(), &prm, r); agreement::Outputs o; agreement::append_c(o, r, M, 1); return o; }}, \
    {"compensation", [](const agreement::Point& x) { const auto prm = S##_default_params(); REAL r[M]; S##_compensation(agreement::as<REAL>(x.q).data(), agreement::as<REAL>(x.q_dot).data(), agreement::as<REAL>(x.q_ddot).data(), agreement::as<REAL>(x.beta_hat).data(), &prm, r); agreement::Outputs o; agreement::append_c(o, r, M, 1); return o; }}, \
    {"u_star", [](const agreement::Point& x) { const auto prm = S##_default_params(); REAL r[M]; S##_u_star(agreement::as<REAL>(x.q).data(), agreement::as<REAL>(x.q_dot).data(), agreement::as<REAL>(x.q_ddot).data(), agreement::as<REAL>(x.p).data(), agreement::as<REAL>(x.beta_hat).data(), &prm, r); agreement::Outputs o; agreement::append_c(o, r, M, 1); return o; }}, \
    {"beta_hat_dot_paper", [](const agreement::Point& x) { const auto prm = S##_default_params(); REAL r[K + 1]; S##_beta_hat_dot_paper(agreement::as<REAL>(x.q).data(), agreement::as<REAL>(x.q_dot).data(), agreement::as<REAL>(x.q_ddot).data(), agreement::as<REAL>(x.p).data(), &prm, r); agreement::Outputs o; agreement::append_c(o, r, K, 1); return o; }}, \
    {"beta_hat_dot_matched", [](const agreement::Point& x) { const auto prm = S##_default_params(); REAL r[K + 1]; S##_beta_hat_dot_matched(agreement::as<REAL>(x.q).data(), agreement::as<REAL>(x.q_dot).data(), agreement::as<REAL>(x.q_ddot).data(), agreement::as<REAL>(x.p).data(), &prm, r); agreement::Outputs o; agreement::append_c(o, r, K, 1); return o; }}, \
    {"adaptive_paper", [](const agreement::Point& x) { const auto prm = S##_default_params(); REAL u0[M], U1[M * N], b0[K + 1], B1[K * N + 1]; S##_adaptive_paper(agreement::as<REAL>(x.q).data(), agreement::as<REAL>(x.q_dot).data(), agreement::as<REAL>(x.p).data(), agreement::as<REAL>(x.beta_hat).data(), &prm, u0, U1, b0, B1); agreement::Outputs o; agreement::append_c(o, u0, M, 1); agreement::append_c(o, U1, M, N); agreement::append_c(o, b0, K, 1); agreement::append_c(o, B1, K, N); return o; }}, \
    {"adaptive_matched", [](const agreement::Point& x) { const auto prm = S##_default_params(); REAL u0[M], U1[M * N], b0[K + 1], B1[K * N + 1]; S##_adaptive_matched(agreement::as<REAL>(x.q).data(), agreement::as<REAL>(x.q_dot).data(), agreement::as<REAL>(x.p).data(), agreement::as<REAL>(x.beta_hat).data(), &prm, u0, U1, b0, B1); agreement::Outputs o; agreement::append_c(o, u0, M, 1); agreement::append_c(o, U1, M, N); agreement::append_c(o, b0, K, 1); agreement::append_c(o, B1, K, N); return o; }}, \
    {"step_standard", [](const agreement::Point& x) { const auto prm = S##_default_params(); REAL r[M]; S##_step_standard(agreement::as<REAL>(x.q).data(), agreement::as<REAL>(x.q_dot).data(), &prm, r); agreement::Outputs o; agreement::append_c(o, r, M, 1); return o; }}, \
    {"step_paper", [](const agreement::Point& x) { const auto prm = S##_default_params(); REAL u[M], b[K + 1], U1[M * N], B1[K * N + 1]; S##_step_paper(agreement::as<REAL>(x.q).data(), agreement::as<REAL>(x.q_dot).data(), agreement::as<REAL>(x.q_ddot).data(), agreement::as<REAL>(x.beta_hat).data(), &prm, u, b, U1, B1); agreement::Outputs o; agreement::append_c(o, u, M, 1); agreement::append_c(o, b, K, 1); agreement::append_c(o, U1, M, N); agreement::append_c(o, B1, K, N); return o; }}, \
    {"step_matched", [](const agreement::Point& x) { const auto prm = S##_default_params(); REAL u[M], b[K + 1], U1[M * N], B1[K * N + 1]; S##_step_matched(agreement::as<REAL>(x.q).data(), agreement::as<REAL>(x.q_dot).data(), agreement::as<REAL>(x.q_ddot).data(), agreement::as<REAL>(x.beta_hat).data(), &prm, u, b, U1, B1); agreement::Outputs o; agreement::append_c(o, u, M, 1); agreement::append_c(o, b, K, 1); agreement::append_c(o, U1, M, N); agreement::append_c(o, B1, K, N); return o; }}, \
    {"energy", [](const agreement::Point& x) { const auto prm = S##_default_params(); REAL H, y[M], g[N], w[N]; S##_energy(agreement::as<REAL>(x.q).data(), agreement::as<REAL>(x.p).data(), &prm, &H, y, g, w); agreement::Outputs o; o.push_back(H); agreement::append_c(o, y, M, 1); agreement::append_c(o, g, N, 1); agreement::append_c(o, w, N, 1); return o; }}, \
    {"dHd_star_dt_paper", [](const agreement::Point& x) { const auto prm = S##_default_params(); return agreement::Outputs{S##_dHd_star_dt_paper(agreement::as<REAL>(x.q).data(), agreement::as<REAL>(x.q_dot).data(), agreement::as<REAL>(x.q_ddot).data(), agreement::as<REAL>(x.p).data(), agreement::as<REAL>(x.beta_hat).data(), &prm)}; }}, \
    {"dHd_star_dt_matched", [](const agreement::Point& x) { const auto prm = S##_default_params(); return agreement::Outputs{S##_dHd_star_dt_matched(agreement::as<REAL>(x.q).data(), agreement::as<REAL>(x.q_dot).data(), agreement::as<REAL>(x.q_ddot).data(), agreement::as<REAL>(x.p).data(), agreement::as<REAL>(x.beta).data(), &prm)}; }}, \
    {"dHd_dt_standard", [](const agreement::Point& x) { const auto prm = S##_default_params(); return agreement::Outputs{S##_dHd_dt_standard(agreement::as<REAL>(x.q).data(), agreement::as<REAL>(x.q_dot).data(), agreement::as<REAL>(x.q_ddot).data(), agreement::as<REAL>(x.p).data(), agreement::as<REAL>(x.beta).data(), &prm)}; }}, \
    {"dynamics", [](const agreement::Point& x) { const auto prm = S##_default_params(); REAL mass[N * N], f[N], G[N * M]; S##_plant_dynamics(agreement::as<REAL>(x.q).data(), agreement::as<REAL>(x.q_dot).data(), agreement::as<REAL>(x.beta).data(), &prm, mass, f, G); agreement::Outputs o; agreement::append_c(o, mass, N, N); agreement::append_c(o, f, N, 1); agreement::append_c(o, G, N, M); return o; }}, \
    {"momentum_rate", [](const agreement::Point& x) { const auto prm = S##_default_params(); REAL r[N]; S##_momentum_rate(agreement::as<REAL>(x.q).data(), agreement::as<REAL>(x.q_dot).data(), agreement::as<REAL>(x.q_ddot).data(), &prm, r); agreement::Outputs o; agreement::append_c(o, r, N, 1); return o; }}, \
  }
/// The C target in double precision.
#define AGREEMENT_C_IMPLS(S, N, M, K) AGREEMENT_C_IMPLS_T(S, N, M, K, double)

