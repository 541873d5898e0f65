#include "check/verification.hpp"

#include "check/math_text.hpp"
#include "check/poles.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <chrono>
#include <complex>
#include <random>
#include <sstream>

namespace idapbc {

using GiNaC::ex;
using GiNaC::matrix;

namespace {

std::string str(const ex& e) { return math_text(e); }
std::string str(const matrix& a) { return math_text(a); }

std::string fmt_eigenvalues(const Eigen::VectorXcd& ev) {
  std::string out;
  for (Eigen::Index i = 0; i < ev.size(); ++i) {
    if (i) out += ", ";
    const std::complex<double> z = ev[i];
    if (std::abs(z.imag()) < 1e-12 * std::max(1.0, std::abs(z.real())))
      out += fmt::format("{:.6g}", z.real());
    else
      out += fmt::format("{:.6g}{:+.6g}i", z.real(), z.imag());
  }
  return out;
}

std::string fmt_eigenvalues(const Eigen::VectorXd& ev) {
  return fmt_eigenvalues(Eigen::VectorXcd(ev.cast<std::complex<double>>()));
}

std::string fmt_point(const ZeroVerdict& v) {
  std::string out;
  for (const auto& [sym, value] : v.counterexample)
    out += fmt::format("{}{} = {:.6g}", out.empty() ? "" : ", ", str(sym), value);
  return out;
}

/// One line for a zero-test verdict.
void describe_zero(CheckResult& r, const ZeroVerdict& v, const std::string& what, double tolerance) {
  r.method = describe(v);
  if (v.is_zero) {
    r.figure = v.method == ZeroMethod::Symbolic
                   ? what + " = 0"
                   // The measured residual is rounding noise at 50 digits whose
                   // last digits change with GiNaC's term order from run to run;
                   // the bound it passed is what is certain (and reproducible).
                   : fmt::format("{} < {:g} relative at every point", what, tolerance);
  } else {
    r.figure = fmt::format("{} != 0", what);
    r.details.push_back("simplified residual: " + str(v.simplified));
    r.details.push_back(fmt::format("not zero at {}: residual = {:.6g}", fmt_point(v),
                                    v.counterexample_value));
  }
}

/// "+ text" after another term, or "- rest" when text is "-rest": no "+ -".
std::string plus(const std::string& text) {
  return !text.empty() && text[0] == '-' ? "- " + text.substr(1) : "+ " + text;
}

class Checker {
 public:
  Checker(const Spec& spec, const CheckOptions& options)
      : spec_(spec), options_(options), model_(build_model(spec, options.derivation)),
        tester_(model_.sample_boxes({true, true, true, true}), options.zero,
                model_.dependent_symbols()) {}

  Verification run() {
    const auto start = std::chrono::steady_clock::now();
    Verification out;
    check_inertia();
    check_input_matrix();
    check_desired_inertia();
    // Nothing past this point means anything without M^-1 and M_d^-1.
    const bool invertible = !model_.M_singular && !model_.M_d_singular;
    if (invertible) {
      find_J2();
      check_pde("pde.kinetic", "kinetic matching PDE", kinetic_residual(model_, model_.J2),
                {field(spec_.M_d), j2_field()});
      check_pde("pde.potential", "potential matching PDE", potential_residual(model_),
                {field(spec_.V_d), field(spec_.M_d)});
      check_equilibrium();
    }
    // The laws are only meaningful for a design that matches.
    if (report_.passed()) {
      stage("deriving the control laws");
      out.design = derive_control(model_);
      out.design_derived = true;
      check_poles(out.design);
      check_linearization(out.design);
      audit_adaptive(out.design);
      stage("preparing --show");
      show(out.design);
    }
    for (const Definition& d : spec_.definitions) report_.definitions.emplace_back(d.name, d.text);
    report_.legend = inverse_legend();
    report_.system = spec_.name;
    report_.title = spec_.title;
    report_.spec_path = spec_.path;
    report_.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    out.model = model_;
    out.report = report_;
    return out;
  }

