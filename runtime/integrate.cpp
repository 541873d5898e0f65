#include "integrate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <utility>

#include "firmware.hpp"
#include "loop_jacobian.hpp"
#include "signals.hpp"
#include "user_error.hpp"

namespace idapbc::runtime {

namespace {

using State = std::vector<double>;

// A runaway guard: this many steps between two recorded instants means the
// step size has collapsed (e.g. near a singular loop).
constexpr int kMaxStepsBetweenSamples = 200000;
// Grid and sample instants closer than this fraction of dt are the same instant.
constexpr double kTimeTolerance = 1e-9;

// The method of a run, with the right-hand sides and Jacobians it asks for
// counted.
struct Method {
  Method(ClosedLoop& loop, const IntegrationOptions& options)
      : stepper(make_stepper(options.method,
                             StepperSettings{options.rtol, options.atol, kMaxStepsBetweenSamples},
                             loop.state_size())),
        jacobian(loop) {}

  std::unique_ptr<Stepper> stepper;
  LoopJacobian jacobian;
  std::size_t rhs_evaluations = 0, steps = 0;
};

// Records rows and enforces the domain box. A row is built in a buffer and
// handed to the sink only once complete.
class Recorder {
 public:
  Recorder(ClosedLoop& loop, RowSink& sink, const ProgressCallback& progress)
      : loop_(loop), sink_(sink), progress_(progress), writer_(loop),
        row_(loop.layout().width()) {}

  /// Rows from now on carry the firmware's last sample too.
  void set_firmware(const FirmwareSample* firmware) { firmware_ = firmware; }

  void record(double t, const State& x, const LoopEvaluation& e) {
    writer_.write(t, x.data(), e, row_.data(), firmware_);
    sink_.add(row_.data());
    ++rows_;
    t_last_ = t;
    tick(t);
  }

  void tick(double t) const {
    if (progress_) progress_(t);
  }

  void check_domain(double t, const State& x) const {
    const idapbc_system& sys = loop_.system();
    for (int i = 0; i < sys.n; ++i)
      if (!(x[i] >= sys.domain_lo[i] && x[i] <= sys.domain_hi[i]))
        throw SimulationFailure(fmt::format(
            "{} = {:.6g} left the domain [{:.6g}, {:.6g}] at t = {:.6g}; state: {}",
            sys.coordinates[i].name, x[i], sys.domain_lo[i], sys.domain_hi[i], t,
            loop_.describe_state(x.data())));
  }

  std::size_t rows() const { return rows_; }
  double t_last() const { return t_last_; }

