// Integrating a closed loop (dopri5, rosenbrock4 or CVODE BDF, each with dense
// output, steppers.hpp) and sampling it on a uniform grid, continuously
// controlled or with a sampled-data controller.
#pragma once

#include <cstddef>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

#include "closed_loop.hpp"
#include "steppers.hpp"
#include "trajectory.hpp"

namespace idapbc::runtime {

/// The method used unless one is chosen (docs/codegen.md, "Integrators").
inline constexpr Integrator kDefaultIntegrator = Integrator::Dopri5;

/// How a run is integrated and sampled.
struct IntegrationOptions {
  double rtol = 1e-9;   ///< relative error tolerance of the stepper
  double atol = 1e-12;  ///< absolute error tolerance
  double dt = 0.01;     ///< step of the output grid [s]
  double rate_hz = 0;   ///< > 0: controller sampled at this rate and held in between
  /// The method (--integrator); the default, dopri5, measured fastest at
  /// rtol 1e-9 on the paper's cases (docs/codegen.md, "Integrators").
  Integrator method = kDefaultIntegrator;
};

/// Throws UserError unless rtol, atol and dt are positive and
/// rate_hz is not negative.
void validate_integration_options(const IntegrationOptions& options);

/// The output grid 0, dt, 2 dt, ..., ending exactly at t_end (which is added
/// when it is not a multiple of dt), computed on demand: a long horizon needs
/// no array of its instants.
class OutputGrid {
 public:
  OutputGrid(double t_end, double dt);

  std::size_t size() const { return size_; }
  double operator[](std::size_t i) const {
    return i + 1 == size_ ? t_end_ : static_cast<double>(i) * dt_;
  }
  double back() const { return t_end_; }

  /// A bidirectional iterator over the instants, for odeint's integrate_times.
  class iterator {
   public:
    using iterator_category = std::bidirectional_iterator_tag;
    using value_type = double;
    using difference_type = std::ptrdiff_t;
    using pointer = const double*;
    using reference = double;

    iterator() = default;
    iterator(const OutputGrid* grid, std::size_t i) : grid_(grid), i_(i) {}
    double operator*() const { return (*grid_)[i_]; }
    iterator& operator++() { ++i_; return *this; }
    iterator operator++(int) { iterator old = *this; ++i_; return old; }
    iterator& operator--() { --i_; return *this; }
    iterator operator--(int) { iterator old = *this; --i_; return old; }
    bool operator==(const iterator& other) const { return i_ == other.i_; }
    bool operator!=(const iterator& other) const { return i_ != other.i_; }

   private:
    const OutputGrid* grid_ = nullptr;
    std::size_t i_ = 0;
  };
  iterator begin() const { return {this, 0}; }
  iterator end() const { return {this, size_}; }

 private:
  double t_end_, dt_;
  std::size_t size_;
};

/// The options a run of `setup` is integrated with: the command's, with the
/// setup's sample rate (a scenario's `rate`, --set rate) when the command
/// gives none (--rate wins).
IntegrationOptions run_integration(const IntegrationOptions& command, const RunSetup& setup);

/// The instants of OutputGrid(t_end, dt) as a vector.
std::vector<double> output_grid(double t_end, double dt);

/// A closed loop integrated from its initial state over [0, t_end].
struct Integration {
  explicit Integration(RowLayout layout) : trajectory(layout) {}

  Trajectory trajectory;    ///< the rows, when kept in memory (empty when streamed to a sink)
  std::size_t rows = 0;     ///< rows on the output grid, up to a failure
  bool failed = false;      ///< the run stopped before t_end
  std::string failure;      ///< why, with the time and the state
  double wall_seconds = 0;  ///< wall time of the integration (rows included)
  Integrator method = kDefaultIntegrator;  ///< the method used
  std::size_t steps = 0;                   ///< steps the method took
  std::size_t rhs_evaluations = 0;         ///< right-hand sides for the method (not the rows)
  std::size_t jacobian_evaluations = 0;    ///< Jacobians (0 for dopri5)
  bool analytic_jacobian = false;  ///< the generated Jacobian (else finite differences)
};

/// Told the simulated time now and then (at least once per output row and
/// per controller sample), e.g. to show progress.
using ProgressCallback = std::function<void(double t)>;

/// Integrates `loop` with options.method (dense output, tolerances atol and
/// rtol) and records a row at every grid time (dense-output interpolation).
/// Continuous control evaluates the controller at every right-hand-side call;
/// the stiff methods use the loop's Jacobian (loop_jacobian.hpp).
/// With rate_hz > 0 the controller (u and beta_hat_dot, the loop solved at the
/// sample instant) is evaluated at t = 0, 1/rate, 2/rate, ... and held while
/// the plant is integrated between samples, restarting the stepper at each.
/// With the setup's hardware settings (hardware_options.hpp) the samples are
/// the firmware's (firmware.hpp): measured and estimated state, no loop solved,
/// delay, saturation and rate limit; rows then carry the firmware columns.
/// The rate is run_integration's; invalid settings throw UserError.
/// A non-finite state, q leaving the domain box (checked on the grid), a bad
/// loop matrix or an integrator error stop the run: the result is marked failed
/// and keeps the rows recorded before.
Integration integrate(ClosedLoop& loop, const IntegrationOptions& options);

/// The same, each row handed to `sink` as it is computed instead of kept:
/// memory stays constant however long the run. A sink that throws (e.g. a
/// full disk) ends the integration with that exception.
Integration integrate(ClosedLoop& loop, const IntegrationOptions& options, RowSink& sink,
                      const ProgressCallback& progress = {});

}  // namespace idapbc::runtime
