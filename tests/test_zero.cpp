// The zero tester: symbolic simplification of radicals, the numeric
// certificate, and the verdicts and messages built from them.
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "zero/magnitude.hpp"
#include "zero/zero_tester.hpp"

using namespace GiNaC;
using idapbc::ZeroMethod;
using idapbc::ZeroTester;
using idapbc::ZeroVerdict;

namespace {

const possymbol L("L"), g("g"), kp("kp");
const realsymbol q1("q1"), q2("q2"), p1("p1"), p2("p2"), x("x");
const symbol z("z");  // complex

ex half(const ex& e) { return pow(e, numeric(1, 2)); }
ex r2() { return half(2); }                // sqrt(2), exact
ex f() { return pow(L, 2) + pow(q1, 2); }  // L^2 + q1^2

std::string text(const ex& e) {
  std::ostringstream out;
  out << e;
  return out.str();
}

ZeroTester tester(idapbc::ZeroOptions options = {}) {
  return ZeroTester({{q1, -1, 1},
                     {q2, -1.5, 1.5},
                     {p1, -2, 2},
                     {p2, -2, 2},
                     {L, 0.1, 2},
                     {g, 1, 10},
                     {kp, 0.5, 2},
                     {x, -0.9, 0.9}},
                    options);
}

/// e's value at exact rational coordinates, at 50 digits.
double value_at(const ex& e, const exmap& point) {
  const long saved = Digits;
  Digits = 50;
  const double value = ex_to<numeric>(e.subs(point).evalf()).to_double();
  Digits = saved;
  return value;
}

exmap point_of(const ZeroVerdict& verdict) {
  exmap point;
  for (const auto& [symbol, value] : verdict.counterexample) {
    point[symbol] = idapbc::exact_rational(value);
  }
  return point;
}

void require_symbolic_zero(const ex& residual) {
  INFO("residual: " << residual);
  const ZeroVerdict verdict = tester().test(residual);
  INFO("simplified: " << verdict.simplified);
  REQUIRE(verdict.is_zero);
  REQUIRE(verdict.method == ZeroMethod::Symbolic);
  REQUIRE(verdict.simplified.is_zero());
  REQUIRE(verdict.points == 0);
  REQUIRE(verdict.counterexample.empty());
}

void require_numeric_zero(const ex& residual) {
  INFO("residual: " << residual);
  const ZeroVerdict verdict = tester().test(residual);
  INFO("simplified: " << verdict.simplified);
  REQUIRE(verdict.is_zero);
  REQUIRE(verdict.method == ZeroMethod::Numeric);
  REQUIRE(verdict.points == 24);
  REQUIRE(verdict.digits == 50);
  REQUIRE(verdict.max_relative_residual < 1e-40);
  REQUIRE(verdict.note.empty());
}

/// A nonzero verdict whose counterexample really is one: the residual,
/// evaluated independently there, has the reported (nonzero) value.
ZeroVerdict require_nonzero(const ex& residual) {
  INFO("residual: " << residual);
  const ZeroVerdict verdict = tester().test(residual);
  INFO("simplified: " << verdict.simplified);
  REQUIRE_FALSE(verdict.is_zero);
  REQUIRE(verdict.method == ZeroMethod::Numeric);
  REQUIRE(verdict.note.empty());
  REQUIRE(verdict.points >= 1);
  REQUIRE(verdict.max_relative_residual > 1e-40);
  REQUIRE(verdict.counterexample_value != 0);
  const double recomputed = value_at(residual, point_of(verdict));
  REQUIRE(recomputed == Approx(verdict.counterexample_value).epsilon(1e-9));
  return verdict;
}

// The ball and beam of docs/mathematics.md §12.
struct BallAndBeam {
  matrix M{{1, 0}, {0, f()}};
  matrix M_d{{r2() * half(f()), f()}, {f(), r2() * pow(f(), numeric(3, 2))}};
  ex j = q1 * p1 - r2() * q1 * p2 / half(f());
  matrix J2{{0, j}, {-j, 0}};
  matrix p{{p1}, {p2}};
  ex V = g * q1 * sin(q2);
  ex V_d = g * (1 - cos(q2)) + kp / 2 * pow(q2 - asinh(q1 / L) / r2(), 2);

  static matrix gradient(const ex& e) { return matrix{{e.diff(q1)}, {e.diff(q2)}}; }
  static ex quadratic(const matrix& p, const matrix& A) {
    return p.transpose().mul(A).mul(p)(0, 0);
  }