 private:
  ClosedLoop& loop_;
  RowSink& sink_;
  const ProgressCallback& progress_;
  RowWriter writer_;
  const FirmwareSample* firmware_ = nullptr;
  std::vector<double> row_;
  std::size_t rows_ = 0;
  double t_last_ = 0;
};

void integrate_continuous(ClosedLoop& loop, Method& method, const IntegrationOptions& options,
                          const OutputGrid& grid, Recorder& recorder, State& x) {
  const RightHandSide rhs = [&](const double* state, double* dxdt, double t) {
    ++method.rhs_evaluations;
    loop.evaluate(t, state);
    loop.state_derivative(state, dxdt);
  };
  const JacobianFunction jacobian = [&](const double* state, double t) -> const Eigen::MatrixXd& {
    return method.jacobian.continuous(t, state);
  };
  const SegmentObserver observe = [&](const State& state, double t) {
    recorder.check_domain(t, state);
    recorder.record(t, state, loop.evaluate(t, state.data()));
  };
  const Instants instants{grid.size(), [&grid](std::size_t i) { return grid[i]; }};
  method.steps +=
      method.stepper->integrate(rhs, jacobian, x, instants, std::min(options.dt, 1e-3), observe);
}

// The controller's action at a sample instant, from the true state there.
using Sampler = std::function<const ControlAction&(double t, const State& x)>;

void integrate_sampled(ClosedLoop& loop, Method& method, const IntegrationOptions& options,
                       const OutputGrid& grid, Recorder& recorder, State& x,
                       const Sampler& sample) {
  const double period = 1 / options.rate_hz;
  const double eps = kTimeTolerance * std::min(period, options.dt);
  const double t_end = grid.back();
  double step = std::min(period, 1e-3);
  ControlAction held;
  std::vector<double> times;
  std::size_t next = 0;  // next grid point to record

  // With the action held the controller is constant: the plant alone moves.
  const RightHandSide rhs = [&](const double* state, double* dxdt, double time) {
    ++method.rhs_evaluations;
    loop.evaluate_held(time, state, held);
    loop.state_derivative(state, dxdt);
  };
  const JacobianFunction jacobian = [&](const double* state,
                                        double time) -> const Eigen::MatrixXd& {
    return method.jacobian.held(time, state, held);
  };
  const Instants instants{0, [&times](std::size_t i) { return times[i]; }};

  for (long k = 0;; ++k) {
    const double t = std::min(static_cast<double>(k) * period, t_end);
    held = sample(t, x);
    recorder.tick(t);
    // Grid points at the sample instant see the new action.
    for (; next < grid.size() && grid[next] <= t + eps; ++next) {
      recorder.check_domain(grid[next], x);
      recorder.record(grid[next], x, loop.evaluate_held(grid[next], x.data(), held));
    }
    if (next == grid.size()) return;

    const double t_next = std::min(static_cast<double>(k + 1) * period, t_end);
    times.assign(1, t);
    std::size_t last = next;
    for (; last < grid.size() && grid[last] < t_next - eps; ++last) times.push_back(grid[last]);
    times.push_back(t_next);

    std::size_t observed = 0;
    const SegmentObserver observe = [&](const State& state, double time) {
      // Only the interior grid points: the interval's ends are sample instants.
      const bool interior = observed > 0 && observed + 1 < times.size();
      ++observed;
      if (!interior) return;
      recorder.check_domain(time, state);
      recorder.record(time, state, loop.evaluate_held(time, state.data(), held));
    };
    Instants segment = instants;
    segment.size = times.size();
    method.steps += method.stepper->integrate(rhs, jacobian, x, segment,
                                              std::min(step, t_next - t), observe);
    step = method.stepper->current_time_step();
    next = last;
  }
}

}  // namespace

void validate_integration_options(const IntegrationOptions& options) {
  if (!(options.rtol > 0) || !(options.atol > 0) || !std::isfinite(options.rtol) ||
      !std::isfinite(options.atol))
    throw UserError(fmt::format("tolerances must be positive and finite, got rtol = {}, atol = {}",
                                            options.rtol, options.atol));
  if (!(options.dt > 0) || !std::isfinite(options.dt))
    throw UserError(fmt::format("the output step dt must be positive, got {}", options.dt));
  if (!(options.rate_hz >= 0) || !std::isfinite(options.rate_hz))
    throw UserError(
        fmt::format("the sample rate must be 0 (continuous) or positive, got {}", options.rate_hz));
}

OutputGrid::OutputGrid(double t_end, double dt) : t_end_(t_end), dt_(dt) {
  const auto steps = static_cast<std::size_t>(std::floor(t_end / dt + kTimeTolerance));
  // t_end is the last instant; it is added unless it is (nearly) a multiple of dt.
  const double last_multiple = static_cast<double>(steps) * dt;
  size_ = t_end - last_multiple > kTimeTolerance * dt ? steps + 2 : steps + 1;
}

std::vector<double> output_grid(double t_end, double dt) {
  const OutputGrid grid(t_end, dt);
  return {grid.begin(), grid.end()};
}

IntegrationOptions run_integration(const IntegrationOptions& command, const RunSetup& setup) {
  IntegrationOptions o = command;
  if (!(o.rate_hz > 0) && setup.hardware.rate_hz) o.rate_hz = *setup.hardware.rate_hz;
  return o;
}

Integration integrate(ClosedLoop& loop, const IntegrationOptions& options) {
  Integration result{loop.layout()};
  Integration streamed = integrate(loop, options, result.trajectory);
  streamed.trajectory = std::move(result.trajectory);
  return streamed;
}

Integration integrate(ClosedLoop& loop, const IntegrationOptions& command_options, RowSink& sink,
                      const ProgressCallback& progress) {
  const IntegrationOptions options = run_integration(command_options, loop.setup());
  validate_integration_options(options);
  validate_hardware(loop.system(), loop.setup().hardware, options.rate_hz);
  Integration result{loop.layout()};
  const OutputGrid grid(loop.setup().t_end, options.dt);
  Recorder recorder(loop, sink, progress);
  State x = loop.initial_state();

  Method method(loop, options);
  result.method = options.method;
  result.analytic_jacobian = method.stepper->uses_jacobian() && method.jacobian.analytic();

  const auto start = std::chrono::steady_clock::now();
  try {
    if (loop.setup().hardware.firmware()) {
      Firmware firmware(loop, options.rate_hz);
      recorder.set_firmware(&firmware.last());
      integrate_sampled(loop, method, options, grid, recorder, x,
                        [&firmware](double t, const State& state) -> const ControlAction& {
                          return firmware.sample(t, state.data());
                        });
    } else if (options.rate_hz > 0) {
      // The exact loop, sampled: the algebraic loop solved at each instant.
      integrate_sampled(loop, method, options, grid, recorder, x,
                        [&loop](double t, const State& state) -> const ControlAction& {
                          return loop.evaluate(t, state.data()).action;
                        });
    } else {
      integrate_continuous(loop, method, options, grid, recorder, x);
    }
  } catch (const SimulationFailure& failure) {
    result.failed = true;
    result.failure = failure.what();
  } catch (const IntegratorFailure& error) {
    result.failed = true;
    result.failure = fmt::format("the integrator gave up after t = {:.6g}: {}",
                                 recorder.rows() == 0 ? 0.0 : recorder.t_last(), error.what());
  }
  result.rows = recorder.rows();
  result.steps = method.steps;
  result.rhs_evaluations = method.rhs_evaluations;
  result.jacobian_evaluations = method.jacobian.evaluations();
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace idapbc::runtime
