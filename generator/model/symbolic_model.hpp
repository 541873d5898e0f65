// The nominal model, the design and the uncertainty of one spec as GiNaC
// matrices (DESIGN.md section 1), with the symbol lists every later stage
// differentiates by and the sampling boxes the zero tester draws from.
#pragma once

#include <ginac/ginac.h>

#include "model/calculus.hpp"
#include "spec/spec.hpp"
#include "zero/simplify_radicals.hpp"
#include "zero/zero_tester.hpp"

namespace idapbc {

struct SymbolicModel {
  const Spec* spec = nullptr;
  std::size_t n = 0, m = 0, k = 0;

  Symbols q, q_dot, q_ddot, p;   ///< size n each
  Symbols beta, beta_hat, gamma; ///< size k each (gamma_i are positive)
  Symbols parameters, gains;     ///< physical parameters, controller gains

  GiNaC::matrix M, M_inv, G, G_perp;  ///< nominal model; G_perp: (n-m) x n
  GiNaC::ex V;
  GiNaC::matrix M_d, M_d_inv, Kv;     ///< design
  GiNaC::ex V_d;
  GiNaC::matrix J2;                   ///< set by the spec or by solve_J2 (n x n)
  GiNaC::matrix Phi;                  ///< k x n regressor
  GiNaC::matrix Gamma;                ///< diag(gamma)
  GiNaC::matrix q_star;               ///< n x 1

  /// q_dot -> M^-1 p, to state a (q, q_dot) expression in (q, p).
  GiNaC::exmap q_dot_from_p;

  /// Nominal parameter values and default gains and gammas (numbers).
  GiNaC::exmap nominal() const;
  /// nominal() plus q = q*, p = 0.
  GiNaC::exmap at_equilibrium() const;

  /// Sampling boxes: q from the declared domain; parameters around their nominal
  /// values (positive ones in [0.5, 2] x nominal); gains likewise; and, on
  /// request, momenta, velocities, accelerations and the betas.
  struct Boxes {
    bool momenta = false, velocities = false, accelerations = false, betas = false;
  };
  std::vector<SampleBox> sample_boxes(Boxes which) const;
};

/// Builds the symbolic model (G_perp included). J2 is the spec's, or zero
/// when the spec says "solve" (solve_J2 fills it in).
SymbolicModel build_model(const Spec& spec);

/// A full-rank left annihilator of G: G_perp G = 0, rank G_perp = n - m,
/// computed symbolically from an invertible m x m block of G (chosen where G
/// has full rank at the nominal parameters).
GiNaC::matrix left_annihilator(const GiNaC::matrix& G, const GiNaC::exmap& sample_point);

}  // namespace idapbc
