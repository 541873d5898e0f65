// Integrator::Rosenbrock4: Odeint's rosenbrock4 method, step-size controller
// and dense output (boost/numeric/odeint/stepper/rosenbrock4*.hpp: the same
// coefficients and formulas, so the same steps) on Eigen vectors whose storage
// is fixed at compile time for states up to kMaxInline numbers, with a small
// LU of its own. Odeint's class is bound to ublas' dynamic matrices and
// vectors: the ball and beam's adaptive case-1 run took 358 M instructions
// with it, 311 M with this (docs/codegen.md, "Integrators").
#include <Eigen/Dense>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "steppers.hpp"

namespace idapbc::runtime {

namespace {

// States up to this size live on the stack (no heap in a step).
constexpr int kMaxInline = 16;

// Odeint's default_rosenbrock_coefficients (a four-stage L-stable method of
// order 4 with an embedded order-3 error estimate and a third-order
// continuous extension; Hairer and Wanner's RODAS-type stiffly accurate scheme).
namespace c {
constexpr double gamma = 0.25;
constexpr double c2 = 0.386, c3 = 0.21, c4 = 0.63;
constexpr double c21 = -0.5668800000000000e+01, a21 = 0.1544000000000000e+01;
constexpr double c31 = -0.2430093356833875e+01, c32 = -0.2063599157091915e+00;
constexpr double a31 = 0.9466785280815826e+00, a32 = 0.2557011698983284e+00;
constexpr double c41 = -0.1073529058151375e+00, c42 = -0.9594562251023355e+01,
                 c43 = -0.2047028614809616e+02;
constexpr double a41 = 0.3314825187068521e+01, a42 = 0.2896124015972201e+01,
                 a43 = 0.9986419139977817e+00;
constexpr double c51 = 0.7496443313967647e+01, c52 = -0.1024680431464352e+02,
                 c53 = -0.3399990352819905e+02, c54 = 0.1170890893206160e+02;
constexpr double a51 = 0.1221224509226641e+01, a52 = 0.6019134481288629e+01,
                 a53 = 0.1253708332932087e+02, a54 = -0.6878860361058950e+00;
constexpr double c61 = 0.8083246795921522e+01, c62 = -0.7981132988064893e+01,
                 c63 = -0.3152159432874371e+02, c64 = 0.1631930543123136e+02,
                 c65 = -0.6058818238834054e+01;
constexpr double d21 = 0.1012623508344586e+02, d22 = -0.7487995877610167e+01,
                 d23 = -0.3480091861555747e+02, d24 = -0.7992771707568823e+01,
                 d25 = 0.1025137723295662e+01;
constexpr double d31 = -0.6762803392801253e+00, d32 = 0.6087714651680015e+01,
                 d33 = 0.1643084320892478e+02, d34 = 0.2476722511418386e+02,
                 d35 = -0.6594389125716872e+01;
}  // namespace c

// Odeint's failed_step_checker: rejected tries of one step before giving up.
constexpr int kMaxRejections = 500;

// LU with partial pivoting (LAPACK's dgetf2 order) of the step's matrix and
// its solves, in plain loops: Eigen's dynamic-size PartialPivLU and
// triangular solves took about 2,900 and 900 instructions on 8 x 8
// (callgrind), these loops about 2,700 and 770.
template <int MaxSize>
class SmallLU {
 public:
  explicit SmallLU(int n) : n_(n), a_(n * n), pivot_(n) {}

  /// A = diagonal I - J, factorized in place.
  void factorize(const Eigen::MatrixXd& J, double diagonal) {
    const int n = n_;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) at(i, j) = -J(i, j);
    for (int i = 0; i < n; ++i) at(i, i) += diagonal;
    for (int k = 0; k < n; ++k) {
      int p = k;
      double largest = std::abs(at(k, k));
      for (int i = k + 1; i < n; ++i)
        if (std::abs(at(i, k)) > largest) {
          largest = std::abs(at(i, k));
          p = i;
        }
      pivot_[k] = p;
      if (p != k)
        for (int j = 0; j < n; ++j) std::swap(at(k, j), at(p, j));
      const double inverse = 1 / at(k, k);
      for (int i = k + 1; i < n; ++i) at(i, k) *= inverse;
      for (int j = k + 1; j < n; ++j) {
        const double akj = at(k, j);
        for (int i = k + 1; i < n; ++i) at(i, j) -= at(i, k) * akj;
      }
    }
  }

