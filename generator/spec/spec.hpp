// The system spec after loading: every expression parsed into GiNaC against
// the declared symbols, every number checked, every item tagged with where it
// came from so later stages can point at the offending line.
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "spec/diagnostics.hpp"

namespace idapbc {

/// One generalized coordinate q_i with its derived symbols.
struct Coordinate {
  std::string name;          ///< e.g. "q1"
  std::string label;         ///< e.g. "ball position" (for plots)
  std::string unit;          ///< e.g. "m", "rad"
  double lo = -1, hi = 1;    ///< sampling box of the domain (open interval)
  GiNaC::realsymbol q, q_dot, q_ddot;  ///< q1, q1_dot, q1_ddot
  SourceLoc loc;
};

/// A named constant: a physical parameter, a controller gain or a design
/// constant.
struct Constant {
  std::string name;
  std::string label;
  std::string unit;
  double value = 0;          ///< nominal value / default gain
  bool positive = false;     ///< declared positive: symbol is a possymbol
  GiNaC::ex symbol;          ///< possymbol or realsymbol
  SourceLoc loc;
};

/// A control input u_j (column j of G).
struct Input {
  std::string name;
  std::string label;
  std::string unit;
  SourceLoc loc;
};

/// An uncertain parameter beta_i and its estimate beta_hat_i.
struct UncertainParameter {
  std::string name;          ///< e.g. "beta1"
  std::string label;
  GiNaC::realsymbol beta, beta_hat;
  SourceLoc loc;
};

/// A named subexpression of [definitions] (docs/spec-format.md): every field
/// that uses it gets its value written out, so later stages never see the
/// name; --show folds the value back into it (check/math_text.hpp).
struct Definition {
  std::string name;
  std::string text;          ///< as written by the user
  GiNaC::ex value;           ///< with the definitions it uses written out
  GiNaC::realsymbol symbol;  ///< a symbol named `name`, for display only
  SourceLoc loc;             ///< of its key
};

/// A parsed matrix with the location of its TOML value.
struct SpecMatrix {
  GiNaC::matrix value{0, 0};
  SourceLoc loc;
  std::string key;           ///< e.g. "design.M_d"
};

/// A parsed scalar expression with its source.
struct SpecExpr {
  GiNaC::ex value;
  SourceLoc loc;
  std::string key;
  std::string text;          ///< as written by the user
};

/// A simulation scenario. Vectors are fully resolved numbers (expressions such
/// as "91.7*pi/180" were evaluated at load time).
struct Scenario {
  std::string name;          ///< identifier, e.g. "case1"
  std::string title;
  double t_end = 10;
  std::vector<double> q0, q_dot0;         ///< size n (q_dot0 from p0 via nominal M if p0 was given)
  std::vector<double> beta_hat0, gamma, beta_true;  ///< size k
  std::map<std::string, double> overrides;  ///< parameter / gain values for this scenario
  std::vector<std::string> claims;        ///< the paper's claims, for the comparison table
  /// Hardware settings of the simulation (rate, encoder_counts, ..., u_max),
  /// in file order: runtime/hardware_rules.hpp.
  std::vector<std::pair<std::string, std::vector<double>>> hardware;
  SourceLoc loc;
};

/// Which adaptive law the design uses (docs/mathematics.md §8).
enum class AdaptiveLaw { Paper, Matched };

struct Spec {
  std::string path;          ///< file it was loaded from
  std::string text;          ///< its full text (for hashing and excerpts)
  std::string name;          ///< identifier, e.g. "ball_and_beam"
  std::string title;
  std::string description;   ///< one line, for `idapbc list`

  std::vector<Coordinate> coordinates;        ///< size n
  std::vector<GiNaC::realsymbol> momenta;     ///< p1..pn, size n
  std::vector<std::string> momentum_names;
  std::vector<Constant> parameters;           ///< physical parameters
  std::vector<Constant> gains;                ///< controller gains (kp, kv, ...)
  /// Constants of the design that M_d may use too (and V_d, J2, Kv): the
  /// controller's, never the plant's; tunable like gains.
  std::vector<Constant> design_constants;
  std::vector<Definition> definitions;        ///< [definitions], in file order
  std::vector<Input> inputs;                  ///< size m
  std::vector<UncertainParameter> uncertain;  ///< size k (may be 0)

  // model
  SpecMatrix M;              ///< n x n
  SpecExpr V;
  SpecMatrix G;              ///< n x m

  // design
  SpecMatrix M_d;            ///< n x n
  SpecExpr V_d;
  bool solve_J2 = false;     ///< J2 = "solve"
  SpecMatrix J2;             ///< n x n when given explicitly
  SpecMatrix Kv;             ///< m x m
  std::vector<GiNaC::ex> q_star;  ///< equilibrium, size n (exact, may use parameters)
  SourceLoc q_star_loc;

  // uncertainty
  SpecMatrix Phi;            ///< k x n
  std::vector<double> gamma; ///< default adaptation gains, size k
  AdaptiveLaw law = AdaptiveLaw::Paper;

  // sampling of the momenta for the kinetic PDE certificate
  double p_lo = -1, p_hi = 1;

  std::vector<Scenario> scenarios;

  std::size_t n() const { return coordinates.size(); }
  std::size_t m() const { return inputs.size(); }
  std::size_t k() const { return uncertain.size(); }

  /// The constants in the order of the generated code's prm vector:
  /// parameters, gains, design constants (runtime/system_abi.h).
  std::vector<const Constant*> prm_constants() const;

  /// The text of line `line` (1-based) of the spec, for diagnostics.
  std::string line_text(int line) const;
  /// Throws InputError at `loc` with the offending line attached.
  [[noreturn]] void fail(const SourceLoc& loc, const std::string& message) const;
};

}  // namespace idapbc
