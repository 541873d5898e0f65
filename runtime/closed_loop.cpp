#include "closed_loop.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace idapbc::runtime {

namespace {

// sum_l a[l * a_stride] b[l * b_stride], l = 0 .. size - 1, in index order.
inline double dot(const double* a, int a_stride, const double* b, int b_stride, int size) {
  if (size == 0) return 0;
  double sum = a[0] * b[0];
  for (int l = 1; l < size; ++l) sum += a[l * a_stride] * b[l * b_stride];
  return sum;
}

bool all_finite(const Eigen::VectorXd& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

}  // namespace

ClosedLoop::ClosedLoop(const idapbc_system& system, RunSetup setup, Controller controller)
    : system_(system),
      setup_(std::move(setup)),
      controller_(controller),
      mass_(system.n, system.n),
      G_(system.n, system.m),
      U1_(system.m, system.n),
      B1_(system.k, system.n),
      loop_matrix_(system.n, system.n),
      f_(system.n),
      u0_(system.m),
      b0_(system.k),
      rhs_(system.n),
      u_es_(system.m),
      u_di_(system.m),
      solver_(system.n),
      last_x_(static_cast<std::size_t>(state_size())) {
  evaluation_.p.resize(system.n);
  evaluation_.q_ddot.resize(system.n);
  evaluation_.action.u.resize(system.m);
  evaluation_.action.beta_hat_dot.resize(system.k);
}

std::vector<double> ClosedLoop::initial_state() const {
  std::vector<double> x = setup_.q0;
  x.insert(x.end(), setup_.q_dot0.begin(), setup_.q_dot0.end());
  x.insert(x.end(), setup_.beta_hat0.begin(), setup_.beta_hat0.end());
  return x;
}

const LoopEvaluation& ClosedLoop::evaluate(double t, const double* x) {
  // The same instant again (a stiff method's Jacobian right after the
  // right-hand side at a step's start): the last evaluation holds.
  const int size = state_size();
  if (last_valid_ && t == last_t_ && std::equal(x, x + size, last_x_.begin()))
    return evaluation_;
  last_valid_ = false;
  check_finite(t, x);
  const int n = system_.n;
  const double* prm = setup_.prm.data();
  LoopEvaluation& e = evaluation_;
  system_.momentum(x, x + n, prm, e.p.data());
  load_plant(x);
  if (controller_ == Controller::Adaptive) {
    system_.adaptive(setup_.law, x, x + n, e.p.data(), x + 2 * n, prm, u0_.data(), U1_.data(),
                     b0_.data(), B1_.data());
    // Plain loops over the raw arrays, summing in index order as Eigen's lazy
    // products do: on matrices of size 1-4 Eigen's dynamic-size expressions
    // cost about 500 instructions per evaluation in dispatch alone (callgrind),
    // and this runs at every right-hand side.
    const int m = system_.m;
    const double *M = mass_.data(), *G = G_.data(), *U1 = U1_.data(), *f = f_.data();
    double *L = loop_matrix_.data(), *r = rhs_.data();
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) L[i + j * n] = M[i + j * n] - dot(G + i, n, U1 + j * m, 1, m);
    for (int i = 0; i < n; ++i) r[i] = f[i] + dot(G + i, n, u0_.data(), 1, m);
    solve_acceleration(t, x, "loop matrix M + A - G U1");
    const double* q_ddot = e.q_ddot.data();
    for (int j = 0; j < m; ++j) e.action.u[j] = u0_[j] + dot(U1 + j, m, q_ddot, 1, n);
    for (int i = 0; i < system_.k; ++i)
      e.action.beta_hat_dot[i] = b0_[i] + dot(B1_.data() + i, system_.k, q_ddot, 1, n);
  } else {
    system_.standard(x, e.p.data(), prm, u_es_.data(), u_di_.data());
    for (int j = 0; j < system_.m; ++j) e.action.u[j] = u_es_[j] + u_di_[j];
    for (int i = 0; i < system_.k; ++i) e.action.beta_hat_dot[i] = 0;
    load_held_plant(e.action.u.data());
    solve_acceleration(t, x, "mass matrix M + A");
  }
  if (!all_finite(e.action.u) || !all_finite(e.action.beta_hat_dot))
    throw SimulationFailure(fmt::format("the control is not finite at t = {:.6g}; state: {}", t,
                                        describe_state(x)));
  std::copy(x, x + size, last_x_.begin());
  last_t_ = t;
  last_valid_ = true;
  return e;
}