  /// b = A^-1 b.
  template <class V>
  void solve(V& b) const {
    const int n = n_;
    for (int k = 0; k < n; ++k)
      if (pivot_[k] != k) std::swap(b[k], b[pivot_[k]]);
    for (int j = 0; j < n; ++j)
      for (int i = j + 1; i < n; ++i) b[i] -= at(i, j) * b[j];
    for (int j = n - 1; j >= 0; --j) {
      b[j] /= at(j, j);
      for (int i = 0; i < j; ++i) b[i] -= at(i, j) * b[j];
    }
  }

 private:
  double& at(int i, int j) { return a_[j * n_ + i]; }
  double at(int i, int j) const { return a_[j * n_ + i]; }

  int n_;
  static constexpr int kMaxEntries = MaxSize == Eigen::Dynamic ? Eigen::Dynamic : MaxSize * MaxSize;
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxEntries, 1> a_;
  Eigen::Matrix<int, Eigen::Dynamic, 1, 0, MaxSize, 1> pivot_;
};

// odeint::detail::less_eq_with_sign for forward time.
bool less_eq(double t1, double t2) { return t1 - t2 <= std::numeric_limits<double>::epsilon(); }

template <int MaxSize>
class Rosenbrock4 final : public Stepper {
 public:
  using Vector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, MaxSize, 1>;

  Rosenbrock4(const StepperSettings& s, int size)
      : settings_(s), n_(size), lu_(size) {
    for (Vector* v : {&x_old_, &x_, &dxdt_, &g1_, &g2_, &g3_, &g4_, &g5_, &xtmp_, &xerr_,
                      &rhs_, &cont3_, &cont4_})
      v->resize(size);
  }

  std::size_t integrate(const RightHandSide& rhs, const JacobianFunction& jacobian,
                        std::vector<double>& x, const Instants& instants, double dt0,
                        const SegmentObserver& observe) override {
    // odeint::integrate_times for a dense-output stepper, with the
    // max_step_checker of the other methods.
    x_ = Eigen::Map<const Eigen::VectorXd>(x.data(), n_);
    t_ = instants.at(0);
    dt_ = dt0;
    observe(x, t_);
    const double last = instants.at(instants.size - 1);
    std::size_t i = 1, steps = 0;
    long since_output = 0;
    while (i < instants.size) {
      for (; i < instants.size && less_eq(instants.at(i), t_); ++i) {
        calc_state(instants.at(i), x);
        observe(x, instants.at(i));
        since_output = 0;
      }
      if (i == instants.size) break;
      if (since_output++ >= settings_.max_steps_between_outputs)
        throw IntegratorFailure(fmt::format("Max number of iterations exceeded ({}).",
                                            settings_.max_steps_between_outputs));
      // The last step ends exactly on the last instant.
      if (!less_eq(t_ + dt_, last)) dt_ = last - t_;
      dense_step(rhs, jacobian);
      ++steps;
    }
    return steps;
  }
  double current_time_step() const override { return dt_; }
  bool uses_jacobian() const override { return true; }

 private:
  // rosenbrock4_dense_output::do_step: tries until the controller accepts.
  void dense_step(const RightHandSide& rhs, const JacobianFunction& jacobian) {
    t_old_ = t_;
    x_old_ = x_;
    for (int tries = 0;; ++tries) {
      if (tries >= kMaxRejections)
        throw IntegratorFailure(fmt::format(
            "Max number of iterations exceeded ({}). A new step size was not found.",
            kMaxRejections));
      if (try_step(rhs, jacobian)) break;
    }
    // prepare_dense_output
    cont3_ = c::d21 * g1_ + c::d22 * g2_ + c::d23 * g3_ + c::d24 * g4_ + c::d25 * g5_;
    cont4_ = c::d31 * g1_ + c::d32 * g2_ + c::d33 * g3_ + c::d34 * g4_ + c::d35 * g5_;
  }

  void derivative(const RightHandSide& rhs, const Vector& x, Vector& dxdt, double t) {
    rhs(x.data(), dxdt.data(), t);
  }