 private:
  void stage(const std::string& title) const {
    if (options_.on_stage) options_.on_stage(title);
  }

  CheckResult& add(std::string id, std::string title) {
    stage(title);
    report_.results.push_back({std::move(id), std::move(title), CheckStatus::Pass, "", "", {}, {}});
    return report_.results.back();
  }

  GiNaC::exmap equilibrium() const { return model_.at_equilibrium(); }

  /// Records the fields `r` concerns, the one to change first first; a field
  /// the spec does not write (J2 left out) has no line and is skipped.
  static void locate(CheckResult& r, std::initializer_list<FieldLocation> fields) {
    for (const FieldLocation& f : fields)
      if (f.loc.line > 0) r.locations.push_back(f);
  }
  static FieldLocation field(const SpecMatrix& a) { return {a.key, a.loc}; }
  static FieldLocation field(const SpecExpr& e) { return {e.key, e.loc}; }
  FieldLocation q_star_field() const { return {"design.q_star", spec_.q_star_loc}; }
  /// J2 where the spec gives it as a matrix, else nothing (a solved J2 is
  /// decided by M_d).
  FieldLocation j2_field() const {
    return spec_.solve_J2 ? FieldLocation{} : field(spec_.J2);
  }

  /// Smallest eigenvalue of a symmetric matrix at a point.
  static double min_eigenvalue(const matrix& a, const GiNaC::exmap& point) {
    const Eigen::MatrixXd x = to_eigen(a, point);
    return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(x).eigenvalues().minCoeff();
  }

  /// Seeded points of the q domain at nominal parameters.
  std::vector<GiNaC::exmap> domain_points(int count) const {
    std::mt19937_64 rng(options_.zero.seed ^ 0x5eed);
    std::vector<GiNaC::exmap> points;
    for (int i = 0; i < count; ++i) {
      GiNaC::exmap pt = model_.nominal();
      for (std::size_t j = 0; j < model_.n; ++j) {
        const auto& c = spec_.coordinates[j];
        std::uniform_real_distribution<double> u(c.lo, c.hi);
        pt[model_.q[j]] = u(rng);
      }
      points.push_back(pt);
    }
    return points;
  }

  void check_inertia() {
    CheckResult& r = add("model.M", "M symmetric, M(q*) > 0");
    locate(r, {field(spec_.M), q_star_field()});
    if (model_.M_singular) {
      r.status = CheckStatus::Fail;
      r.figure = "M is singular (det M = 0 identically)";
      r.method = "symbolic inverse";
      return;
    }
    const double e = min_eigenvalue(model_.M, equilibrium());
    r.figure = fmt::format("min eigenvalue of M(q*) {:.6g}", e);
    r.method = "symmetry on load; eigenvalues at nominal parameters";
    if (!(e > 0)) r.status = CheckStatus::Fail;
  }

  void check_input_matrix() {
    CheckResult& r = add("model.G", "G full column rank, G_perp G = 0");
    locate(r, {field(spec_.G)});
    double worst = std::numeric_limits<double>::infinity();
    for (const auto& pt : domain_points(options_.positivity_samples)) {
      Eigen::JacobiSVD<Eigen::MatrixXd> svd(to_eigen(model_.G, pt));
      worst = std::min(worst, svd.singularValues().minCoeff());
    }
    if (model_.m == model_.n) {
      r.figure = fmt::format("fully actuated (m = n = {}): no matching PDEs; min singular value {:.6g}",
                             model_.n, worst);
      r.method = "sampled singular values";
      if (!(worst > 0)) r.status = CheckStatus::Fail;
      return;
    }
    const matrix product = model_.G_perp.mul(model_.G);
    bool zero = true;
    for (unsigned i = 0; i < product.rows(); ++i)
      for (unsigned j = 0; j < product.cols(); ++j)
        zero = zero && tester_.test(product(i, j)).is_zero;
    r.figure = fmt::format("G_perp = {}; min singular value of G {:.6g}", str(model_.G_perp), worst);
    r.method = "symbolic annihilator; sampled singular values";
    if (!zero || !(worst > 1e-12)) r.status = CheckStatus::Fail;
  }

