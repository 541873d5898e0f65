#include "signals.hpp"

#include "firmware.hpp"

namespace idapbc::runtime {

RowWriter::RowWriter(const ClosedLoop& loop)
    : loop_(loop),
      layout_(loop.layout()),
      y_d_(loop.system().m),
      grad_q_Hd_(loop.system().n),
      Md_inv_p_(loop.system().n),
      p_dot_(loop.system().n) {}

void RowWriter::write(double t, const double* x, const LoopEvaluation& e, double* row,
                      const FirmwareSample* firmware) {
  const idapbc_system& sys = loop_.system();
  const RunSetup& setup = loop_.setup();
  const int n = sys.n;
  const double* q = x;
  const double* q_dot = x + n;
  const double* beta_hat = x + 2 * n;
  const double* beta = setup.beta_true.data();
  const double* prm = setup.prm.data();

  double H_d = 0;
  sys.energy(q, e.p.data(), prm, &H_d, y_d_.data(), grad_q_Hd_.data(), Md_inv_p_.data());
  sys.momentum_rate(q, q_dot, e.q_ddot.data(), prm, p_dot_.data());

  double parameter_energy = 0, parameter_rate = 0;
  for (int i = 0; i < sys.k; ++i) {
    const double gamma = setup.prm[gamma_index(sys, i)];
    const double beta_tilde = beta[i] - beta_hat[i];
    parameter_energy += 0.5 * beta_tilde * beta_tilde / gamma;
    parameter_rate -= beta_tilde * e.action.beta_hat_dot[i] / gamma;
  }
  double dHd_dt = 0;
  for (int i = 0; i < n; ++i) dHd_dt += grad_q_Hd_[i] * q_dot[i] + Md_inv_p_[i] * p_dot_[i];

  row[layout_.t()] = t;
  for (int i = 0; i < n; ++i) {
    row[layout_.q(i)] = q[i];
    row[layout_.q_dot(i)] = q_dot[i];
    row[layout_.p(i)] = e.p[i];
  }
  for (int j = 0; j < sys.m; ++j) {
    row[layout_.u(j)] = e.action.u[j];
    row[layout_.y_d(j)] = y_d_[j];
  }
  for (int i = 0; i < sys.k; ++i) row[layout_.beta_hat(i)] = beta_hat[i];
  row[layout_.H_d()] = H_d;
  row[layout_.H_d_star()] = H_d + parameter_energy;
  row[layout_.dHd_star_dt_measured()] = dHd_dt + parameter_rate;
  row[layout_.dHd_star_dt_predicted()] =
      loop_.controller() == Controller::Adaptive
          ? sys.dHd_star_dt(setup.law, q, q_dot, e.q_ddot.data(), e.p.data(), beta_hat, beta, prm)
          : sys.dHd_dt(q, q_dot, e.q_ddot.data(), e.p.data(), beta, prm);
  if (layout_.firmware() && firmware) {
    for (int i = 0; i < n; ++i) {
      row[layout_.q_meas(i)] = firmware->q_measured[i];
      row[layout_.q_dot_est(i)] = firmware->q_dot[i];
      row[layout_.q_ddot_est(i)] = firmware->q_ddot[i];
      row[layout_.q_ddot(i)] = e.q_ddot[i];
    }
    for (int j = 0; j < sys.m; ++j) row[layout_.u_cmd(j)] = firmware->command[j];
  }
}

}  // namespace idapbc::runtime