const LoopEvaluation& ClosedLoop::evaluate_held(double t, const double* x,
                                                const ControlAction& held) {
  last_valid_ = false;
  check_finite(t, x);
  LoopEvaluation& e = evaluation_;
  system_.momentum(x, x + system_.n, setup_.prm.data(), e.p.data());
  load_plant(x);
  e.action.u = held.u;
  e.action.beta_hat_dot = held.beta_hat_dot;
  load_held_plant(e.action.u.data());
  solve_acceleration(t, x, "mass matrix M + A");
  return e;
}

void ClosedLoop::state_derivative(const double* x, double* dxdt) const {
  const int n = system_.n;
  for (int i = 0; i < n; ++i) {
    dxdt[i] = x[n + i];
    dxdt[n + i] = evaluation_.q_ddot[i];
  }
  for (int i = 0; i < system_.k; ++i) dxdt[2 * n + i] = evaluation_.action.beta_hat_dot[i];
}

std::string ClosedLoop::describe_state(const double* x) const {
  const int n = system_.n;
  std::string text;
  auto add = [&text](const std::string& name, double value) {
    if (!text.empty()) text += ", ";
    text += fmt::format("{} = {:.6g}", name, value);
  };
  for (int i = 0; i < n; ++i) add(system_.coordinates[i].name, x[i]);
  for (int i = 0; i < n; ++i) add(fmt::format("{}_dot", system_.coordinates[i].name), x[n + i]);
  for (int i = 0; i < system_.k; ++i)
    add(fmt::format("{}_hat", system_.uncertain[i].name), x[2 * n + i]);
  return text;
}

void ClosedLoop::load_held_plant(const double* u) {
  // loop matrix = M + A, right-hand side f + G u.
  const int n = system_.n, m = system_.m;
  const double *M = mass_.data(), *G = G_.data(), *f = f_.data();
  double *L = loop_matrix_.data(), *r = rhs_.data();
  for (int i = 0; i < n * n; ++i) L[i] = M[i];
  for (int i = 0; i < n; ++i) r[i] = f[i] + dot(G + i, n, u, 1, m);
}

void ClosedLoop::load_plant(const double* x) {
  system_.plant(x, x + system_.n, setup_.beta_true.data(), setup_.prm.data(), mass_.data(),
                f_.data(), G_.data());
}

void ClosedLoop::solve_acceleration(double t, const double* x, const char* matrix_name) {
  const double rcond = solver_.factorize(loop_matrix_);
  // Written so that a NaN condition number fails too.
  if (!(rcond >= kMinReciprocalCondition))
    throw SimulationFailure(fmt::format(
        "the {} is {} at t = {:.6g} (reciprocal condition number {:.3g} < {:g}); state: {}",
        matrix_name, rcond > 0 ? "ill-conditioned" : "singular", t, rcond,
        kMinReciprocalCondition, describe_state(x)));
  solver_.solve(rhs_, evaluation_.q_ddot);
  if (!all_finite(evaluation_.q_ddot))
    throw SimulationFailure(fmt::format("the acceleration is not finite at t = {:.6g}; state: {}",
                                        t, describe_state(x)));
}

void ClosedLoop::check_finite(double t, const double* x) const {
  const int size = state_size();
  bool finite = true;
  for (int i = 0; i < size; ++i) finite &= std::isfinite(x[i]);
  if (!finite)
    for (int i = 0; i < size; ++i)
      if (!std::isfinite(x[i]))
        throw SimulationFailure(fmt::format("the state is not finite at t = {:.6g}; state: {}", t,
                                            describe_state(x)));
}

}  // namespace idapbc::runtime