  void check_desired_inertia() {
    CheckResult& r = add("design.M_d", "M_d symmetric, M_d > 0 at q* and on the domain");
    locate(r, {field(spec_.M_d)});
    const double at_star = min_eigenvalue(model_.M_d, equilibrium());
    double worst = at_star;
    GiNaC::exmap worst_point = equilibrium();
    for (const auto& pt : domain_points(options_.positivity_samples)) {
      const double e = min_eigenvalue(model_.M_d, pt);
      if (e < worst) { worst = e; worst_point = pt; }
    }
    r.figure = fmt::format("min eigenvalue {:.6g} at q*, {:.6g} over {} sampled points", at_star,
                           worst, options_.positivity_samples);
    r.method = "symmetry on load; eigenvalues at nominal parameters";
    if (model_.M_d_singular) {
      r.status = CheckStatus::Fail;
      r.figure = "M_d is singular (det M_d = 0 identically)";
      r.method = "symbolic inverse";
      return;
    }
    if (!(worst > 0)) {
      r.status = CheckStatus::Fail;
      std::string where;
      for (const ex& q : model_.q)
        where += fmt::format("{}{} = {:.6g}", where.empty() ? "" : ", ", str(q),
                             to_double(q, worst_point));
      r.details.push_back("M_d is not positive definite at " + where);
    }
  }

  bool find_J2() {
    if (!spec_.solve_J2) {
      CheckResult& r = add("design.J2", "J2 skew (given)");
      locate(r, {j2_field()});
      r.figure = "J2 = " + str(model_.J2);
      r.method = "skew symmetry on load";
      return true;
    }
    CheckResult& r = add("design.J2", "J2 solved from the kinetic PDE");
    // No J2 solves the PDE: the M_d chosen is what to change.
    locate(r, {field(spec_.M_d), j2_field()});
    if (model_.m == model_.n) {
      r.figure = "J2 = 0 (fully actuated: nothing to match)";
      r.method = "no PDE";
      return true;
    }
    const J2Solution sol = solve_J2(model_, tester_);
    r.method = fmt::format("linear system, {} equations in {} unknowns, rank {}", sol.equations,
                           sol.unknowns, sol.rank);
    if (!sol.consistent) {
      r.status = CheckStatus::Fail;
      r.figure = "inconsistent: the chosen M_d cannot satisfy the kinetic PDE";
      r.details.push_back("failing equation: " + sol.failing_equation);
      r.details.push_back("residual: " + str(sol.failing_residual));
      if (!sol.failing_verdict.counterexample.empty())
        r.details.push_back(fmt::format("not zero at {}: {:.6g}", fmt_point(sol.failing_verdict),
                                        sol.failing_verdict.counterexample_value));
      model_.J2 = sol.J2;  // the best candidate: the kinetic check shows where it fails
      return false;
    }
    model_.J2 = sol.J2;
    std::string entries;
    for (std::size_t i = 0; i < model_.n; ++i)
      for (std::size_t j = i + 1; j < model_.n; ++j)
        entries += fmt::format("{}J2({},{}) = {}", entries.empty() ? "" : "; ", i + 1, j + 1,
                               str(shown(sol.J2(i, j))));
    r.figure = entries;
    for (const std::string& f : sol.free_unknowns)
      r.details.push_back("free unknown set to zero (for another member of the family, give all of J2 "
                          "in the spec): " + f);
    return true;
  }

