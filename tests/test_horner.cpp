// The nested (Horner) form of emit/horner.hpp: exact strings for the rules,
// equality with the input at random points, and fewer operations in the
// printed code of an expanded polynomial.
#include <catch2/catch.hpp>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "emit/expression_printer.hpp"
#include "emit/horner.hpp"
#include "straight_line_reading.hpp"

using namespace idapbc;
using namespace emit_test;
using GiNaC::ex;
using GiNaC::numeric;

namespace {

ex nested(const ex& e) { return horner_form({e}, Language::Cpp, names()).front(); }
std::string cpp(const ex& e) { return print_expression(e, Language::Cpp, names()); }

/// Arithmetic operators in printed code: what the nested form saves.
long operations(const std::string& code) {
  return std::count_if(code.begin(), code.end(), [](char ch) { return ch == '*' || ch == '+' || ch == '/'; }) +
         static_cast<long>(std::count(code.begin(), code.end(), '-'));
}

bool equal_at_random_points(const ex& e, const ex& f) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.5, 2.0);
  for (int n = 0; n < 20; ++n) {
    GiNaC::exmap point;
    for (const GiNaC::symbol& s : {a, b, c, x, y}) point[s] = u(rng);
    const double want = GiNaC::ex_to<numeric>(e.subs(point).evalf()).to_double();
    const double got = GiNaC::ex_to<numeric>(f.subs(point).evalf()).to_double();
    if (std::abs(got - want) > 1e-13 * std::max(1.0, std::abs(want))) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("the factor shared by most terms is taken out, recursively", "[horner]") {
  CHECK(cpp(nested(a * b * x + a * c + y)) == "a*(b*x + c) + y");
  CHECK(cpp(nested(pow(x, 3) * y + x * c + a)) == "(c + x*x*y)*x + a");
  // a polynomial in x: nested all the way down.
  CHECK(cpp(nested(pow(x, 3) + 2 * pow(x, 2) + 3 * x + 4)) == "x*(x*(x + 2.0) + 3.0) + 4.0");
  // Numbers stay with their terms; exact constants are taken out.
  CHECK(cpp(nested(2 * a + 2 * b)) == "2.0*a + 2.0*b");
  CHECK(cpp(nested(sqrt(ex(2)) * a + sqrt(ex(2)) * b)) == "1.4142135623730951*(a + b)");
  // Nothing shared: unchanged.
  CHECK(cpp(nested(a * b + c * x)) == "a*b + c*x");
}

TEST_CASE("sums inside powers, calls and denominators are nested too", "[horner]") {
  const ex d = a * sqrt(x) + b * sqrt(x);  // = (a + b)*sqrt(x)
  CHECK(cpp(nested(c / d)) == "c/((a + b)*std::sqrt(x))");
  CHECK(cpp(nested(sin(a * x + a * y))) == "std::sin(a*(x + y))");
}

TEST_CASE("the nested form is equal to the input and cheaper", "[horner]") {
  const ex e = expand(pow(a + b * x + c * y, 4) * (x - y) + sin(x) * pow(a + x, 3));
  const ex n = nested(e);
  CHECK(equal_at_random_points(e, n));
  INFO(cpp(e) << "\n  nested: " << cpp(n));
  // 142 operations instead of 263.
  CHECK(operations(cpp(n)) * 10 < operations(cpp(e)) * 6);
}

TEST_CASE("the nested form is deterministic", "[horner][determinism]") {
  const ex e1 = a * b * x + a * b * y + c * x * y + a * c;
  const ex e2 = c * a + y * x * c + y * b * a + x * b * a;
  const std::string first = cpp(nested(e1));
  CHECK(first == cpp(nested(e2)));
  for (int i = 0; i < 3; ++i) CHECK(cpp(horner_form({e1, e2}, Language::Cpp, names())[1]) == first);
}
