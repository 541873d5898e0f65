// The nominal model, the design and the uncertainty of one spec as GiNaC
// matrices (docs/mathematics.md §2-§5), with the symbol lists every later stage
// differentiates by and the sampling boxes the zero tester draws from.
#pragma once

#include <ginac/ginac.h>

#include "model/calculus.hpp"
#include "model/inverse_symbols.hpp"
#include "spec/spec.hpp"
#include "zero/simplify_radicals.hpp"
#include "zero/zero_tester.hpp"

namespace idapbc {

/// How M^-1 and M_d^-1 enter the derivation (docs/codegen.md).
enum class Derivation {
  Auto,        ///< Symbolic for n <= 2 (unless an inverse is past the budget), else Structured
  Symbolic,    ///< closed-form inverses: everything a rational function, simplified
  Structured,  ///< inverses as symbols (InverseSymbols), solved numerically by the code
};

struct SymbolicModel {
  const Spec* spec = nullptr;
  std::size_t n = 0, m = 0, k = 0;

  Symbols q, q_dot, q_ddot, p;   ///< size n each
  Symbols beta, beta_hat, gamma; ///< size k each (gamma_i are positive)
  /// Physical parameters; controller gains, then design constants (both the
  /// controller's, tunable: the prm block after the parameters).
  Symbols parameters, gains;

  /// Whether M_inv and M_d_inv are symbols (InverseSymbols) rather than
  /// closed forms; differentiate through diff_q() so that both work.
  bool structured = false;
  /// Structured: the inverses' symbols, M's first, then M_d's unless M_d = M.
  std::vector<InverseSymbols> inverses;
  /// M_d is the same matrix as M (then M_d^-1 = M^-1 and M_d M^-1 = I exactly).
  bool M_d_is_M = false;
  /// M (or M_d) has no inverse: its check fails and nothing is derived.
  bool M_singular = false, M_d_singular = false;

  GiNaC::matrix M, M_inv, G, G_perp;  ///< nominal model; G_perp: (n-m) x n
  GiNaC::ex V;
  GiNaC::matrix M_d, M_d_inv, Kv;     ///< design
  GiNaC::matrix Md_Minv;              ///< M_d M^-1
  GiNaC::ex V_d;
  GiNaC::matrix J2;                   ///< set by the spec or by solve_J2 (n x n)
  GiNaC::matrix Phi;                  ///< k x n regressor
  GiNaC::matrix Gamma;                ///< diag(gamma)
  GiNaC::matrix q_star;               ///< n x 1

  /// q_dot -> M^-1 p, to state a (q, q_dot) expression in (q, p).
  GiNaC::exmap q_dot_from_p;

  /// Nominal parameter values and default gains and gammas (numbers).
  GiNaC::exmap nominal() const;
  /// nominal() plus q = q*, p = 0 (and the inverses' symbols there).
  GiNaC::exmap at_equilibrium() const;

  /// d e / d q_i, through M^-1 and M_d^-1 when they are symbols.
  GiNaC::ex diff_q(const GiNaC::ex& e, std::size_t i) const;
  /// grad_q f, by diff_q.
  GiNaC::matrix gradient_q(const GiNaC::ex& f) const;
  /// d f / d q of a column f, by diff_q.
  GiNaC::matrix jacobian_q(const GiNaC::matrix& f) const;
  /// Adds the inverses' symbols to a point with numbers for q and the
  /// parameters; false where M or M_d is singular. A no-op when symbolic.
  bool complete(GiNaC::exmap& point) const;
  /// What the zero tester needs to evaluate expressions with those symbols.
  DependentSymbols dependent_symbols() const;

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
SymbolicModel build_model(const Spec& spec, Derivation derivation = Derivation::Auto);
/// The model points at its spec: a temporary would be freed under it.
SymbolicModel build_model(Spec&& spec, Derivation derivation = Derivation::Auto) = delete;

/// A full-rank left annihilator of G: G_perp G = 0, rank G_perp = n - m.
/// Constant G: [-C B^-1 | I] from an invertible m x m block B (exact). G
/// depending on q with n - m = 1: the generalized cross product of G's
/// columns (the signed m x m minors), which has no denominators and vanishes
/// only where G loses rank. Otherwise [-C B^-1 | I] with the block chosen
/// where G has full rank at `sample_point`.
GiNaC::matrix left_annihilator(const GiNaC::matrix& G, const Symbols& q,
                               const GiNaC::exmap& sample_point);

}  // namespace idapbc