  void check_pde(const std::string& id, const std::string& title, const matrix& residual,
                 std::initializer_list<FieldLocation> fields) {
    CheckResult& r = add(id, title);
    locate(r, fields);
    if (model_.m == model_.n) {
      r.figure = "fully actuated: no PDE";
      r.method = "none needed";
      return;
    }
    for (unsigned row = 0; row < residual.rows(); ++row) {
      const ZeroVerdict v = tester_.test(residual(row, 0));
      CheckResult line;
      describe_zero(line, v, residual.rows() > 1 ? fmt::format("row {}", row + 1) : "residual",
                    options_.zero.tolerance);
      if (row == 0 || !v.is_zero) {
        r.figure = line.figure;
        r.method = line.method;
      }
      r.details.insert(r.details.end(), line.details.begin(), line.details.end());
      if (!v.is_zero) {
        r.status = CheckStatus::Fail;
        return;
      }
    }
  }

  void check_equilibrium() {
    CheckResult& g = add("equilibrium.gradient", "grad V_d(q*) = 0");
    locate(g, {field(spec_.V_d), q_star_field()});
    GiNaC::exmap at_star;
    for (std::size_t i = 0; i < model_.n; ++i) at_star[model_.q[i]] = model_.q_star(i, 0);
    const matrix grad = subs(gradient(model_.V_d, model_.q), at_star);
    g.figure = "grad V_d(q*) = 0";
    for (unsigned i = 0; i < grad.rows(); ++i) {
      const ZeroVerdict v = tester_.test(grad(i, 0));
      g.method = describe(v);
      if (!v.is_zero) {
        g.status = CheckStatus::Fail;
        describe_zero(g, v, fmt::format("dV_d/d{} at q*", str(model_.q[i])), options_.zero.tolerance);
        return;
      }
    }
    CheckResult& h = add("equilibrium.hessian", "Hess V_d(q*) > 0");
    locate(h, {field(spec_.V_d), q_star_field()});
    const matrix hess = jacobian(gradient(model_.V_d, model_.q), model_.q);
    const Eigen::MatrixXd hn = to_eigen(hess, equilibrium());
    const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(hn).eigenvalues();
    h.figure = "eigenvalues " + fmt_eigenvalues(ev);
    h.method = "at nominal parameters and default gains";
    if (!(ev.minCoeff() > 0)) {
      h.status = CheckStatus::Fail;
      h.details.push_back("q* is not a strict minimum of V_d: Hess V_d(q*) = " +
                          str(subs(hess, at_star)));
    }
  }

  void check_poles(const ControlDesign& d) {
    CheckResult& r = add("design.poles", "no pole of the control laws inside the domain");
    locate(r, {field(spec_.M_d), j2_field(), field(spec_.G)});
    std::vector<ex> laws;
    for (const matrix* a : std::initializer_list<const matrix*>{&model_.G_perp, &model_.J2, &d.u_es, &d.u_di, &d.compensation, &d.u0,
                            &d.U1, &d.paper.b0, &d.paper.B1, &d.matched.b0, &d.matched.B1}) {
      const Symbols e = entries(*a);
      laws.insert(laws.end(), e.begin(), e.end());
    }
    const std::vector<ex> dens = denominators(laws, model_);
    r.method = "sign changes and near-zeros on 201-point lines along each coordinate, nominal "
               "parameters";
    const std::optional<Pole> pole = find_pole(dens, model_);
    if (!pole) {
      r.figure = dens.empty() ? "no denominator depends on q"
                              : fmt::format("{} denominator{} in q, none vanishes on the domain",
                                            dens.size(), dens.size() == 1 ? "" : "s");
      return;
    }
    r.status = CheckStatus::Fail;
    std::string where;
    for (const auto& [q, value] : pole->location)
      where += fmt::format("{}{} = {:.6g}", where.empty() ? "" : ", ", str(q), value);
    r.figure = fmt::format("{} = 0 inside the domain", str(pole->denominator));
    r.details.push_back("the controller is singular at " + where +
                        " (narrow the coordinate's domain or change the design)");
  }

