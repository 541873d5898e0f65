// CVODE (SUNDIALS 6) variable-order BDF with a dense direct linear solver and
// the closed loop's Jacobian: the Stepper of Integrator::Cvode.
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <fmt/format.h>

#include <cstdlib>
#include <cstring>
#include <exception>

#include "steppers.hpp"

namespace idapbc::runtime {

namespace {

class Cvode final : public Stepper {
 public:
  Cvode(const StepperSettings& s, int size) : settings_(s), size_(size) {
    if (SUNContext_Create(nullptr, &context_) != 0) throw std::bad_alloc();
    y_ = N_VNew_Serial(size, context_);
    matrix_ = SUNDenseMatrix(size, size, context_);
    solver_ = SUNLinSol_Dense(y_, matrix_, context_);
    memory_ = CVodeCreate(CV_BDF, context_);
    if (!y_ || !matrix_ || !solver_ || !memory_) {
      release();
      throw std::bad_alloc();
    }
  }
  ~Cvode() override { release(); }
  Cvode(const Cvode&) = delete;
  Cvode& operator=(const Cvode&) = delete;

  std::size_t integrate(const RightHandSide& rhs, const JacobianFunction& jacobian,
                        std::vector<double>& x, const Instants& instants, double dt0,
                        const SegmentObserver& observe) override {
    rhs_ = &rhs;
    jacobian_ = &jacobian;
    std::memcpy(N_VGetArrayPointer(y_), x.data(), sizeof(double) * size_);
    const double t0 = instants.at(0);
    if (!initialized_) {
      check(CVodeInit(memory_, &Cvode::right_hand_side, t0, y_), "CVodeInit");
      check(CVodeSetUserData(memory_, this), "CVodeSetUserData");
      check(CVodeSetErrHandlerFn(memory_, &Cvode::error_handler, this), "CVodeSetErrHandlerFn");
      check(CVodeSStolerances(memory_, settings_.rtol, settings_.atol), "CVodeSStolerances");
      check(CVodeSetLinearSolver(memory_, solver_, matrix_), "CVodeSetLinearSolver");
      check(CVodeSetJacFn(memory_, &Cvode::jacobian_function), "CVodeSetJacFn");
      check(CVodeSetMaxNumSteps(memory_, settings_.max_steps_between_outputs), "CVodeSetMaxNumSteps");
      initialized_ = true;
    } else {
      // A restart: the held action (sampled-data control) changed.
      check(CVodeReInit(memory_, t0, y_), "CVodeReInit");
    }
    check(CVodeSetInitStep(memory_, dt0), "CVodeSetInitStep");
    const double t_end = instants.at(instants.size - 1);
    check(CVodeSetStopTime(memory_, t_end), "CVodeSetStopTime");
    long steps_before = 0;
    CVodeGetNumSteps(memory_, &steps_before);
    observe(x, t0);
    for (std::size_t i = 1; i < instants.size; ++i) {
      const double t_out = instants.at(i);
      double t_reached = t0;
      const int flag = CVode(memory_, t_out, y_, &t_reached, CV_NORMAL);
      if (flag < 0) fail(flag, t_reached);
      std::memcpy(x.data(), N_VGetArrayPointer(y_), sizeof(double) * size_);
      observe(x, t_out);
    }
    long steps_after = 0;
    CVodeGetNumSteps(memory_, &steps_after);
    CVodeGetLastStep(memory_, &last_step_);
    return static_cast<std::size_t>(steps_after - steps_before);
  }
  double current_time_step() const override { return last_step_; }
  bool uses_jacobian() const override { return true; }

 private:
  // The callbacks are C: an exception (a SimulationFailure) is kept and
  // rethrown once CVode returns, never thrown through SUNDIALS.
  static int right_hand_side(double t, N_Vector y, N_Vector ydot, void* data) {
    auto* self = static_cast<Cvode*>(data);
    try {
      (*self->rhs_)(N_VGetArrayPointer(y), N_VGetArrayPointer(ydot), t);
      return 0;
    } catch (...) {
      self->pending_ = std::current_exception();
      return -1;  // unrecoverable
    }
  }

  static int jacobian_function(double t, N_Vector y, N_Vector, SUNMatrix J, void* data, N_Vector,
                               N_Vector, N_Vector) {
    auto* self = static_cast<Cvode*>(data);
    try {
      const Eigen::MatrixXd& j = (*self->jacobian_)(N_VGetArrayPointer(y), t);
      // Both column-major.
      std::memcpy(SUNDenseMatrix_Data(J), j.data(), sizeof(double) * j.size());
      return 0;
    } catch (...) {
      self->pending_ = std::current_exception();
      return -1;
    }
  }

  static void error_handler(int, const char*, const char* function, char* message, void* data) {
    static_cast<Cvode*>(data)->message_ = fmt::format("{}: {}", function, message);
  }

  [[noreturn]] void fail(int flag, double t) {
    if (pending_) {
      std::exception_ptr e = pending_;
      pending_ = nullptr;
      std::rethrow_exception(e);
    }
    char* name = CVodeGetReturnFlagName(flag);
    const std::string what = fmt::format("CVODE {} at t = {:.6g}{}{}", name ? name : "error", t,
                                         message_.empty() ? "" : ": ", message_);
    std::free(name);
    throw IntegratorFailure(what);
  }

  void check(int flag, const char* call) {
    if (flag < 0) throw std::logic_error(fmt::format("{} failed with {}", call, flag));
  }

  void release() {
    if (memory_) CVodeFree(&memory_);
    if (solver_) SUNLinSolFree(solver_);
    if (matrix_) SUNMatDestroy(matrix_);
    if (y_) N_VDestroy(y_);
    if (context_) SUNContext_Free(&context_);
  }

  StepperSettings settings_;
  int size_;
  SUNContext context_ = nullptr;
  N_Vector y_ = nullptr;
  SUNMatrix matrix_ = nullptr;
  SUNLinearSolver solver_ = nullptr;
  void* memory_ = nullptr;
  bool initialized_ = false;
  double last_step_ = 0;
  const RightHandSide* rhs_ = nullptr;
  const JacobianFunction* jacobian_ = nullptr;
  std::exception_ptr pending_;
  std::string message_;
};

}  // namespace

std::unique_ptr<Stepper> make_cvode_stepper(const StepperSettings& settings, int state_size) {
  return std::make_unique<Cvode>(settings, state_size);
}

}  // namespace idapbc::runtime
