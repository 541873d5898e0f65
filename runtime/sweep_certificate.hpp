// A certified inner estimate of the basin of attraction of the standard
// controller on the nominal plant (docs/sweeps.md, "The certified estimate").
//
// Let D be the connected component around q* of {q in the domain box :
// M_d(q) > 0}. On D the kinetic part of H_d is >= 0, so V_d(q) <= H_d(q, p),
// and the standard loop on the nominal plant has dH_d/dt = -y_d^T Kv y_d <= 0
// (docs/mathematics.md §4). With c = min of V_d over the boundary of D, a
// trajectory that starts with H_d < c keeps H_d < c, so V_d(q) < c, so q
// stays in the component of {V_d < c} around q*, which cannot reach D's
// boundary: it never leaves the domain nor loses M_d > 0, and converges by
// LaSalle when y_d = 0 holds only at the equilibrium (the design's
// detectability, which `check` does not prove).
//
// The minimum is computed on a grid: the grid points of D next to a point
// outside D (or on the box's faces) stand for D's boundary, which lies
// within a cell of them, and a margin covers what the grid can miss: c = the
// least over those points of V_d - 2 sum_i |dV_d/dq_i| h_i (h_i the grid
// step). The factor 2 is a safety factor on the sampled first-order
// variation, not a proof: c is certified if V_d varies over a cell next to
// the boundary by less than twice its sampled first-order variation.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "system_abi.h"

namespace idapbc::runtime {

struct BasinCertificate {
  bool available = false;  ///< false: `problem` says why (e.g. M_d is not > 0 at q*)
  std::string problem;
  double c = 0;                ///< the certified level
  double sampled_min = 0;      ///< min of V_d over the sampled boundary of D
  double margin = 0;           ///< sampled_min - c
  double gradient_max = 0;     ///< largest sum_i |dV_d/dq_i| h_i at the boundary points
  std::vector<double> argmin;  ///< where the sampled minimum is (n)
  std::vector<int> points;     ///< grid points per coordinate
  int boundary_points = 0;     ///< sampled boundary points of D
  bool whole_box = false;      ///< M_d > 0 at every grid point: D's boundary is the box's
  std::vector<double> prm;     ///< the parameters it was computed with
};

/// V_d(q) = H_d(q, 0) with parameters `prm`.
double potential_energy(const idapbc_system& system, const double* q, const double* prm);

/// Whether M_d(q) > 0: M_d^-1 (its columns from the table's M_d^-1 p with
/// p = e_i) has a Cholesky factor.
bool md_positive(const idapbc_system& system, const double* q, const double* prm);

/// The certificate for parameters `prm`, on a grid of about `grid_points`
/// points over the domain box.
BasinCertificate certify_basin(const idapbc_system& system, const std::vector<double>& prm,
                               int grid_points = 250000);

nlohmann::json certificate_json(const BasinCertificate& certificate);
BasinCertificate certificate_from_json(const nlohmann::json& json);

}  // namespace idapbc::runtime