  void check_linearization(const ControlDesign& d) {
    CheckResult& r = add("stability.linearization", "standard closed loop linearized at (q*, 0)");
    locate(r, {field(spec_.Kv), field(spec_.V_d), field(spec_.M_d)});
    const matrix p = column(model_.p);
    const matrix u = d.u_es.add(d.u_di);
    const matrix q_dot = model_.M_inv.mul(p);
    const matrix p_dot = d.grad_q_H.mul_scalar(-1).add(model_.G.mul(u));
    Symbols state = model_.q;
    state.insert(state.end(), model_.p.begin(), model_.p.end());
    matrix f(2 * model_.n, 1);
    for (std::size_t i = 0; i < model_.n; ++i) {
      f(i, 0) = q_dot(i, 0);
      f(model_.n + i, 0) = p_dot(i, 0);
    }
    matrix jac(2 * model_.n, 2 * model_.n);
    const matrix by_q = model_.jacobian_q(f), by_p = jacobian(f, model_.p);
    for (unsigned i = 0; i < 2 * model_.n; ++i)
      for (unsigned j = 0; j < model_.n; ++j) {
        jac(i, j) = by_q(i, j);
        jac(i, model_.n + j) = by_p(i, j);
      }
    const Eigen::MatrixXd A = to_eigen(jac, equilibrium());
    const Eigen::VectorXcd ev = Eigen::EigenSolver<Eigen::MatrixXd>(A).eigenvalues();
    r.figure = "eigenvalues " + fmt_eigenvalues(ev);
    r.method = "Jacobian of the nominal closed loop, nominal parameters, default gains";
    double max_real = -std::numeric_limits<double>::infinity();
    for (Eigen::Index i = 0; i < ev.size(); ++i) max_real = std::max(max_real, ev[i].real());
    if (!(max_real < 0)) {
      r.status = CheckStatus::Fail;
      r.details.push_back(fmt::format("largest real part {:.6g} >= 0: not exponentially stable "
                                      "(LaSalle may still give asymptotic stability)", max_real));
    } else {
      r.details.push_back(fmt::format("slowest mode: real part {:.6g}", max_real));
    }
  }

  void audit_adaptive(const ControlDesign& d) {
    if (model_.k == 0) {
      CheckResult& r = add("adaptive.none", "no uncertainty declared");
      r.status = CheckStatus::Info;
      r.figure = "standard IDA-PBC only";
      return;
    }
    CheckResult& split = add("adaptive.split", "matched / unmatched parts of Phi^T beta");
    locate(split, {field(spec_.Phi)});
    split.status = CheckStatus::Info;
    split.figure = "unmatched (I - Pi_G) Phi^T beta = " + str(d.unmatched_part);
    split.method = "Pi_G = G (G^T G)^-1 G^T";
    split.details.push_back("matched Pi_G Phi^T beta = " + str(d.matched_part));

    CheckResult& acc = add("adaptive.acceleration", "controller needs accelerations");
    locate(acc, {field(spec_.Phi)});
    acc.status = CheckStatus::Info;
    if (d.needs_acceleration) {
      acc.figure = "yes: u* and/or beta_hat_dot depend on q_ddot (algebraic loop; on hardware "
                   "q_ddot is an estimate)";
      const matrix loop = d.plant_mass.sub(model_.G.mul(d.U1));
      acc.details.push_back("loop matrix M + A(beta) - G U1 = " +
                            str(map_entries(loop, [](const ex& e) { return simplify_radicals(e); })));
    } else {
      acc.figure = "no";
    }

    for (AdaptiveLaw law : {AdaptiveLaw::Paper, AdaptiveLaw::Matched}) {
      const bool chosen = law == spec_.law;
      const std::string name = law == AdaptiveLaw::Paper ? "paper" : "matched";
      CheckResult& r = add("adaptive.remainder." + name,
                           fmt::format("d/dt H_d* for law \"{}\"{}", name, chosen ? " (chosen)" : ""));
      locate(r, {field(spec_.Phi)});
      const ex predicted = subs(column({d.law(law).remainder}), model_.q_dot_from_p)(0, 0);
      const ex derived = derived_remainder(model_, d, law);
      const ZeroVerdict agree = tester_.test(derived - predicted);
      const ZeroVerdict vanishes = tester_.test(predicted);
      r.method = "chain rule on H_d* vs docs/mathematics.md §8, " + describe(agree);
      if (!agree.is_zero) {
        r.status = CheckStatus::Fail;
        r.figure = "derivation disagrees with the remainder of docs/mathematics.md §8";
        r.details.push_back("derived - predicted = " + str(agree.simplified));
        continue;
      }
      r.status = chosen ? CheckStatus::Pass : CheckStatus::Info;
      r.figure = vanishes.is_zero
                     ? "= -y_d^T Kv y_d exactly (remainder vanishes)"
                     : "= -y_d^T Kv y_d " + plus(str(shown(d.law(law).remainder))) +
                           "  (not sign-definite)";
    }
  }

