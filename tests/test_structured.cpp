// The structured derivation (M^-1 and M_d^-1 as symbols, model/inverse_symbols.hpp)
// against two independent references:
//  - on every shipped two-coordinate system, the symbolic derivation's closed
//    forms: both must pass every check and give the same laws at random points;
//  - on three-coordinate systems, where no closed form is affordable, the
//    control laws recomputed from their definitions with numeric linear
//    algebra and central differences of H and H_d (no chain rule involved).
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "check/report_format.hpp"
#include "check/verification.hpp"
#include "spec/spec_loader.hpp"

using namespace idapbc;
using GiNaC::ex;
using GiNaC::matrix;

namespace {

std::string shipped(const std::string& name) {
  return std::string(IDAPBC_SOURCE_DIR) + "/systems/" + name + ".toml";
}

/// A seeded point of the domain: q in its box, p, q_dot, q_ddot and the
/// estimates in [-1, 1], nominal parameters; completed with the inverses.
GiNaC::exmap random_point(const SymbolicModel& s, std::mt19937_64& rng) {
  GiNaC::exmap x = s.nominal();
  std::uniform_real_distribution<double> unit(-1, 1);
  for (std::size_t i = 0; i < s.n; ++i) {
    const auto& c = s.spec->coordinates[i];
    x[s.q[i]] = std::uniform_real_distribution<double>(c.lo, c.hi)(rng);
    x[s.p[i]] = unit(rng);
    x[s.q_dot[i]] = unit(rng);
    x[s.q_ddot[i]] = unit(rng);
  }
  for (std::size_t i = 0; i < s.k; ++i) {
    x[s.beta_hat[i]] = unit(rng);
    x[s.beta[i]] = unit(rng);
  }
  REQUIRE(s.complete(x));
  return x;
}

double relative_gap(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).norm() / std::max(1.0, b.norm());
}

}  // namespace

TEST_CASE("structured and symbolic derivations agree on every two-coordinate system") {
  for (const char* name : {"ball_and_beam", "cart_pole", "inertia_wheel_pendulum"}) {
    INFO(name);
    const Spec spec = load_spec(shipped(name));
    CheckOptions symbolic, structured;
    symbolic.derivation = Derivation::Symbolic;
    structured.derivation = Derivation::Structured;
    const Verification a = verify(spec, symbolic);
    const Verification b = verify(spec, structured);
    INFO(format_report_text(b.report));
    REQUIRE(a.report.passed());
    REQUIRE(b.report.passed());
    REQUIRE(b.model.structured);
    // Symbols stand for every inverse that depends on q (the wheel pendulum's
    // constant M and M_d keep their closed forms).
    CHECK(b.model.inverses.empty() == (std::string(name) == "inertia_wheel_pendulum"));
    // The same checks, in the same order, with the same verdicts.
    REQUIRE(a.report.results.size() == b.report.results.size());
    for (std::size_t i = 0; i < a.report.results.size(); ++i) {
      CHECK(a.report.results[i].id == b.report.results[i].id);
      CHECK(a.report.results[i].status == b.report.results[i].status);
    }
    std::mt19937_64 rng(7);
    for (int trial = 0; trial < 20; ++trial) {
      const GiNaC::exmap x = random_point(b.model, rng);
      GiNaC::exmap xa = x;  // each model has its own gamma symbols
      for (const auto& [symbol, value] : a.model.nominal()) xa.insert({symbol, value});
      const auto both = [&](const matrix& ma, const matrix& mb) {
        CHECK(relative_gap(to_eigen(mb, x), to_eigen(ma, xa)) < 1e-10);
      };
      both(a.design.u_es, b.design.u_es);
      both(a.design.u_di, b.design.u_di);
      both(a.design.u0, b.design.u0);
      both(a.design.U1, b.design.U1);
      both(a.design.paper.beta_hat_dot, b.design.paper.beta_hat_dot);
      both(a.design.matched.beta_hat_dot, b.design.matched.beta_hat_dot);
      both(a.design.grad_q_Hd, b.design.grad_q_Hd);
      both(a.model.J2, b.model.J2);  // n = 2: the solution is unique
    }
  }
}

