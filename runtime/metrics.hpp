// Figures of merit of a run (definitions in docs/metrics.md): settling time,
// overshoot and final error per coordinate, control effort, the Lyapunov
// function's largest measured rate, and wall time.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "trajectory.hpp"

namespace idapbc::runtime {

/// What a metric is when it does not exist (no settling, no run).
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// What a settling band is a fraction of.
enum class BandBasis {
  Initial,  ///< the initial deviation |x(0) - target|
  Peak      ///< the peak deviation max_t |x(t) - target| (a coordinate starting at its target)
};

/// "initial" or "peak".
const char* band_basis_name(BandBasis basis);

/// Settling of one signal into a band around its target.
struct Settling {
  double time;        ///< when |x - target| enters the band for good; NaN if it never does
  double band;        ///< half-width of the band
  BandBasis basis;    ///< what the band is a fraction of
};

/// Time after which |x(t) - target| stays within `fraction` of the reference
/// deviation: the initial deviation, or the peak deviation when the initial
/// one is below a tenth of the peak (the signal starts at or near its target
/// and is driven away by the others). The entry time is interpolated linearly
/// between the last sample outside the band and the next one. A signal that
/// never leaves the band settles at t[0]; one whose last sample is outside has
/// time NaN. `t` and `x` have the same, nonzero, size.
Settling settling_time(const std::vector<double>& t, const std::vector<double>& x,
                       double target, double fraction = 0.02);

/// settling_time computed sample by sample in constant memory, for runs too
/// long to keep. Both bases are followed at once: with the initial basis the
/// band is known from the first sample; with the peak basis the peak sample
/// is outside its own band, so only the samples from the latest peak on
/// matter, against a band that no longer changes. Gives the same numbers as
/// settling_time on the whole record (which is implemented with it).
class SettlingTracker {
 public:
  explicit SettlingTracker(double target, double fraction = 0.02)
      : target_(target), fraction_(fraction) {}

  /// The next sample (times increasing).
  void add(double t, double x);
  /// The settling of the samples so far; needs at least one.
  Settling result() const;

 private:
  // The last sample outside a band and the one right after it.
  struct Crossing {
    bool outside = false;
    double t_out = 0, e_out = 0;
    bool has_next = false;
    double t_next = 0, e_next = 0;
    void add(double t, double e, bool is_outside);
  };

  double target_, fraction_;
  bool started_ = false;
  double t0_ = 0, initial_ = 0, peak_ = 0;
  Crossing initial_band_, peak_band_;
};

/// Largest excursion past the target, on the side opposite to the start:
/// max(0, max_t -sign(x(0) - target) (x(t) - target)). NaN when x(0) == target.
double overshoot(const std::vector<double>& x, double target);

/// max_t |x(t) - target|.
double peak_deviation(const std::vector<double>& x, double target);

/// Trapezoidal integral of x(t)^2 dt.
double integral_of_square(const std::vector<double>& t, const std::vector<double>& x);

/// Metrics of one coordinate q_i against q*_i.
struct CoordinateMetrics {
  Settling settling;
  double peak_deviation;   ///< max |q_i - q*_i|
  double overshoot;        ///< absolute (NaN when q_i(0) = q*_i)
  double overshoot_percent;  ///< of |q_i(0) - q*_i| (NaN when q_i(0) = q*_i)
  double final_error;      ///< |q_i(T) - q*_i|
};

/// Metrics of one input u_j.
struct InputMetrics {
  double peak_abs;         ///< max |u_j|
  double integral_square;  ///< integral of u_j^2 dt
};

/// All metrics of a run, computed over the rows it has (up to a failure).
struct RunMetrics {
  double t_final = 0;                         ///< time of the last row
  std::vector<CoordinateMetrics> coordinates;  ///< n
  std::vector<InputMetrics> inputs;            ///< m
  double final_error = 0;                      ///< |q(T) - q*| (Euclidean)
  std::vector<double> final_beta_hat;          ///< k
  double max_dHd_star_dt = 0;      ///< largest measured d/dt H_d* (> 0: the Lyapunov function rose)
  double t_max_dHd_star_dt = 0;    ///< when
  double max_prediction_error = 0; ///< max |measured - predicted d/dt H_d*|
  double wall_seconds = 0;         ///< of the integration
};

/// The metrics folded in row by row, in constant memory: what a streamed run
/// computes while its rows go to a file.
class MetricsRecorder : public RowSink {
 public:
  MetricsRecorder(RowLayout layout, std::vector<double> q_star);

  void add(const double* row) override;
  /// The metrics of the rows so far; without rows, NaN everywhere.
  RunMetrics result(double wall_seconds) const;

 private:
  struct Coordinate {
    SettlingTracker settling;
    double initial = 0, peak = 0, past = 0, last = 0;
  };
  struct Input {
    double peak = 0, integral = 0, last = 0;
  };

  RowLayout layout_;
  std::vector<double> q_star_;
  std::size_t rows_ = 0;
  double t_last_ = 0;
  std::vector<Coordinate> coordinates_;
  std::vector<Input> inputs_;
  std::vector<double> beta_hat_;
  double max_dHd_star_dt_, t_max_dHd_star_dt_ = 0, max_prediction_error_ = 0;
};

/// The metrics of `trajectory` against the equilibrium q_star (n values).
/// A trajectory without rows gives NaN everywhere.
RunMetrics compute_metrics(const Trajectory& trajectory, const std::vector<double>& q_star,
                           double wall_seconds);

}  // namespace idapbc::runtime
