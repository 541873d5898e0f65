#include "closed_loop.hpp"

#include <fmt/format.h>

#include <cmath>
#include <utility>

namespace idapbc::runtime {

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
      solver_(system.n) {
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
  check_finite(t, x);
  const int n = system_.n;
  const double* prm = setup_.prm.data();
  LoopEvaluation& e = evaluation_;
  system_.momentum(x, x + n, prm, e.p.data());
  load_plant(x);
  if (controller_ == Controller::Adaptive) {
    system_.adaptive(setup_.law, x, x + n, e.p.data(), x + 2 * n, prm, u0_.data(), U1_.data(),
                     b0_.data(), B1_.data());
    loop_matrix_ = mass_;
    // lazyProduct: these are a few flops on matrices of size 1-4, where Eigen's
    // blocked GEMM/GEMV dispatch costs more than the arithmetic.
    loop_matrix_.noalias() -= G_.lazyProduct(U1_);
    rhs_ = f_;
    rhs_.noalias() += G_.lazyProduct(u0_);
    solve_acceleration(t, x, "loop matrix M + A - G U1");
    e.action.u = u0_;
    e.action.u.noalias() += U1_.lazyProduct(e.q_ddot);
    e.action.beta_hat_dot = b0_;
    e.action.beta_hat_dot.noalias() += B1_.lazyProduct(e.q_ddot);
  } else {
    system_.standard(x, e.p.data(), prm, u_es_.data(), u_di_.data());
    e.action.u = u_es_ + u_di_;
    e.action.beta_hat_dot.setZero();
    loop_matrix_ = mass_;
    rhs_ = f_;
    rhs_.noalias() += G_.lazyProduct(e.action.u);
    solve_acceleration(t, x, "mass matrix M + A");
  }
  if (!e.action.u.allFinite() || !e.action.beta_hat_dot.allFinite())
    throw SimulationFailure(fmt::format("the control is not finite at t = {:.6g}; state: {}", t,
                                        describe_state(x)));
  return e;
}

const LoopEvaluation& ClosedLoop::evaluate_held(double t, const double* x,
                                                const ControlAction& held) {
  check_finite(t, x);
  LoopEvaluation& e = evaluation_;
  system_.momentum(x, x + system_.n, setup_.prm.data(), e.p.data());
  load_plant(x);
  e.action.u = held.u;
  e.action.beta_hat_dot = held.beta_hat_dot;
  loop_matrix_ = mass_;
  rhs_ = f_;
  rhs_.noalias() += G_.lazyProduct(e.action.u);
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
  if (!evaluation_.q_ddot.allFinite())
    throw SimulationFailure(fmt::format("the acceleration is not finite at t = {:.6g}; state: {}",
                                        t, describe_state(x)));
}

void ClosedLoop::check_finite(double t, const double* x) const {
  for (int i = 0; i < state_size(); ++i)
    if (!std::isfinite(x[i]))
      throw SimulationFailure(
          fmt::format("the state is not finite at t = {:.6g}; state: {}", t, describe_state(x)));
}

}  // namespace idapbc::runtime
