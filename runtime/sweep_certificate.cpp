#include "sweep_certificate.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

namespace idapbc::runtime {

double potential_energy(const idapbc_system& system, const double* q, const double* prm) {
  const int n = system.n;
  std::vector<double> p(n, 0.0), y(system.m), grad(n), md_inv_p(n);
  double H = 0;
  system.energy(q, p.data(), prm, &H, y.data(), grad.data(), md_inv_p.data());
  return H;
}

namespace {

// V_d and its gradient (grad_q H_d at p = 0).
double potential_and_gradient(const idapbc_system& system, const double* q, const double* prm,
                              std::vector<double>& grad) {
  const int n = system.n;
  std::vector<double> p(n, 0.0), y(system.m), md_inv_p(n);
  grad.assign(n, 0);
  double H = 0;
  system.energy(q, p.data(), prm, &H, y.data(), grad.data(), md_inv_p.data());
  return H;
}

}  // namespace

bool md_positive(const idapbc_system& system, const double* q, const double* prm) {
  const int n = system.n;
  Eigen::MatrixXd inverse(n, n);
  std::vector<double> p(n), y(system.m), grad(n), column(n);
  for (int i = 0; i < n; ++i) {
    std::fill(p.begin(), p.end(), 0.0);
    p[i] = 1;
    double H = 0;
    system.energy(q, p.data(), prm, &H, y.data(), grad.data(), column.data());
    for (int r = 0; r < n; ++r) inverse(r, i) = column[r];
  }
  if (!inverse.allFinite()) return false;
  const Eigen::MatrixXd symmetric = (inverse + inverse.transpose()) / 2;
  Eigen::LLT<Eigen::MatrixXd> llt(symmetric);
  return llt.info() == Eigen::Success;
}

BasinCertificate certify_basin(const idapbc_system& system, const std::vector<double>& prm,
                               int grid_points) {
  BasinCertificate cert;
  cert.prm = prm;
  const int n = system.n;
  const int per = std::max(
      3, static_cast<int>(std::floor(std::pow(static_cast<double>(grid_points), 1.0 / n))));
  cert.points.assign(n, per);
  std::vector<double> h(n);
  for (int i = 0; i < n; ++i) h[i] = (system.domain_hi[i] - system.domain_lo[i]) / (per - 1);
  std::size_t total = 1;
  for (int i = 0; i < n; ++i) total *= static_cast<std::size_t>(per);

  // Grid point <-> flat index, the first coordinate fastest.
  const auto coordinates = [&](std::size_t flat, std::vector<int>& idx, std::vector<double>& q) {
    for (int i = 0; i < n; ++i) {
      idx[i] = static_cast<int>(flat % per);
      flat /= per;
      q[i] = idx[i] == per - 1 ? system.domain_hi[i] : system.domain_lo[i] + h[i] * idx[i];
    }
  };
  std::vector<std::size_t> stride(n, 1);
  for (int i = 1; i < n; ++i) stride[i] = stride[i - 1] * per;

  // The grid point nearest q*.
  std::size_t start = 0;
  for (int i = 0; i < n; ++i) {
    const double q = system.q_star[i];
    if (!(q >= system.domain_lo[i] && q <= system.domain_hi[i])) {
      cert.problem = "q* is outside the domain box";
      return cert;
    }
    start += stride[i] * static_cast<std::size_t>(std::lround((q - system.domain_lo[i]) / h[i]));
  }

  // Flood fill of D's component from q*: 0 unknown, 1 in D, 2 outside.
  std::vector<unsigned char> state(total, 0);
  std::vector<int> idx(n);
  std::vector<double> q(n);
  const auto inside = [&](std::size_t flat) {
    if (state[flat] == 0) {
      coordinates(flat, idx, q);
      state[flat] = md_positive(system, q.data(), prm.data()) ? 1 : 2;
    }
    return state[flat] == 1;
  };
  if (!inside(start)) {
    cert.problem = "M_d is not positive definite at the grid point nearest q*";
    return cert;
  }
  std::vector<unsigned char> component(total, 0);
  std::deque<std::size_t> queue{start};
  component[start] = 1;
  cert.sampled_min = std::numeric_limits<double>::infinity();
  cert.c = std::numeric_limits<double>::infinity();
  cert.whole_box = true;
  std::vector<double> grad;
  while (!queue.empty()) {
    const std::size_t flat = queue.front();
    queue.pop_front();
    std::vector<int> at(n);
    std::vector<double> qa(n);
    coordinates(flat, at, qa);
    bool boundary = false;
    for (int i = 0; i < n; ++i)
      for (int step : {-1, 1}) {
        const int j = at[i] + step;
        if (j < 0 || j >= per) {
          boundary = true;  // a face of the box
          continue;
        }
        const std::size_t next = step < 0 ? flat - stride[i] : flat + stride[i];
        if (!inside(next)) {
          boundary = true;
          cert.whole_box = false;
        } else if (!component[next]) {
          component[next] = 1;
          queue.push_back(next);
        }
      }
    if (!boundary) continue;
    ++cert.boundary_points;
    // The true boundary lies within a cell of this point: a first-order
    // bound of V_d there, with a safety factor of 2 on the sampled gradient.
    const double V = potential_and_gradient(system, qa.data(), prm.data(), grad);
    double variation = 0;
    for (int i = 0; i < n; ++i) variation += std::abs(grad[i]) * h[i];
    cert.gradient_max = std::max(cert.gradient_max, variation);
    cert.sampled_min = std::min(cert.sampled_min, V);
    if (V - 2 * variation < cert.c || cert.argmin.empty()) {
      cert.c = V - 2 * variation;
      cert.argmin = qa;
    }
  }
  cert.margin = cert.sampled_min - cert.c;
  const double at_star = potential_energy(system, system.q_star, prm.data());
  if (!std::isfinite(cert.c) || !(cert.c > at_star)) {
    cert.problem = fmt::format(
        "the certified level {:.6g} is not above V_d(q*) = {:.6g}: the grid is too coarse or D "
        "too small",
        cert.c, at_star);
    return cert;
  }
  cert.available = true;
  return cert;
}

nlohmann::json certificate_json(const BasinCertificate& c) {
  const auto num = [](double x) { return fmt::format("{}", x); };
  nlohmann::json j{{"available", c.available}};
  if (!c.available) {
    j["problem"] = c.problem;
    return j;
  }
  nlohmann::json argmin = nlohmann::json::array(), prm = nlohmann::json::array();
  for (double x : c.argmin) argmin.push_back(num(x));
  for (double x : c.prm) prm.push_back(num(x));
  j.update({{"c", num(c.c)},
            {"sampled_min", num(c.sampled_min)},
            {"margin", num(c.margin)},
            {"gradient_max", num(c.gradient_max)},
            {"argmin", argmin},
            {"points", c.points},
            {"boundary_points", c.boundary_points},
            {"whole_box", c.whole_box},
            {"prm", prm}});
  return j;
}

BasinCertificate certificate_from_json(const nlohmann::json& j) {
  const auto num = [](const nlohmann::json& v) { return std::stod(v.get<std::string>()); };
  BasinCertificate c;
  c.available = j.at("available").get<bool>();
  if (!c.available) {
    c.problem = j.value("problem", "");
    return c;
  }
  c.c = num(j.at("c"));
  c.sampled_min = num(j.at("sampled_min"));
  c.margin = num(j.at("margin"));
  c.gradient_max = num(j.at("gradient_max"));
  for (const auto& v : j.at("argmin")) c.argmin.push_back(num(v));
  for (const auto& v : j.at("prm")) c.prm.push_back(num(v));
  c.points = j.at("points").get<std::vector<int>>();
  c.boundary_points = j.at("boundary_points").get<int>();
  c.whole_box = j.at("whole_box").get<bool>();
  return c;
}

}  // namespace idapbc::runtime
