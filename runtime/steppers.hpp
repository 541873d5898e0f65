// The integration methods behind integrate(): explicit dopri5 (Boost.Odeint),
// the stiff rosenbrock4 (Odeint's method on Eigen) and CVODE BDF (SUNDIALS),
// each with dense output,
// behind one interface that integrates a segment of smooth right-hand side
// through a list of output instants (docs/codegen.md, "Integrators").
#pragma once

#include <Eigen/Dense>

#include <cstddef>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace idapbc::runtime {

/// The integration methods `--integrator` names.
enum class Integrator { Dopri5, Rosenbrock4, Cvode };

/// "dopri5", "rosenbrock4", "cvode".
const char* integrator_name(Integrator method);
/// The method called `name`; throws UserError naming the choices otherwise.
Integrator parse_integrator(const std::string& name);
/// Every method's name, for help texts: "dopri5|rosenbrock4|cvode".
std::string integrator_names();

/// Thrown when a method gives up (too many steps, a step size that
/// collapsed); what() says why.
class IntegratorFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// dx/dt at (x, t).
using RightHandSide = std::function<void(const double* x, double* dxdt, double t)>;
/// d(dx/dt)/dx at (x, t).
using JacobianFunction = std::function<const Eigen::MatrixXd&(const double* x, double t)>;
/// Told the state at each output instant.
using SegmentObserver = std::function<void(const std::vector<double>& x, double t)>;

/// Instants t_0 < t_1 < ... of one segment, computed on demand.
struct Instants {
  std::size_t size = 0;
  std::function<double(std::size_t)> at;
};

/// Tolerances and the runaway guard of every method.
struct StepperSettings {
  double rtol = 1e-9, atol = 1e-12;
  /// Steps allowed between two output instants before the method gives up.
  long max_steps_between_outputs = 200000;
};

/// One method, reused over the segments of a run.
class Stepper {
 public:
  virtual ~Stepper() = default;
  /// Integrates `x` from instants.at(0) (a restart: the right-hand side may
  /// have changed) through every instant, calling `observe` at each (the
  /// first included); `x` ends at the last. `dt0` is the first step tried.
  /// Returns the number of steps taken.
  virtual std::size_t integrate(const RightHandSide& rhs, const JacobianFunction& jacobian,
                                std::vector<double>& x, const Instants& instants, double dt0,
                                const SegmentObserver& observe) = 0;
  /// The step size the method would take next (carried to the next segment).
  virtual double current_time_step() const = 0;
  /// Whether the method uses the Jacobian.
  virtual bool uses_jacobian() const = 0;
};

std::unique_ptr<Stepper> make_stepper(Integrator method, const StepperSettings& settings,
                                      int state_size);

/// Odeint's rosenbrock4 on fixed-size Eigen storage (rosenbrock_stepper.cpp).
std::unique_ptr<Stepper> make_rosenbrock4_stepper(const StepperSettings& settings,
                                                  int state_size);
/// CVODE BDF (cvode_stepper.cpp).
std::unique_ptr<Stepper> make_cvode_stepper(const StepperSettings& settings, int state_size);

}  // namespace idapbc::runtime