namespace {

/// u_es from its definition, numerically: grad_q H and grad_q H_d by
/// central differences of H(q, p) = 1/2 p^T M(q)^-1 p + V(q) (and H_d),
/// with M^-1 and M_d^-1 from Eigen, at 30 digits in the function values.
Eigen::VectorXd reference_u_es(const SymbolicModel& s, const GiNaC::exmap& x) {
  const long saved = GiNaC::Digits;
  GiNaC::Digits = 30;
  const auto energy = [&](const matrix& inertia, const ex& potential, const GiNaC::exmap& at) {
    const Eigen::MatrixXd Mi = to_eigen(inertia, at);
    Eigen::VectorXd p(s.n);
    for (std::size_t i = 0; i < s.n; ++i) p[i] = to_double(s.p[i], at);
    return 0.5 * p.dot(Mi.ldlt().solve(p)) + to_double(potential, at);
  };
  const auto gradient = [&](const matrix& inertia, const ex& potential) {
    Eigen::VectorXd g(s.n);
    const double h = 1e-6;
    for (std::size_t i = 0; i < s.n; ++i) {
      GiNaC::exmap plus = x, minus = x;
      const double qi = to_double(s.q[i], x);
      plus[s.q[i]] = qi + h;
      minus[s.q[i]] = qi - h;
      // Fourth-order central difference: error ~ h^4 times the 5th derivative.
      GiNaC::exmap plus2 = x, minus2 = x;
      plus2[s.q[i]] = qi + 2 * h;
      minus2[s.q[i]] = qi - 2 * h;
      g[i] = (8 * (energy(inertia, potential, plus) - energy(inertia, potential, minus)) -
              (energy(inertia, potential, plus2) - energy(inertia, potential, minus2))) /
             (12 * h);
    }
    return g;
  };
  const Eigen::VectorXd grad_H = gradient(s.M, s.V), grad_Hd = gradient(s.M_d, s.V_d);
  GiNaC::Digits = saved;
  const Eigen::MatrixXd M = to_eigen(s.M, x), Md = to_eigen(s.M_d, x), G = to_eigen(s.G, x);
  Eigen::VectorXd p(s.n);
  for (std::size_t i = 0; i < s.n; ++i) p[i] = to_double(s.p[i], x);
  const Eigen::VectorXd z = Md.ldlt().solve(p);
  const Eigen::MatrixXd J2 = to_eigen(s.J2, x);  // verified by the kinetic PDE check
  const Eigen::VectorXd shaped = grad_H - Md * M.ldlt().solve(grad_Hd) + J2 * z;
  return (G.transpose() * G).ldlt().solve(G.transpose() * shaped);
}

}  // namespace

TEST_CASE("structured laws equal their definitions evaluated numerically (n = 3)") {
  for (const std::string& path :
       {shipped("pvtol"), std::string(IDAPBC_SOURCE_DIR) + "/bench/specs/nlink3.toml"}) {
    INFO(path);
    // The model points into the spec: keep it alive (a temporary here was a
    // use after free, a bus error in SymbolicModel::nominal()).
    const Spec spec = load_spec(path);
    const Verification v = verify(spec);
    INFO(format_report_text(v.report));
    REQUIRE(v.report.passed());
    REQUIRE(v.model.structured);
    std::mt19937_64 rng(11);
    for (int trial = 0; trial < 10; ++trial) {
      const GiNaC::exmap x = random_point(v.model, rng);
      const Eigen::VectorXd want = reference_u_es(v.model, x);
      const Eigen::MatrixXd got = to_eigen(v.design.u_es, x);
      CHECK(relative_gap(got, want) < 1e-7);
      // u_di = -Kv G^T M_d^-1 p, and p = M q_dot for the momentum.
      const Eigen::MatrixXd Md = to_eigen(v.model.M_d, x);
      Eigen::VectorXd p(v.model.n);
      for (std::size_t i = 0; i < v.model.n; ++i) p[i] = to_double(v.model.p[i], x);
      const Eigen::MatrixXd u_di =
          -to_eigen(v.model.Kv, x) * to_eigen(v.model.G, x).transpose() * Md.ldlt().solve(p);
      CHECK(relative_gap(to_eigen(v.design.u_di, x), u_di) < 1e-12);
    }
  }
}

namespace {

/// bench/specs/nlink3.toml with `from` (which must occur) replaced by `to`.
Spec nlink3_with(const std::string& from, const std::string& to, const std::string& name) {
  std::ifstream in(std::string(IDAPBC_SOURCE_DIR) + "/bench/specs/nlink3.toml");
  std::ostringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  text.replace(at, from.size(), to);
  return load_spec_text(text, name);
}

}  // namespace

TEST_CASE("a wrong M_d fails the structured kinetic check with its residual") {
  // nlink3 with one entry of M_d changed: M_d != M, and J2 cannot absorb it.
  const Spec spec = nlink3_with("[design]\nM_d = [[\"(m1 + m2 + m3)*l1^2\"",
                                "[design]\nM_d = [[\"(m1 + m2 + m3)*l1^2*(2 + cos(th2))\"",
                                "wrong_md.toml");
  const Verification v = verify(spec);
  REQUIRE(v.model.structured);
  CHECK_FALSE(v.report.passed());
  const std::string report = format_report_text(v.report);
  CHECK_THAT(report, Catch::Contains("FAIL") && Catch::Contains("kinetic"));
}

TEST_CASE("a wrong V_d fails the structured potential check") {
  const Spec spec = nlink3_with("kp/2*((th2 - th1)^2", "kp/2*((th2 - 2*th1)^2", "wrong_vd.toml");
  const Verification v = verify(spec);
  CHECK_FALSE(v.report.passed());
  const std::string report = format_report_text(v.report);
  CHECK_THAT(report, Catch::Contains("FAIL  potential matching PDE"));
}
