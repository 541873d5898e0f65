// `idapbc check`: every verification of docs/mathematics.md §11 run on one spec,
// collected as one line per check (PASS / FAIL / INFO, the figure, the method).
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "model/control_laws.hpp"
#include "model/matching.hpp"
#include "spec/diagnostics.hpp"

namespace idapbc {

enum class CheckStatus { Pass, Fail, Info };

/// A field of the spec a check concerns, and where it is written.
struct FieldLocation {
  std::string field;  ///< the spec key, e.g. "design.M_d"
  SourceLoc loc;
};

struct CheckResult {
  std::string id;      ///< stable machine name, e.g. "pde.kinetic"
  std::string title;   ///< e.g. "kinetic matching PDE"
  CheckStatus status = CheckStatus::Info;
  std::string figure;  ///< the number or object that decided, e.g. "min eigenvalue 0.25"
  std::string method;  ///< how it was decided, e.g. "symbolic"
  std::vector<std::string> details;  ///< further lines (residuals, counterexamples, eigenvalues)
  /// The fields it concerns, the one to change first: a FAIL line starts with
  /// the first one's file:line:col, as a compiler's error does.
  std::vector<FieldLocation> locations;
};

/// A derived expression for --show / --latex.
struct ShownExpression {
  std::string name;
  GiNaC::ex value;
};

struct CheckReport {
  std::string system, title, spec_path;
  std::vector<CheckResult> results;
  std::vector<ShownExpression> shown;
  /// The spec's [definitions] as written (name, text): the figures use them.
  std::vector<std::pair<std::string, std::string>> definitions;
  /// What the symbols of the structured derivation stand for ("Minv_i_j:
  /// entry (i, j) of M^-1 ..."), or "" when it has none.
  std::string legend;
  double seconds = 0;
  bool passed() const;
};

struct CheckOptions {
  ZeroOptions zero;        ///< numeric certificate settings
  int positivity_samples = 200;  ///< points of the domain where M_d > 0 is checked
  Derivation derivation = Derivation::Auto;  ///< symbolic or structured inverses
  /// Called with the title of each stage as it starts (the command line
  /// shows it on a terminal); may be empty.
  std::function<void(const std::string&)> on_stage;
};

/// The model, the derived design and the report. `design` is only meaningful
/// when `report.passed()` (or at least J2 was found).
struct Verification {
  SymbolicModel model;
  ControlDesign design;
  CheckReport report;
  bool design_derived = false;
};

/// Runs every check on the spec (docs/mathematics.md §11). The result's
/// model points at `spec`, which must outlive it.
Verification verify(const Spec& spec, const CheckOptions& options = {});
/// A temporary spec would leave the model pointing at freed memory
/// (`verify(load_spec(path))`): keep the spec in a variable.
Verification verify(Spec&& spec, const CheckOptions& options = {}) = delete;

}  // namespace idapbc