  /// G_perp { grad(p'M^-1 p) - M_d M^-1 grad(p'M_d^-1 p) + 2 J2 M_d^-1 p }, G_perp = (1, 0).
  ex kinetic_residual() const {
    const matrix M_inv = M.inverse(), M_d_inv = M_d.inverse();
    const matrix r = gradient(quadratic(p, M_inv))
                         .sub(M_d.mul(M_inv).mul(gradient(quadratic(p, M_d_inv))))
                         .add(J2.mul(M_d_inv).mul(p).mul_scalar(2));
    return r(0, 0);
  }
  /// G_perp { grad V - M_d M^-1 grad V_d }.
  ex potential_residual() const {
    return gradient(V).sub(M_d.mul(M.inverse()).mul(gradient(V_d)))(0, 0);
  }
};

}  // namespace

// ---------------------------------------------------------------- symbolic

TEST_CASE("known zeros are recognized symbolically", "[zero][symbolic]") {
  const ex L2 = pow(L, 2);
  require_symbolic_zero(half(L2 / f()) - L / half(f()));
  require_symbolic_zero(diff(asinh(q1 / L), q1) - 1 / half(f()));
  require_symbolic_zero(r2() * half(f()) * pow(f(), numeric(-3, 2)) - r2() / f());
  require_symbolic_zero(pow(f(), numeric(3, 2)) - f() * half(f()));
  require_symbolic_zero(1 / (x - 1) - 1 / (x + 1) - 2 / (pow(x, 2) - 1));
}

TEST_CASE("radical identities that need the relation s^D = b", "[zero][symbolic]") {
  const ex s = half(f());
  SECTION("a product of conjugates") { require_symbolic_zero((s + q1) * (s - q1) - pow(L, 2)); }
  SECTION("a rationalized denominator") {
    require_symbolic_zero(1 / (s - q1) - (s + q1) / pow(L, 2));
  }
  SECTION("a cube root") {
    const ex c = pow(f(), numeric(1, 3));
    require_symbolic_zero((c - 1) * (pow(c, 2) + c + 1) - f() + 1);
  }
  SECTION("square and cube roots of one base share one symbol") {
    const ex c = pow(f(), numeric(1, 3));
    require_symbolic_zero((s - c) * (s + c) - f() + pow(f(), numeric(2, 3)));
  }
  SECTION("a nested radical") {
    const ex t = half(1 + s);
    require_symbolic_zero((t - 1) * (t + 1) - s);
  }
  SECTION("a common factor inside the base") {
    require_symbolic_zero(half(2 * pow(L, 2) + 2 * pow(q1, 2)) - r2() * s);
  }
  SECTION("constants split into primes") {
    require_symbolic_zero(half(12) - 2 * half(3));
    require_symbolic_zero(half(6) - r2() * half(3));
  }
  SECTION("a rational identity in function atoms") {
    const ex S = sin(q2), C = cos(q2);
    require_symbolic_zero((pow(S, 2) - pow(C, 2)) / (S - C) - S - C);
  }
  SECTION("radicals inside function arguments") {
    require_symbolic_zero(sin(half(pow(L, 2) / f())) - sin(L / s));
  }
}

