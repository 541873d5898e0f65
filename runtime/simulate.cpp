#include "simulate.hpp"

#include <utility>

#include "closed_loop.hpp"

namespace idapbc::runtime {

RunResult simulate(const idapbc_system& system, const RunSetup& setup, Controller controller,
                   const IntegrationOptions& options) {
  validate_setup(system, setup);
  validate_integration_options(options);
  ClosedLoop loop(system, setup, controller);
  Integration integration = integrate(loop, options);
  const std::vector<double> q_star(system.q_star, system.q_star + system.n);
  RunMetrics metrics = compute_metrics(integration.trajectory, q_star, integration.wall_seconds);
  return {controller, std::move(integration), std::move(metrics)};
}

}  // namespace idapbc::runtime
