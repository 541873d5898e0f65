#include "steppers.hpp"

#include <fmt/format.h>

#include <boost/numeric/odeint.hpp>

#include <iterator>

#include "user_error.hpp"

namespace idapbc::runtime {

namespace odeint = boost::numeric::odeint;

namespace {

constexpr Integrator kMethods[] = {Integrator::Dopri5, Integrator::Rosenbrock4,
                                   Integrator::Cvode};

/// A bidirectional iterator over Instants, for odeint's integrate_times.
class InstantIterator {
 public:
  using iterator_category = std::bidirectional_iterator_tag;
  using value_type = double;
  using difference_type = std::ptrdiff_t;
  using pointer = const double*;
  using reference = double;

  InstantIterator() = default;
  InstantIterator(const Instants* instants, std::size_t i) : instants_(instants), i_(i) {}
  double operator*() const { return instants_->at(i_); }
  InstantIterator& operator++() { ++i_; return *this; }
  InstantIterator operator++(int) { InstantIterator old = *this; ++i_; return old; }
  InstantIterator& operator--() { --i_; return *this; }
  InstantIterator operator--(int) { InstantIterator old = *this; --i_; return old; }
  bool operator==(const InstantIterator& other) const { return i_ == other.i_; }
  bool operator!=(const InstantIterator& other) const { return i_ != other.i_; }

 private:
  const Instants* instants_ = nullptr;
  std::size_t i_ = 0;
};

template <class Body>
std::size_t guarded(Body&& body) {
  try {
    return body();
  } catch (const odeint::step_adjustment_error& e) {
    throw IntegratorFailure(e.what());
  } catch (const odeint::no_progress_error& e) {
    throw IntegratorFailure(e.what());
  } catch (const odeint::odeint_error& e) {
    throw IntegratorFailure(e.what());
  }
}

// Explicit Dormand-Prince 5(4) with dense output: no Jacobian.
class Dopri5 final : public Stepper {
 public:
  explicit Dopri5(const StepperSettings& s)
      : settings_(s),
        stepper_(odeint::make_dense_output(s.atol, s.rtol,
                                           odeint::runge_kutta_dopri5<std::vector<double>>())) {}

  std::size_t integrate(const RightHandSide& rhs, const JacobianFunction&, std::vector<double>& x,
                        const Instants& instants, double dt0,
                        const SegmentObserver& observe) override {
    auto system = [&rhs](const std::vector<double>& state, std::vector<double>& dxdt, double t) {
      rhs(state.data(), dxdt.data(), t);
    };
    return guarded([&] {
      return odeint::integrate_times(
          std::ref(stepper_), system, x, InstantIterator(&instants, 0),
          InstantIterator(&instants, instants.size), dt0, observe,
          odeint::max_step_checker(static_cast<int>(settings_.max_steps_between_outputs)));
    });
  }
  double current_time_step() const override { return stepper_.current_time_step(); }
  bool uses_jacobian() const override { return false; }

 private:
  StepperSettings settings_;
  decltype(odeint::make_dense_output(1.0, 1.0, odeint::runge_kutta_dopri5<std::vector<double>>()))
      stepper_;
};

}  // namespace

const char* integrator_name(Integrator method) {
  switch (method) {
    case Integrator::Dopri5: return "dopri5";
    case Integrator::Rosenbrock4: return "rosenbrock4";
    case Integrator::Cvode: return "cvode";
  }
  return "?";
}

std::string integrator_names() {
  std::string names;
  for (Integrator m : kMethods) names += (names.empty() ? "" : "|") + std::string(integrator_name(m));
  return names;
}

Integrator parse_integrator(const std::string& name) {
  for (Integrator m : kMethods)
    if (name == integrator_name(m)) return m;
  throw UserError(fmt::format("unknown integrator '{}'; expected one of {}", name,
                              integrator_names()));
}

std::unique_ptr<Stepper> make_stepper(Integrator method, const StepperSettings& settings,
                                      int state_size) {
  switch (method) {
    case Integrator::Dopri5: return std::make_unique<Dopri5>(settings);
    case Integrator::Rosenbrock4: return make_rosenbrock4_stepper(settings, state_size);
    case Integrator::Cvode: return make_cvode_stepper(settings, state_size);
  }
  throw std::logic_error("unknown integrator");
}

}  // namespace idapbc::runtime