  /// The structured derivation writes M^-1 and M_d^-1 as symbols (n >= 3,
  /// docs/codegen.md): say which.
  std::string inverse_legend() const {
    std::string legend;
    for (const InverseSymbols& inv : model_.inverses) {
      const std::string base = GiNaC::ex_to<GiNaC::symbol>(inv.symbols().front()).get_name();
      const std::string prefix = base.substr(0, base.find('_'));
      const bool of_M = inv.symbols().front().is_equal(model_.M_inv(0, 0));
      legend += fmt::format("{}{}_i_j is entry (i, j) of {}", legend.empty() ? "" : "; ", prefix,
                            of_M ? (model_.M_d_is_M ? "M^-1 = M_d^-1" : "M^-1") : "M_d^-1");
    }
    if (!legend.empty())
      legend += " (symbols of the structured derivation: the generated code solves for them)";
    return legend;
  }

  /// `e` as people read it: its shortest form, the spec's definitions folded in.
  ex shown(const ex& e) const { return readable(e, spec_.definitions); }

  void show(const ControlDesign& d) {
    // The definitions first, each in terms of those above it: the names the
    // quantities below are written with.
    for (std::size_t i = 0; i < spec_.definitions.size(); ++i) {
      const std::vector<Definition> above(spec_.definitions.begin(),
                                          spec_.definitions.begin() + static_cast<long>(i));
      report_.shown.push_back({spec_.definitions[i].name,
                               fold_definitions(spec_.definitions[i].value, above)});
    }
    auto put = [&](const std::string& name, const matrix& a) {
      for (unsigned i = 0; i < a.rows(); ++i)
        for (unsigned j = 0; j < a.cols(); ++j)
          report_.shown.push_back({a.rows() * a.cols() == 1 ? name
                                   : a.cols() == 1 ? fmt::format("{}[{}]", name, i + 1)
                                                   : fmt::format("{}[{},{}]", name, i + 1, j + 1),
                                   shown(a(i, j))});
    };
    for (std::size_t i = 0; i < model_.n; ++i)
      for (std::size_t j = i + 1; j < model_.n; ++j)
        report_.shown.push_back({fmt::format("J2[{},{}]", i + 1, j + 1), shown(model_.J2(i, j))});
    put("u_es", d.u_es);
    put("u_di", d.u_di);
    if (model_.k > 0) {
      put("u_di_star", d.u_di_star);
      const auto& law = d.law(spec_.law);
      put("beta_hat_dot", law.beta_hat_dot);
      report_.shown.push_back({"dHd_star_dt + y_d^T Kv y_d", shown(law.remainder)});
    }
  }

  const Spec& spec_;
  CheckOptions options_;
  SymbolicModel model_;
  ZeroTester tester_;
  CheckReport report_;
};

}  // namespace

bool CheckReport::passed() const {
  for (const CheckResult& r : results)
    if (r.status == CheckStatus::Fail) return false;
  return true;
}

Verification verify(const Spec& spec, const CheckOptions& options) {
  return Checker(spec, options).run();
}

}  // namespace idapbc
