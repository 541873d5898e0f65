// Integrating a closed loop with Boost.Odeint (dopri5 with dense output) and
// sampling it on a uniform grid, continuously controlled or with a
// sampled-data controller.
#pragma once

#include <string>
#include <vector>

#include "closed_loop.hpp"
#include "trajectory.hpp"

namespace idapbc::runtime {

/// How a run is integrated and sampled.
struct IntegrationOptions {
  double rtol = 1e-9;   ///< relative error tolerance of the dopri5 stepper
  double atol = 1e-12;  ///< absolute error tolerance
  double dt = 0.01;     ///< step of the output grid [s]
  double rate_hz = 0;   ///< > 0: controller sampled at this rate and held in between
};

/// Throws std::invalid_argument unless rtol, atol and dt are positive and
/// rate_hz is not negative.
void validate_integration_options(const IntegrationOptions& options);

/// The output grid 0, dt, 2 dt, ..., ending exactly at t_end (which is added
/// when it is not a multiple of dt).
std::vector<double> output_grid(double t_end, double dt);

/// A closed loop integrated from its initial state over [0, t_end].
struct Integration {
  explicit Integration(RowLayout layout) : trajectory(layout) {}

  Trajectory trajectory;    ///< rows on the output grid, up to a failure
  bool failed = false;      ///< the run stopped before t_end
  std::string failure;      ///< why, with the time and the state
  double wall_seconds = 0;  ///< wall time of the integration (rows included)
};

/// Integrates `loop` with make_dense_output(atol, rtol, runge_kutta_dopri5)
/// and records a row at every grid time (dense-output interpolation).
/// Continuous control evaluates the controller at every right-hand-side call.
/// With rate_hz > 0 the controller (u and beta_hat_dot, the loop solved at the
/// sample instant) is evaluated at t = 0, 1/rate, 2/rate, ... and held while
/// the plant is integrated between samples, restarting the stepper at each.
/// A non-finite state, q leaving the domain box (checked on the grid), a bad
/// loop matrix or an integrator error stop the run: the result is marked failed
/// and keeps the rows recorded before.
Integration integrate(ClosedLoop& loop, const IntegrationOptions& options);

}  // namespace idapbc::runtime
