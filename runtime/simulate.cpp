#include "simulate.hpp"

#include <utility>

#include "closed_loop.hpp"

namespace idapbc::runtime {

RunSetup exact_loop_setup(const RunSetup& setup) {
  RunSetup exact = setup;
  exact.hardware = setup.hardware.exact_loop();
  return exact;
}

RunResult simulate(const idapbc_system& system, const RunSetup& setup, Controller controller,
                   const IntegrationOptions& options) {
  validate_setup(system, setup);
  validate_integration_options(options);
  ClosedLoop loop(system, setup, controller);
  Integration integration = integrate(loop, options);
  const std::vector<double> q_star(system.q_star, system.q_star + system.n);
  RunMetrics metrics = compute_metrics(integration.trajectory, q_star, integration.wall_seconds);
  return {controller, std::move(integration), std::move(metrics), setup.hardware.firmware()};
}

namespace {

// Hands each row to both sinks.
class Tee : public RowSink {
 public:
  Tee(RowSink& a, RowSink& b) : a_(a), b_(b) {}
  void add(const double* row) override {
    a_.add(row);
    b_.add(row);
  }

 private:
  RowSink &a_, &b_;
};

}  // namespace

RunResult simulate(const idapbc_system& system, const RunSetup& setup, Controller controller,
                   const IntegrationOptions& options, RowSink& sink,
                   const ProgressCallback& progress) {
  validate_setup(system, setup);
  validate_integration_options(options);
  ClosedLoop loop(system, setup, controller);
  MetricsRecorder metrics(RowLayout(system, setup.hardware.firmware()), std::vector<double>(system.q_star, system.q_star + system.n));
  Tee tee(sink, metrics);
  Integration integration = integrate(loop, options, tee, progress);
  RunMetrics result = metrics.result(integration.wall_seconds);
  return {controller, std::move(integration), std::move(result), setup.hardware.firmware()};
}

}  // namespace idapbc::runtime
