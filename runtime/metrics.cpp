#include "metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace idapbc::runtime {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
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

Settling settling_time(const std::vector<double>& t, const std::vector<double>& x,
                       double target, double fraction) {
  const double initial = std::abs(x.front() - target);
  const double peak = peak_deviation(x, target);
  Settling s;
  s.basis = initial >= kMinInitialShareOfPeak * peak ? BandBasis::Initial : BandBasis::Peak;
  s.band = fraction * (s.basis == BandBasis::Initial ? initial : peak);

  std::size_t last_outside = x.size();
  for (std::size_t i = x.size(); i-- > 0;)
    if (std::abs(x[i] - target) > s.band) {
      last_outside = i;
      break;
    }
  if (last_outside == x.size()) {
    s.time = t.front();
  } else if (last_outside + 1 == x.size()) {
    s.time = kNaN;
  } else {
    // The error goes from beyond +-band (same sign as e0) to inside: one crossing.
    const double e0 = x[last_outside] - target, e1 = x[last_outside + 1] - target;
    const double edge = std::copysign(s.band, e0);
    const double share = (e0 - edge) / (e0 - e1);
    s.time = t[last_outside] + share * (t[last_outside + 1] - t[last_outside]);
  }
  return s;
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

RunMetrics compute_metrics(const Trajectory& trajectory, const std::vector<double>& q_star,
                           double wall_seconds) {
  const RowLayout& layout = trajectory.layout();
  RunMetrics m;
  m.wall_seconds = wall_seconds;
  if (trajectory.empty()) {
    m.t_final = m.final_error = m.max_dHd_star_dt = m.t_max_dHd_star_dt = kNaN;
    m.max_prediction_error = kNaN;
    m.coordinates.assign(layout.n(), {{kNaN, kNaN, BandBasis::Initial}, kNaN, kNaN, kNaN, kNaN});
    m.inputs.assign(layout.m(), {kNaN, kNaN});
    m.final_beta_hat.assign(layout.k(), kNaN);
    return m;
  }

  const std::size_t last = trajectory.rows() - 1;
  const std::vector<double> t = trajectory.column(layout.t());
  m.t_final = t.back();
  double squared_error = 0;
  for (int i = 0; i < layout.n(); ++i) {
    const std::vector<double> q = trajectory.column(layout.q(i));
    CoordinateMetrics c;
    c.settling = settling_time(t, q, q_star[i]);
    c.peak_deviation = peak_deviation(q, q_star[i]);
    c.overshoot = overshoot(q, q_star[i]);
    c.overshoot_percent = 100 * c.overshoot / std::abs(q.front() - q_star[i]);
    c.final_error = std::abs(q.back() - q_star[i]);
    squared_error += c.final_error * c.final_error;
    m.coordinates.push_back(c);
  }
  m.final_error = std::sqrt(squared_error);

  for (int j = 0; j < layout.m(); ++j) {
    const std::vector<double> u = trajectory.column(layout.u(j));
    m.inputs.push_back({peak_deviation(u, 0), integral_of_square(t, u)});
  }
  for (int i = 0; i < layout.k(); ++i) m.final_beta_hat.push_back(trajectory(last, layout.beta_hat(i)));

  m.max_dHd_star_dt = -std::numeric_limits<double>::infinity();
  for (std::size_t r = 0; r <= last; ++r) {
    const double measured = trajectory(r, layout.dHd_star_dt_measured());
    const double predicted = trajectory(r, layout.dHd_star_dt_predicted());
    if (measured > m.max_dHd_star_dt) {
      m.max_dHd_star_dt = measured;
      m.t_max_dHd_star_dt = t[r];
    }
    m.max_prediction_error = std::max(m.max_prediction_error, std::abs(measured - predicted));
  }
  return m;
}

}  // namespace idapbc::runtime