TEST_CASE("ball and beam matching residuals are zero symbolically, fast",
          "[zero][symbolic][timing]") {
  const BallAndBeam bb;
  const ZeroTester zero = tester();
  const auto start = std::chrono::steady_clock::now();
  const std::vector<ex> residuals = {bb.kinetic_residual(), bb.potential_residual(),
                                     // grad V_d(q*) = 0 at q* = 0
                                     bb.V_d.diff(q1).subs(lst{q1 == 0, q2 == 0}),
                                     bb.V_d.diff(q2).subs(lst{q1 == 0, q2 == 0})};
  for (const ex& residual : residuals) {
    INFO("residual: " << residual);
    const ZeroVerdict verdict = zero.test(residual);
    REQUIRE(verdict.is_zero);
    REQUIRE(verdict.method == ZeroMethod::Symbolic);
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  INFO("seconds: " << seconds);
  REQUIRE(seconds < 0.5);
}

TEST_CASE("a wrong J2 leaves a kinetic residual, with a point", "[zero][symbolic]") {
  BallAndBeam bb;
  bb.j = q1 * p1;  // drops the p2 term
  bb.J2 = matrix{{0, bb.j}, {-bb.j, 0}};
  require_nonzero(bb.kinetic_residual());
}

TEST_CASE("simplify_radicals keeps what it cannot prove", "[zero][symbolic]") {
  using idapbc::simplify_radicals;
  SECTION("sqrt(q1^2) is not q1 for a real q1") {
    const ex e = half(pow(q1, 2)) - q1;
    REQUIRE(simplify_radicals(e).is_equal(e));
  }
  SECTION("positive factors are pulled out, the rest stays under the root") {
    REQUIRE(simplify_radicals(half(pow(L, 2) * pow(q1, 2))).is_equal(L * half(pow(q1, 2))));
    REQUIRE(simplify_radicals(half(pow(L, 2) / f())).is_equal(L * pow(f(), numeric(-1, 2))));
  }
  SECTION("a base that normalizes to zero") {
    const ex hidden_zero = pow(q1 + 1, 2) - pow(q1, 2) - 2 * q1 - 1;
    REQUIRE(simplify_radicals(half(hidden_zero)).is_zero());
    const ex undefined = pow(hidden_zero, numeric(-1, 2));
    REQUIRE(simplify_radicals(undefined).is_equal(undefined));
  }
  SECTION("a complex symbol is not split") {
    const ex e = half(pow(z, 2) * pow(L, 2)) - z * L;
    REQUIRE_FALSE(simplify_radicals(e).is_zero());
  }
  SECTION("a negative base keeps its branch") {
    // sqrt(-L^2 - q1^2) = I*sqrt(L^2 + q1^2), not -sqrt(...) or sqrt(...).
    REQUIRE(simplify_radicals(half(-f()) - I * half(f())).is_zero());
    REQUIRE_FALSE(simplify_radicals(half(-f()) - half(f())).is_zero());
  }
}

TEST_CASE("simplify_radicals preserves values", "[zero][symbolic][random]") {
  const std::vector<ex> cases = {
      half(pow(L, 2) / f()),
      half(pow(q1, 2) * pow(L, 4) / (1 + pow(q2, 2))),
      pow(1 + pow(q1, 2) / pow(L, 2), numeric(-1, 2)) / L,
      half(q1 - 1) * half(q1 + 1) + half(pow(q1, 2) - 1),
      half(-2 * f()) + pow(-f(), numeric(3, 2)) + pow(2 * q1 - 4, numeric(1, 3)),
      (half(1 + half(f())) - q1) / (half(f()) + 1),
      sin(half(9 * pow(L, 2))) + half(12 * x * x + 12),
      pow(numeric(-8, 27) * pow(q1, 3), numeric(2, 3)),
  };
  idapbc::PointSampler sampler({{q1, -1, 1}, {q2, -1, 1}, {L, 0.1, 2}, {x, -1, 1}}, 7);
  for (const ex& e : cases) {
    const ex simplified = idapbc::simplify_radicals(e);
    INFO(e << "  ->  " << simplified);
    for (int i = 0; i < 5; ++i) {
      const std::vector<numeric> c = sampler.next();
      const exmap at{{q1, c[0]}, {q2, c[1]}, {L, c[2]}, {x, c[3]}};
      const long saved = Digits;
      Digits = 50;
      const ex before = e.subs(at).evalf(), after = simplified.subs(at).evalf();
      Digits = saved;
      REQUIRE(abs(ex_to<numeric>(before - after)) <=
              numeric("1e-40") * (1 + abs(ex_to<numeric>(before))));
    }
  }
}

// ---------------------------------------------------------------- numeric

TEST_CASE("known zeros are decided by the certificate", "[zero][numeric]") {
  require_numeric_zero(sin(2 * q2) - 2 * sin(q2) * cos(q2));
  require_numeric_zero(asinh(x) - log(x + half(1 + x * x)));
  require_numeric_zero(atanh(x) - log((1 + x) / (1 - x)) / 2);
  require_numeric_zero(sinh(2 * x) - 2 * sinh(x) * cosh(x));
}

TEST_CASE("points where the residual is complex are redrawn", "[zero][numeric]") {
  // Real for q1 > 0 only; zero there.
  require_numeric_zero(half(q1) * (sin(2 * q2) - 2 * sin(q2) * cos(q2)));
}

TEST_CASE("known nonzeros are rejected with a counterexample", "[zero][numeric]") {
  SECTION("ten percent off") {
    const ZeroVerdict v = require_nonzero(numeric(11, 10) * r2() * half(f()) - r2() * half(f()));
    REQUIRE(v.counterexample.size() == 2);  // q1 and L, in box order
    REQUIRE(v.counterexample[0].first.is_equal(q1));
    REQUIRE(v.counterexample[1].first.is_equal(L));
  }
  SECTION("a float coefficient 1e-10 off") {
    const ex residual = asinh(q1 / L) + asinh(-q1 / L) * numeric("0.9999999999");
    const ZeroVerdict v = require_nonzero(residual);
    REQUIRE(std::abs(v.counterexample_value) < 1e-9);
  }
  SECTION("sqrt(q1^2) - q1 is 2|q1| for q1 < 0") {
    const ex residual = half(pow(q1, 2)) - q1;
    const ZeroVerdict v = require_nonzero(residual);
    REQUIRE(v.simplified.is_equal(residual));
    REQUIRE(v.counterexample.size() == 1);
    const double q = v.counterexample[0].second;
    REQUIRE(q < 0);
    REQUIRE(v.counterexample_value == Approx(-2 * q));
  }
  SECTION("tiny but nonzero") {
    const ZeroVerdict v = require_nonzero(numeric(1, 1000000) * pow(numeric(10), -24) * q1);
    REQUIRE(v.max_relative_residual == Approx(1.0));
    REQUIRE(v.points == 1);
  }
  SECTION("a nonzero constant") {
    const ZeroVerdict v = require_nonzero(r2() - numeric(1414, 1000));
    REQUIRE(v.counterexample.empty());
    REQUIRE(v.counterexample_value == Approx(std::sqrt(2.0) - 1.414));
    REQUIRE(idapbc::describe(v) == "numeric certificate (1 point, 50 digits)");
  }
}

TEST_CASE("a residual complex everywhere is not decided, and not zero", "[zero][numeric]") {
  const ex residual = half(-1 - pow(q1, 2));
  const ZeroVerdict v = tester().test(residual);
  REQUIRE_FALSE(v.is_zero);
  REQUIRE(v.method == ZeroMethod::Numeric);
  REQUIRE(v.points == 0);
  REQUIRE(v.counterexample.empty());
  REQUIRE(v.note ==
          "the residual could be evaluated at only 0 of 24 points (96 drawn; it is undefined or "
          "complex at the others)");
  REQUIRE(idapbc::explain(v) == "not decided: " + text(v.simplified) + ": " + v.note);
}

TEST_CASE("the certificate restores GiNaC::Digits", "[zero][numeric]") {
  const long saved = Digits;
  Digits = 23;
  const ZeroVerdict zero = tester().test(sin(2 * q2) - 2 * sin(q2) * cos(q2));
  const ZeroVerdict nonzero = tester().test(q1);
  const long after = Digits;
  Digits = saved;
  REQUIRE(zero.is_zero);
  REQUIRE_FALSE(nonzero.is_zero);
  REQUIRE(after == 23);
}

TEST_CASE("tolerance and point count are honoured", "[zero][numeric]") {
  const ex tiny = sin(2 * q2) - 2 * sin(q2) * cos(q2) + pow(numeric(10), -45);
  SECTION("below the default tolerance counts as zero") {
    const ZeroVerdict v = tester().test(tiny);
    REQUIRE(v.is_zero);
    REQUIRE(v.max_relative_residual > 1e-47);
  }
  SECTION("a tighter tolerance rejects it") {
    idapbc::ZeroOptions options;
    options.tolerance = 1e-50;
    options.points = 5;
    const ZeroVerdict v = tester(options).test(tiny);
    REQUIRE_FALSE(v.is_zero);
    REQUIRE(v.points == 1);
    REQUIRE(v.counterexample.size() == 1);
    REQUIRE(v.counterexample[0].first.is_equal(q2));
  }
  SECTION("the number of points") {
    idapbc::ZeroOptions options;
    options.points = 7;
    const ZeroVerdict v = tester(options).test(sin(2 * q2) - 2 * sin(q2) * cos(q2));
    REQUIRE(v.is_zero);
    REQUIRE(v.points == 7);
    REQUIRE(idapbc::describe(v) == "numeric certificate (7 points, 50 digits)");
  }
}

// ------------------------------------------------------------ determinism

TEST_CASE("the same seed gives the same points and verdicts", "[zero][determinism]") {
  const std::vector<idapbc::SampleBox> boxes{{q1, -1, 1}, {L, 0.1, 2}};
  SECTION("points") {
    idapbc::PointSampler a(boxes, 42), b(boxes, 42), c(boxes, 43);
    bool any_difference = false;
    for (int i = 0; i < 10; ++i) {
      const std::vector<numeric> pa = a.next(), pb = b.next(), pc = c.next();
      REQUIRE(pa.size() == 2);
      for (std::size_t k = 0; k < pa.size(); ++k) {
        REQUIRE(pa[k] == pb[k]);
        any_difference = any_difference || pa[k] != pc[k];
      }
    }
    REQUIRE(any_difference);
  }
  SECTION("points lie strictly inside their boxes, on the dyadic grid") {
    idapbc::PointSampler sampler(boxes, 1);
    for (int i = 0; i < 200; ++i) {
      const std::vector<numeric> point = sampler.next();
      REQUIRE(point[0] > -1);
      REQUIRE(point[0] < 1);
      REQUIRE(point[1] > idapbc::exact_rational(0.1));
      REQUIRE(point[1] < 2);
      REQUIRE(point[0].is_rational());
    }
  }
  SECTION("verdicts") {
    const ex zero = sin(2 * q2) - 2 * sin(q2) * cos(q2);
    const ex nonzero = half(pow(q1, 2)) - q1 + q2 / 1000;
    for (const ex& residual : {zero, nonzero}) {
      const ZeroVerdict a = tester().test(residual), b = tester().test(residual);
      REQUIRE(a.is_zero == b.is_zero);
      REQUIRE(a.method == b.method);
      REQUIRE(a.simplified.is_equal(b.simplified));
      REQUIRE(a.points == b.points);
      REQUIRE(a.max_relative_residual == b.max_relative_residual);
      REQUIRE(a.counterexample_value == b.counterexample_value);
      REQUIRE(a.counterexample.size() == b.counterexample.size());
      for (std::size_t i = 0; i < a.counterexample.size(); ++i) {
        REQUIRE(a.counterexample[i].first.is_equal(b.counterexample[i].first));
        REQUIRE(a.counterexample[i].second == b.counterexample[i].second);
      }
      REQUIRE(idapbc::explain(a) == idapbc::explain(b));
    }
  }
  SECTION("a different seed gives a different counterexample") {
    idapbc::ZeroOptions other;
    other.seed = 7;
    const ex residual = q1 + q2;
    const ZeroVerdict a = tester().test(residual), b = tester(other).test(residual);
    REQUIRE_FALSE(a.is_zero);
    REQUIRE_FALSE(b.is_zero);
    REQUIRE(a.counterexample[0].second != b.counterexample[0].second);
  }
}

TEST_CASE("exact_rational is exact", "[zero][determinism]") {
  REQUIRE(idapbc::exact_rational(0.5) == numeric(1, 2));
  REQUIRE(idapbc::exact_rational(-3.0) == -3);
  REQUIRE(idapbc::exact_rational(0.1) == numeric(3602879701896397LL) / numeric(2).power(55));
  REQUIRE(idapbc::exact_rational(0.0) == 0);
  REQUIRE_THROWS_WITH(idapbc::exact_rational(std::nan("")), "exact_rational: value is not finite");
}

// ------------------------------------------------------------- positivity

TEST_CASE("is_provably_positive", "[zero][positivity]") {
  struct Case {
    ex e;
    bool positive;
  };
  const std::vector<Case> cases = {
      {L, true},
      {numeric(2), true},
      {numeric(0), false},
      {numeric(-1, 3), false},
      {Pi, true},
      {q1, false},
      {-L, false},
      {pow(q1, 2), false},  // zero at q1 = 0
      {f(), true},          // L^2 + q1^2
      {1 + pow(q1, 2), true},
      {pow(q1, 2) - L, false},
      {half(f()), true},
      {pow(f(), numeric(-3, 2)), true},
      {half(pow(q1, 2)), false},  // |q1|
      {L * (1 + pow(q1, 4)), true},
      {L * q1, false},
      {exp(q1), true},
      {cosh(q1), true},
      {exp(z), false},  // complex argument
      {pow(sin(q2), 2) + L, true},
      {abs(q1) + L, true},
      {pow(z, 2) + 1, false},  // z^2 = -1 for z = I
      {pow(L, q1), true},
      {pow(q1, L), false},
      {1 / (2 + pow(q1, 2) + pow(q2, 4)), true},
  };
  for (const Case& c : cases) {
    INFO(c.e);
    REQUIRE(idapbc::is_provably_positive(c.e) == c.positive);
  }
}

TEST_CASE("is_provably_real and is_provably_nonnegative", "[zero][positivity]") {
  using idapbc::is_provably_nonnegative;
  using idapbc::is_provably_real;
  REQUIRE(is_provably_real(q1 * sin(q2) + asinh(q1 / L)));
  REQUIRE(is_provably_real(half(pow(q1, 2))));
  REQUIRE_FALSE(is_provably_real(half(q1)));
  REQUIRE_FALSE(is_provably_real(z));
  REQUIRE_FALSE(is_provably_real(sin(z)));
  REQUIRE(is_provably_real(log(f())));
  REQUIRE_FALSE(is_provably_real(log(q1)));
  REQUIRE(is_provably_nonnegative(pow(q1, 2)));
  REQUIRE(is_provably_nonnegative(numeric(0)));
  REQUIRE(is_provably_nonnegative(half(pow(q1, 2)) * pow(q2, 4)));
  REQUIRE(is_provably_nonnegative(abs(z)));
  REQUIRE_FALSE(is_provably_nonnegative(pow(z, 2)));
  REQUIRE_FALSE(is_provably_nonnegative(pow(q1, 3)));
}

// --------------------------------------------------------------- magnitude

TEST_CASE("magnitude ignores cancellation", "[zero][numeric]") {
  const exmap at{{q1, numeric(1, 2)}, {q2, numeric(-1, 2)}};
  const auto magnitude = [&](const ex& e) { return idapbc::magnitude(e, at).to_double(); };
  REQUIRE(magnitude(q1 + q2) == Approx(1.0));
  REQUIRE(magnitude(q1 - 2 * q2) == Approx(1.5));
  REQUIRE(magnitude(pow(q1 + q2, 2)) == Approx(1.0));
  REQUIRE(magnitude(pow(q1 + q2, -2)) == Approx(1.0));
  REQUIRE(magnitude(sin(q2)) == Approx(std::sin(0.5)));
  REQUIRE(magnitude(half(q1 + q2)) == Approx(1.0));
  const exmap origin{{q1, 0}};
  REQUIRE(idapbc::magnitude(half(q1), origin).is_zero());
  REQUIRE_THROWS_AS(idapbc::magnitude(pow(q1, -1), origin), pole_error);
}

// ------------------------------------------------------------------ errors

TEST_CASE("bad boxes and options are rejected with a message", "[zero][errors]") {
  using idapbc::SampleBox;
  REQUIRE_THROWS_WITH(ZeroTester({{2 * x, 0, 1}}),
                      "zero test: a sample box needs a symbol, got 2*x");
  REQUIRE_THROWS_WITH(
      ZeroTester({{q1, 1, -1}}),
      "zero test: sample box for q1 must be a finite interval lo < hi, got [1, -1]");
  REQUIRE_THROWS_WITH(
      ZeroTester({{q1, 0, INFINITY}}),
      "zero test: sample box for q1 must be a finite interval lo < hi, got [0, inf]");
  REQUIRE_THROWS_WITH(ZeroTester({{q1, 0, 1}, {q1, 2, 3}}), "zero test: two sample boxes for q1");
  idapbc::ZeroOptions options;
  options.points = 0;
  REQUIRE_THROWS_WITH(ZeroTester({}, options), "zero test: expected points >= 1, got 0");
  options = {};
  options.digits = 0;
  REQUIRE_THROWS_WITH(ZeroTester({}, options), "zero test: expected digits >= 1, got 0");
  options = {};
  options.tolerance = -1;
  REQUIRE_THROWS_WITH(ZeroTester({}, options), "zero test: expected tolerance >= 0, got -1");
}

TEST_CASE("a residual with a symbol that has no box is rejected", "[zero][errors]") {
  const ZeroTester zero({{q1, -1, 1}});
  REQUIRE_THROWS_WITH(zero.test(q1 * p1 + p2 * p2), "zero test: no sample box for p1, p2");
  REQUIRE(zero.test(q1 - q1).is_zero);
}

// ----------------------------------------------------------------- reports

TEST_CASE("describe and explain", "[zero][report]") {
  ZeroVerdict v;
  v.is_zero = true;
  v.method = ZeroMethod::Symbolic;
  v.simplified = 0;
  REQUIRE(idapbc::describe(v) == "symbolic");
  REQUIRE(idapbc::explain(v) == "zero (symbolic)");

  v.method = ZeroMethod::Numeric;
  v.points = 24;
  v.digits = 50;
  v.max_relative_residual = 3.2e-51;
  REQUIRE(idapbc::describe(v) == "numeric certificate (24 points, 50 digits)");
  REQUIRE(idapbc::explain(v) ==
          "zero (numeric certificate (24 points, 50 digits), max relative residual 3.2e-51)");

  v.is_zero = false;
  v.points = 2;
  v.simplified = half(pow(q1, 2));
  v.counterexample = {{q1, -0.375}, {L, 0.5}};
  v.counterexample_value = 0.375;
  REQUIRE(idapbc::explain(v) ==
          "not zero: sqrt(q1^2) = 0.375 at q1 = -0.375, L = 0.5 "
          "(numeric certificate (2 points, 50 digits))");
}

// ------------------------------------------- issue 2: radicals, asinh, acosh

namespace {

const realsymbol Lr("Lr");  // a length NOT declared positive
const realsymbol y("y");    // acosh's domain: y > 1

/// tester()'s boxes plus Lr in (-2, 2) and y in (1.1, 4).
ZeroTester wide_tester(idapbc::ZeroOptions options = {}) {
  return ZeroTester({{q1, -1, 1},
                     {q2, -1.5, 1.5},
                     {p1, -2, 2},
                     {p2, -2, 2},
                     {L, 0.1, 2},
                     {g, 1, 10},
                     {kp, 0.5, 2},
                     {x, -0.9, 0.9},
                     {Lr, -2, 2},
                     {y, 1.1, 4}},
                    options);
}

/// Zero by either method, reported as the tester found it.
void require_zero(const ex& residual) {
  INFO("residual: " << residual);
  const ZeroVerdict v = wide_tester().test(residual);
  INFO("verdict: " << idapbc::explain(v));
  REQUIRE(v.is_zero);
  REQUIRE(v.note.empty());
  if (v.method == ZeroMethod::Numeric) REQUIRE(v.max_relative_residual < 1e-40);
}

/// Not zero, with a counterexample that really is one.
ZeroVerdict require_wide_nonzero(const ex& residual) {
  INFO("residual: " << residual);
  const ZeroVerdict v = wide_tester().test(residual);
  INFO("verdict: " << idapbc::explain(v));
  REQUIRE_FALSE(v.is_zero);
  REQUIRE(v.note.empty());
  REQUIRE(v.counterexample_value != 0);
  REQUIRE(value_at(residual, point_of(v)) == Approx(v.counterexample_value).epsilon(1e-9));
  return v;
}

}  // namespace

TEST_CASE("the positivity of L is what makes the radical identity true", "[zero][symbolic]") {
  // With L declared positive: zero, symbolically (the simplifier pulls L
  // out of the root).
  require_symbolic_zero(half(pow(L, 2) / f()) - L / half(f()));
  // With a real Lr of either sign, sqrt(Lr^2/(Lr^2+q1^2)) = |Lr|/sqrt(...):
  // the same expression is 2|Lr|/sqrt(...) for Lr < 0, and the
  // counterexample lies there.
  const ex fr = pow(Lr, 2) + pow(q1, 2);
  const ZeroVerdict v = require_wide_nonzero(half(pow(Lr, 2) / fr) - Lr / half(fr));
  bool negative_Lr = false;
  for (const auto& [symbol, value] : v.counterexample)
    if (symbol.is_equal(Lr)) negative_Lr = value < 0;
  REQUIRE(negative_Lr);
}

TEST_CASE("inverse hyperbolic identities are recognized", "[zero][numeric]") {
  SECTION("as logarithms") {
    require_zero(asinh(x) - log(x + half(pow(x, 2) + 1)));
    require_zero(asinh(q1 / L) - log((q1 + half(f())) / L));
    require_zero(acosh(y) - log(y + half(pow(y, 2) - 1)));
    require_zero(atanh(x) - log((1 + x) / (1 - x)) / 2);
    require_zero(atanh(x) - asinh(x / half(1 - pow(x, 2))));
  }
  SECTION("derivatives") {
    require_zero(diff(asinh(x), x) - 1 / half(pow(x, 2) + 1));
    require_zero(diff(acosh(y), y) - 1 / half(pow(y, 2) - 1));
    require_zero(diff(atanh(x), x) - 1 / (1 - pow(x, 2)));
    // d/dq1 asinh(q1/L) = 1/sqrt(L^2 + q1^2), the step that makes the ball
    // and beam's V_d solve its potential PDE.
    require_zero(diff(asinh(q1 / L), q1) - 1 / half(f()));
    const BallAndBeam bb;
    require_zero(diff(bb.V_d, q1) +
                 kp * (q2 - asinh(q1 / L) / r2()) / (r2() * half(f())));
    // The derivative of the log form agrees with that of asinh.
    require_zero(diff(log(x + half(pow(x, 2) + 1)), x) - diff(asinh(x), x));
  }
}

TEST_CASE("inverse hyperbolic near-identities are rejected", "[zero][numeric]") {
  SECTION("a sign inside the logarithm: 2 asinh(x)") {
    const ZeroVerdict v = require_wide_nonzero(asinh(x) - log(-x + half(pow(x, 2) + 1)));
    const double at = v.counterexample.at(0).second;
    REQUIRE(v.counterexample_value == Approx(2 * std::asinh(at)));
  }
  SECTION("the other branch of acosh") {
    require_wide_nonzero(acosh(y) - log(y - half(pow(y, 2) - 1)));
  }
  SECTION("atanh without its factor 1/2") {
    require_wide_nonzero(atanh(x) - log((1 + x) / (1 - x)));
  }
  SECTION("a wrong derivative") {
    require_wide_nonzero(diff(asinh(x), x) - 1 / half(1 - pow(x, 2)));
  }
  SECTION("the ball and beam's potential residual with the asinh sign flipped") {
    BallAndBeam bb;
    REQUIRE(wide_tester().test(bb.potential_residual()).is_zero);
    bb.V_d = g * (1 - cos(q2)) + kp / 2 * pow(q2 + asinh(q1 / L) / r2(), 2);
    require_wide_nonzero(bb.potential_residual());
  }
}

TEST_CASE("certificates on radicals and asinh are deterministic for a fixed seed",
          "[zero][determinism]") {
  const std::vector<ex> residuals = {
      asinh(q1 / L) - log((q1 + half(f())) / L),                 // zero
      asinh(x) - log(-x + half(pow(x, 2) + 1)),                   // not zero
      half(pow(Lr, 2) / (pow(Lr, 2) + pow(q1, 2))) - Lr / half(pow(Lr, 2) + pow(q1, 2))};
  for (const ex& residual : residuals) {
    INFO(residual);
    const ZeroVerdict a = wide_tester().test(residual), b = wide_tester().test(residual);
    REQUIRE(idapbc::explain(a) == idapbc::explain(b));
    REQUIRE(a.max_relative_residual == b.max_relative_residual);
    REQUIRE(a.counterexample_value == b.counterexample_value);
  }
  // Another seed decides the same way, at other points.
  idapbc::ZeroOptions other;
  other.seed = 12345;
  const ZeroVerdict a = wide_tester().test(residuals[1]);
  const ZeroVerdict b = wide_tester(other).test(residuals[1]);
  REQUIRE_FALSE(b.is_zero);
  REQUIRE(a.counterexample.at(0).second != b.counterexample.at(0).second);
  REQUIRE(wide_tester(other).test(residuals[0]).is_zero);
}

TEST_CASE("missing boxes are named in alphabetical order, on every run", "[zero][errors]") {
  // Regression: the names came in GiNaC's ex_is_less order, which follows a
  // hash seeded by an address and so changed between runs ("p2, p1").
  const realsymbol zz("zz"), mm("mm"), aa("aa");
  const ZeroTester zero({{q1, -1, 1}});
  REQUIRE_THROWS_WITH(zero.test(zz * q1 + mm + aa * aa), "zero test: no sample box for aa, mm, zz");
}

TEST_CASE("sin^2 + cos^2 = 1 is used symbolically", "[zero][symbolic][trig]") {
  const ZeroTester t = tester();
  const ex s = sin(q2), c = cos(q2);
  for (const ex& zero : {pow(s, 2) + pow(c, 2) - 1, pow(s, 4) - pow(c, 4) - pow(s, 2) + pow(c, 2),
                         (s * s + c * c) / (1 + q1 * q1) - 1 / (1 + q1 * q1),
                         pow(s, 3) * c + s * pow(c, 3) - s * c,
                         // G = (-sin, cos)^T: G^T G = 1 must reach the projector.
                         (pow(s, 2) + pow(c, 2)) * p1 / (c * c * (s * s + c * c)) - p1 / (c * c)}) {
    INFO(zero);
    const ZeroVerdict v = t.test(zero);
    CHECK(v.is_zero);
    CHECK(v.method == ZeroMethod::Symbolic);
  }
  // Not an identity: the rewriting must not manufacture zeros.
  const ZeroVerdict wrong = t.test(pow(s, 2) - pow(c, 2));
  CHECK_FALSE(wrong.is_zero);
  CHECK_FALSE(t.test(pow(s, 3) + pow(c, 3) - 1).is_zero);
}

TEST_CASE("an exponential of an exponential is not evaluated where it would need terabytes",
          "[zero][numeric][regression]") {
  // exp(10^13 q1) is exactly representable for CLN, and exp of it would be
  // allocated in full (a 134 TB request under the address sanitizer, issue
  // 12): such points count as undefined, and the verdict says so.
  const ex huge = exp(exp(numeric(10000000000000) * q1)) - 1;
  const ZeroVerdict v = tester().test(huge);
  CHECK_FALSE(v.is_zero);
  CHECK_THAT(v.note, Catch::Contains("could be evaluated at only 0 of 24 points"));
  // A moderate exponential is still evaluated.
  const ZeroVerdict fine = tester().test(exp(exp(q1)) - exp(exp(q1)) * (sin(q1) * sin(q1) + cos(q1) * cos(q1)));
  CHECK(fine.is_zero);
}
