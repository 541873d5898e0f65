#include "firmware.hpp"

#include <fmt/format.h>

#include <cmath>

namespace idapbc::runtime {

namespace {

std::vector<double> or_empty(const std::optional<std::vector<double>>& v) {
  return v ? *v : std::vector<double>{};
}

}  // namespace

Firmware::Firmware(const ClosedLoop& loop, double rate_hz)
    : loop_(loop),
      system_(loop.system()),
      noise_(or_empty(loop.setup().hardware.noise)),
      estimator_(1 / rate_hz,
                 low_pass_alpha(loop.setup().hardware.filter_cutoff_hz.value_or(0), 1 / rate_hz),
                 loop.setup().q_dot0),
      actuator_(loop.system().m, 1 / rate_hz, loop.setup().hardware.delay_samples.value_or(0),
                or_empty(loop.setup().hardware.u_max), or_empty(loop.setup().hardware.du_max)),
      p_(loop.system().n),
      u0_(loop.system().m),
      b0_(loop.system().k),
      u_es_(loop.system().m),
      u_di_(loop.system().m),
      U1_(loop.system().m, loop.system().n),
      B1_(loop.system().k, loop.system().n) {
  const HardwareOptions& h = loop.setup().hardware;
  for (int i = 0; i < system_.n; ++i) resolution_.push_back(h.resolution(i));
  if (h.noise) rng_.emplace(h.seed());
  last_.q_measured.resize(system_.n);
  last_.command.resize(system_.m);
  action_.u.resize(system_.m);
  action_.beta_hat_dot.setZero(system_.k);
}

const ControlAction& Firmware::sample(double t, const double* x) {
  const int n = system_.n, m = system_.m, k = system_.k;
  const RunSetup& setup = loop_.setup();
  const double* prm = setup.prm.data();
  // Noise enters before the encoder, as on an analog signal before its converter.
  for (int i = 0; i < n; ++i) {
    const double noisy = rng_ ? x[i] + rng_->next(noise_[i]) : x[i];
    last_.q_measured[i] = quantize(noisy, resolution_[i]);
  }
  estimator_.update(last_.q_measured.data());
  last_.q_dot = estimator_.q_dot();
  last_.q_ddot = estimator_.q_ddot();
  const double* q = last_.q_measured.data();
  const double* q_dot = last_.q_dot.data();
  const double* q_ddot = last_.q_ddot.data();
  system_.momentum(q, q_dot, prm, p_.data());

  if (loop_.controller() == Controller::Adaptive) {
    system_.adaptive(setup.law, q, q_dot, p_.data(), x + 2 * n, prm, u0_.data(), U1_.data(),
                     b0_.data(), B1_.data());
    for (int j = 0; j < m; ++j) {
      double u = u0_[j];
      for (int i = 0; i < n; ++i) u += U1_(j, i) * q_ddot[i];
      last_.command[j] = u;
    }
    for (int r = 0; r < k; ++r) {
      double rate = b0_[r];
      for (int i = 0; i < n; ++i) rate += B1_(r, i) * q_ddot[i];
      action_.beta_hat_dot[r] = rate;
    }
  } else {
    system_.standard(q, p_.data(), prm, u_es_.data(), u_di_.data());
    for (int j = 0; j < m; ++j) last_.command[j] = u_es_[j] + u_di_[j];
  }
  bool finite = action_.beta_hat_dot.allFinite();
  for (double u : last_.command) finite = finite && std::isfinite(u);
  if (!finite)
    throw SimulationFailure(fmt::format(
        "the firmware's control is not finite at t = {:.6g}; state: {}", t, loop_.describe_state(x)));
  const std::vector<double>& applied = actuator_.step(last_.command);
  for (int j = 0; j < m; ++j) action_.u[j] = applied[j];
  return action_;
}

}  // namespace idapbc::runtime