  // One step of rosenbrock4::do_step from (t_old_, x_old_) into x_ with its
  // error in xerr_ (the system is autonomous between restarts: df/dt = 0).
  void do_step(const RightHandSide& rhs, const JacobianFunction& jacobian, double dt) {
    const double t = t_old_;
    derivative(rhs, x_old_, dxdt_, t);
    const Eigen::MatrixXd& J = jacobian(x_old_.data(), t);
    lu_.factorize(J, 1.0 / c::gamma / dt);

    g1_ = dxdt_;
    lu_.solve(g1_);
    xtmp_ = x_old_ + c::a21 * g1_;
    derivative(rhs, xtmp_, rhs_, t + c::c2 * dt);
    rhs_ += c::c21 * g1_ / dt;
    g2_ = rhs_;
    lu_.solve(g2_);

    xtmp_ = x_old_ + c::a31 * g1_ + c::a32 * g2_;
    derivative(rhs, xtmp_, rhs_, t + c::c3 * dt);
    rhs_ += (c::c31 * g1_ + c::c32 * g2_) / dt;
    g3_ = rhs_;
    lu_.solve(g3_);

    xtmp_ = x_old_ + c::a41 * g1_ + c::a42 * g2_ + c::a43 * g3_;
    derivative(rhs, xtmp_, rhs_, t + c::c4 * dt);
    rhs_ += (c::c41 * g1_ + c::c42 * g2_ + c::c43 * g3_) / dt;
    g4_ = rhs_;
    lu_.solve(g4_);

    xtmp_ = x_old_ + c::a51 * g1_ + c::a52 * g2_ + c::a53 * g3_ + c::a54 * g4_;
    derivative(rhs, xtmp_, rhs_, t + dt);
    rhs_ += (c::c51 * g1_ + c::c52 * g2_ + c::c53 * g3_ + c::c54 * g4_) / dt;
    g5_ = rhs_;
    lu_.solve(g5_);

    xtmp_ += g5_;
    derivative(rhs, xtmp_, rhs_, t + dt);
    rhs_ += (c::c61 * g1_ + c::c62 * g2_ + c::c63 * g3_ + c::c64 * g4_ + c::c65 * g5_) / dt;
    xerr_ = rhs_;
    lu_.solve(xerr_);
    x_ = xtmp_ + xerr_;
  }

  // rosenbrock4_controller::error: RMS of the error over atol + rtol max(|x_old|, |x|).
  double error() const {
    double err = 0;
    for (int i = 0; i < n_; ++i) {
      const double sk =
          settings_.atol + settings_.rtol * std::max(std::abs(x_old_[i]), std::abs(x_[i]));
      err += xerr_[i] * xerr_[i] / sk / sk;
    }
    return std::sqrt(err / n_);
  }

  // rosenbrock4_controller::try_step: true when the step is accepted (t_, x_
  // advanced), else x_ is restored and dt_ reduced.
  bool try_step(const RightHandSide& rhs, const JacobianFunction& jacobian) {
    constexpr double safe = 0.9, fac1 = 5.0, fac2 = 1.0 / 6.0;
    const double dt = dt_;
    do_step(rhs, jacobian, dt);
    const double err = error();
    double fac = std::max(fac2, std::min(fac1, std::pow(err, 0.25) / safe));
    double dt_new = dt / fac;
    if (err <= 1.0) {
      if (first_step_) {
        first_step_ = false;
      } else {
        double fac_pred = (dt_old_ / dt) * std::pow(err * err / err_old_, 0.25) / safe;
        fac_pred = std::max(fac2, std::min(fac1, fac_pred));
        fac = std::max(fac, fac_pred);
        dt_new = dt / fac;
      }
      dt_old_ = dt;
      err_old_ = std::max(0.01, err);
      if (last_rejected_) dt_new = std::min(dt_new, dt);
      t_ = t_old_ + dt;
      dt_ = dt_new;
      last_rejected_ = false;
      return true;
    }
    x_ = x_old_;
    dt_ = dt_new;
    last_rejected_ = true;
    return false;
  }

  // rosenbrock4::calc_state: the third-order continuous extension.
  void calc_state(double t, std::vector<double>& x) const {
    const double dt = t_ - t_old_;
    const double s = (t - t_old_) / dt;
    const double s1 = 1.0 - s;
    for (int i = 0; i < n_; ++i)
      x[i] = x_old_[i] * s1 + s * (x_[i] + s1 * (cont3_[i] + s * cont4_[i]));
  }

  StepperSettings settings_;
  int n_;
  SmallLU<MaxSize> lu_;
  Vector x_old_, x_, dxdt_, g1_, g2_, g3_, g4_, g5_, xtmp_, xerr_, rhs_, cont3_, cont4_;
  double t_ = 0, t_old_ = 0, dt_ = 0;
  // The controller's memory, carried over restarts as odeint's is.
  bool first_step_ = true, last_rejected_ = false;
  double err_old_ = 0, dt_old_ = 0;
};

}  // namespace

std::unique_ptr<Stepper> make_rosenbrock4_stepper(const StepperSettings& settings,
                                                  int state_size) {
  if (state_size <= kMaxInline)
    return std::make_unique<Rosenbrock4<kMaxInline>>(settings, state_size);
  return std::make_unique<Rosenbrock4<Eigen::Dynamic>>(settings, state_size);
}

}  // namespace idapbc::runtime
