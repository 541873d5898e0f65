#include "metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace idapbc::runtime {

namespace {

// Below this fraction of the peak deviation, the initial deviation is too
// small to scale a band: the coordinate starts (nearly) at its target.
constexpr double kMinInitialShareOfPeak = 0.1;

}  // namespace

const char* band_basis_name(BandBasis basis) {
  return basis == BandBasis::Initial ? "initial" : "peak";
}

double peak_deviation(const std::vector<double>& x, double target) {
  double peak = 0;
  for (double value : x) peak = std::max(peak, std::abs(value - target));
  return peak;
}

void SettlingTracker::Crossing::add(double t, double e, bool is_outside) {
  if (is_outside) {
    outside = true;
    t_out = t;
    e_out = e;
    has_next = false;
  } else if (outside && !has_next) {
    has_next = true;
    t_next = t;
    e_next = e;
  }
}

void SettlingTracker::add(double t, double x) {
  const double e = x - target_;
  const double deviation = std::abs(e);
  if (!started_) {
    started_ = true;
    t0_ = t;
    initial_ = deviation;
  }
  initial_band_.add(t, e, deviation > fraction_ * initial_);
  if (deviation > peak_) {
    // A new peak: every earlier sample is before it, so none can be the last
    // one outside the (final) peak band.
    peak_ = deviation;
    peak_band_ = Crossing{};
  }
  peak_band_.add(t, e, deviation > fraction_ * peak_);
}

Settling SettlingTracker::result() const {
  Settling s;
  s.basis = initial_ >= kMinInitialShareOfPeak * peak_ ? BandBasis::Initial : BandBasis::Peak;
  s.band = fraction_ * (s.basis == BandBasis::Initial ? initial_ : peak_);
  const Crossing& c = s.basis == BandBasis::Initial ? initial_band_ : peak_band_;
  if (!c.outside) {
    s.time = t0_;
  } else if (!c.has_next) {
    s.time = kNaN;
  } else {
    // The error goes from beyond +-band (same sign as e0) to inside: one crossing.
    const double edge = std::copysign(s.band, c.e_out);
    const double share = (c.e_out - edge) / (c.e_out - c.e_next);
    s.time = c.t_out + share * (c.t_next - c.t_out);
  }
  return s;
}

Settling settling_time(const std::vector<double>& t, const std::vector<double>& x,
                       double target, double fraction) {
  SettlingTracker tracker(target, fraction);
  for (std::size_t i = 0; i < t.size(); ++i) tracker.add(t[i], x[i]);
  return tracker.result();
}

double overshoot(const std::vector<double>& x, double target) {
  const double e0 = x.front() - target;
  if (e0 == 0) return kNaN;
  double past = 0;
  for (double value : x) past = std::max(past, -std::copysign(1.0, e0) * (value - target));
  return past;
}

double integral_of_square(const std::vector<double>& t, const std::vector<double>& x) {
  double sum = 0;
  for (std::size_t i = 1; i < t.size(); ++i)
    sum += 0.5 * (x[i] * x[i] + x[i - 1] * x[i - 1]) * (t[i] - t[i - 1]);
  return sum;
}

MetricsRecorder::MetricsRecorder(RowLayout layout, std::vector<double> q_star)
    : layout_(layout),
      q_star_(std::move(q_star)),
      inputs_(layout.m()),
      beta_hat_(layout.k()),
      max_dHd_star_dt_(-std::numeric_limits<double>::infinity()) {
  for (int i = 0; i < layout.n(); ++i) coordinates_.push_back({SettlingTracker(q_star_[i]), 0, 0, 0, 0});
}

void MetricsRecorder::add(const double* row) {
  const double t = row[layout_.t()];
  for (int i = 0; i < layout_.n(); ++i) {
    Coordinate& c = coordinates_[i];
    const double q = row[layout_.q(i)], e = q - q_star_[i];
    c.settling.add(t, q);
    if (rows_ == 0) c.initial = e;
    c.peak = std::max(c.peak, std::abs(e));
    // Overshoot: how far past the target, on the side opposite to the start.
    c.past = std::max(c.past, -std::copysign(1.0, c.initial) * e);
    c.last = q;
  }
  for (int j = 0; j < layout_.m(); ++j) {
    Input& u = inputs_[j];
    const double value = row[layout_.u(j)];
    u.peak = std::max(u.peak, std::abs(value));
    if (rows_ > 0) u.integral += 0.5 * (value * value + u.last * u.last) * (t - t_last_);
    u.last = value;
  }
  for (int i = 0; i < layout_.k(); ++i) beta_hat_[i] = row[layout_.beta_hat(i)];
  const double measured = row[layout_.dHd_star_dt_measured()];
  const double predicted = row[layout_.dHd_star_dt_predicted()];
  if (measured > max_dHd_star_dt_) {
    max_dHd_star_dt_ = measured;
    t_max_dHd_star_dt_ = t;
  }
  max_prediction_error_ = std::max(max_prediction_error_, std::abs(measured - predicted));
  t_last_ = t;
  ++rows_;
}

RunMetrics MetricsRecorder::result(double wall_seconds) const {
  RunMetrics m;
  m.wall_seconds = wall_seconds;
  if (rows_ == 0) {
    m.t_final = m.final_error = m.max_dHd_star_dt = m.t_max_dHd_star_dt = kNaN;
    m.max_prediction_error = kNaN;
    m.coordinates.assign(layout_.n(), {{kNaN, kNaN, BandBasis::Initial}, kNaN, kNaN, kNaN, kNaN});
    m.inputs.assign(layout_.m(), {kNaN, kNaN});
    m.final_beta_hat.assign(layout_.k(), kNaN);
    return m;
  }
  m.t_final = t_last_;
  double squared_error = 0;
  for (int i = 0; i < layout_.n(); ++i) {
    const Coordinate& c = coordinates_[i];
    CoordinateMetrics out;
    out.settling = c.settling.result();
    out.peak_deviation = c.peak;
    out.overshoot = c.initial == 0 ? kNaN : c.past;
    out.overshoot_percent = 100 * out.overshoot / std::abs(c.initial);
    out.final_error = std::abs(c.last - q_star_[i]);
    squared_error += out.final_error * out.final_error;
    m.coordinates.push_back(out);
  }
  m.final_error = std::sqrt(squared_error);
  for (const Input& u : inputs_) m.inputs.push_back({u.peak, u.integral});
  m.final_beta_hat = beta_hat_;
  m.max_dHd_star_dt = max_dHd_star_dt_;
  m.t_max_dHd_star_dt = t_max_dHd_star_dt_;
  m.max_prediction_error = max_prediction_error_;
  return m;
}

RunMetrics compute_metrics(const Trajectory& trajectory, const std::vector<double>& q_star,
                           double wall_seconds) {
  MetricsRecorder recorder(trajectory.layout(), q_star);
  for (std::size_t r = 0; r < trajectory.rows(); ++r) recorder.add(trajectory.row(r));
  return recorder.result(wall_seconds);
}

}  // namespace idapbc::runtime
