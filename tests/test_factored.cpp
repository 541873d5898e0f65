// Denominators kept factored (emit/factored_denominators.hpp) and negative
// powers from one reciprocal (emit/shared_reciprocals.hpp): the rewritten
// expressions and the printed code compute the same values as the input
// (read back with GiNaC's parser), need fewer operations or divisions, and
// print the same whatever order GiNaC keeps terms in.
#include <catch2/catch.hpp>

#include <random>
#include <string>
#include <vector>

#include "emit/common_numbers.hpp"
#include "emit/expression_printer.hpp"
#include "emit/factored_denominators.hpp"
#include "emit/horner.hpp"
#include "emit/shared_reciprocals.hpp"
#include "emit/straight_line.hpp"
#include "straight_line_reading.hpp"

using namespace idapbc;
using namespace emit_test;
using GiNaC::ex;
using GiNaC::numeric;

namespace {

std::vector<ex> factored(const std::vector<ex>& e) {
  return factor_denominators(e, Language::Cpp, names());
}

long operations(const std::vector<ex>& e) {
  return count_operations(horner_form(e, Language::Cpp, names()));
}

/// The code computes what `want` says, to 1e-12 (seed 11).
bool same_values(const std::vector<ex>& got, const std::vector<ex>& want) {
  return emit_test::same_values(got, want, 1e-12, 11);
}

// D = x^2 + y^2 and s = sqrt(D), as the ball and beam's u_es has them:
// (A*D^2 + B*D*s + C)/D^(3/2), handed over expanded in x and y.
const ex D = x * x + y * y;
const ex s = sqrt(D);
const ex A = a * sin(b) + c, B = a * x, C = b * c * y;
const ex expanded_fraction = (A * pow(D, 2) + B * D * s + C).expand() * pow(D, numeric(-3, 2));

}  // namespace

TEST_CASE("an expanded fraction is written in powers of its denominator", "[factored]") {
  const std::vector<ex> in = {expanded_fraction};
  const std::vector<ex> out = factored(in);
  INFO(out[0]);
  CHECK(same_values(out, in));
  // A*s + B + C/D^(3/2): each coefficient alone, no power of D expanded.
  CHECK(operations(out) < operations(in));
  CHECK(operations(out) <= operations({A * s + B + C * pow(D, numeric(-3, 2))}));
}

TEST_CASE("an expanded denominator is factored first", "[factored]") {
  // s*x^2 + s*y^2 is s*D: the fraction is over D^(3/2), as above.
  const ex numerator = (A * pow(D, 2) + B * D * s + C).expand();
  const std::vector<ex> in = {numerator / (s * x * x + s * y * y) + a};
  const std::vector<ex> out = factored(in);
  INFO(out[0]);
  CHECK(same_values(out, in));
  CHECK(operations(out) < operations(in));
}

TEST_CASE("nothing is rewritten where it does not save operations", "[factored]") {
  const std::vector<ex> in = {a / (x + y), (a + b) / (x + y), a * b + c, sin(x) / (x * x + y)};
  const std::vector<ex> out = factored(in);
  for (std::size_t i = 0; i < in.size(); ++i) CHECK(out[i].is_equal(in[i]));
}

TEST_CASE("the rewriting is deterministic", "[factored]") {
  const std::string first =
      print_expression(factored({expanded_fraction})[0], Language::Cpp, names());
  for (int i = 0; i < 3; ++i)
    CHECK(print_expression(factored({expanded_fraction})[0], Language::Cpp, names()) == first);
}

TEST_CASE("every negative power of a sum comes from one reciprocal", "[factored]") {
  const std::vector<ex> in = {a / D, b * pow(D, -2), c * pow(D, numeric(-1, 2)),
                              x * pow(D, numeric(-3, 2)), y * s};
  const StraightLine code =
      straight_line(share_reciprocals(in, Language::Cpp, names()), Language::Cpp, names());
  const std::string text = all_text(code);
  INFO(text);
  CHECK(count(text, "/") == 1);
  CHECK(count(text, "std::sqrt(") == 1);
  CHECK(same_values(read_back(code), in));
  // Without sharing: one division per exponent.
  CHECK(count(all_text(straight_line(in, Language::Cpp, names())), "/") >= 4);
  // In C, float: the literal is 1.0f.
  const StraightLine f =
      straight_line(share_reciprocals(in, Language::CFloat, names()), Language::CFloat, names());
  CHECK(count(all_text(f), "1.0f/") == 1);
}

TEST_CASE("a sum under one negative exponent, and symbols, keep their divisions", "[factored]") {
  const std::vector<ex> in = {a / D, b / D, c / (x * y), c * pow(x, -2)};
  const std::vector<ex> out = share_reciprocals(in, Language::Cpp, names());
  for (std::size_t i = 0; i < in.size(); ++i) CHECK(out[i].is_equal(in[i]));
}

namespace {

/// The code render_function() prints for fractions over x - y (an integer
/// power, so GiNaC keeps x - y or -(y - x) by its order of terms) and over
/// sqrt(x^2 + y), with symbols created after `shift` others: a symbol's hash
/// follows its serial number, and GiNaC orders terms by hash, as it does by
/// the addresses at which the libraries load in a run.
std::string printed_after(int shift) {
  for (int i = 0; i < shift; ++i) GiNaC::symbol unused;
  const GiNaC::symbol p("a"), q("b"), u("x"), v("y");
  const NameTable table = {{p, "a"}, {q, "b"}, {u, "x"}, {v, "y"}};
  const ex d = u - v, r = sqrt(u * u + v);
  const ex n = (p * u - q) * (u * u + v);
  const std::vector<ex> in = {p / d + q * pow(d, -2) + u * pow(d, -3), (n * n).expand() / (r * d),
                              pow(r, -3) * (n * r + p).expand() + q / r,
                              numeric(1, 2) * p * u - numeric(1, 2) * q * v + 3 * u * v - 3 * p,
                              // GiNaC gives u - v and p - v the sign of their first term, and
                              // the 1/2 of each product the rest.
                              numeric(1, 2) * p * (u - v) - numeric(1, 2) * q * (p - v) * u + v,
                              // A sum that is a factor: GiNaC hands over it or its negative.
                              u * (2 * p * q - 2 * v * u + sin(v))};
  const std::vector<ex> rewritten = take_out_numbers(
      share_reciprocals(
          horner_form(factor_denominators(in, Language::Cpp, table), Language::Cpp, table),
          Language::Cpp, table),
      Language::Cpp, table);
  return all_text(straight_line(rewritten, Language::Cpp, table));
}

}  // namespace

TEST_CASE("the passes print the same code whatever order GiNaC keeps terms in", "[factored]") {
  const std::string first = printed_after(0);
  INFO(first);
  // One reciprocal of x - y for its three powers, one of x^2 + y.
  CHECK(count(first, "1.0/") == 2);
  CHECK(count(first, "0.5*(") == 2);
  CHECK(count(first, "2.0*(") == 1);
  for (int shift = 1; shift <= 40; ++shift) {
    INFO("symbols created after " << shift << " others");
    CHECK(printed_after(shift) == first);
  }
}

TEST_CASE("a number that terms of a sum share is multiplied once", "[factored][numbers]") {
  const std::vector<ex> in = {numeric(1, 2) * a * b - numeric(1, 2) * c * x + y,
                              2 * a + 2 * b * sin(x) - 2 + 3 * c, 2 * a + 3 * b, a * b + c,
                              x * (numeric(1, 2) * a - numeric(1, 2) * b)};
  const std::vector<ex> out = take_out_numbers(in, Language::Cpp, names());
  CHECK(same_values(out, in));
  const StraightLine code = straight_line(out, Language::Cpp, names());
  INFO(all_text(code));
  CHECK(print_expression(out[0], Language::Cpp, names()) == "0.5*(a*b - c*x) + y");
  CHECK(print_expression(out[1], Language::Cpp, names()) ==
        "2.0*(a + b*std::sin(x) - 1.0) + 3.0*c");
  CHECK(same_values(read_back(code), in));
  // No number shared: as it was. In a product, GiNaC has taken it out already.
  for (std::size_t i = 2; i < in.size(); ++i) CHECK(out[i].is_equal(in[i]));
  // Float C: the number is a float literal.
  CHECK(print_expression(out[0], Language::CFloat, names()) == "0.5f*(a*b - c*x) + y");
}

namespace {

/// A random sum of products over a, b, c, x, y: numbers that terms may
/// share, sums as factors, integer and half-integer powers of sums as
/// denominators, and calls, as the symbolic core hands laws over.
ex random_expression(std::mt19937_64& rng) {
  const std::vector<ex> numbers = {1, -1, numeric(1, 2), numeric(-1, 2), 2, -2, 3, numeric(3, 4)};
  const std::vector<ex> atoms = {a, b, c, x, y, sin(x), sqrt(x * x + y)};
  const std::vector<ex> denominators = {x - y, x * x + y, y - x + a, pow(x * x + y, numeric(1, 2)),
                                        pow(x * x + y, numeric(3, 2))};
  const auto pick = [&rng](const std::vector<ex>& from) {
    return from[std::uniform_int_distribution<std::size_t>(0, from.size() - 1)(rng)];
  };
  const auto between = [&rng](int lo, int hi) {
    return std::uniform_int_distribution<int>(lo, hi)(rng);
  };
  ex sum = 0;
  for (int t = between(1, 6); t > 0; --t) {
    ex term = pick(numbers);
    for (int f = between(0, 3); f > 0; --f) term *= pick(atoms);
    if (between(0, 2) == 0) term *= pick(atoms) - pick(atoms) + pick(numbers);  // a sum factor
    if (between(0, 1) == 0) term *= pow(pick(denominators), -between(1, 3));
    sum += term;
  }
  return between(0, 1) == 0 ? sum.expand() : sum;
}

}  // namespace

TEST_CASE("the passes keep the value of random expressions", "[factored]") {
  std::mt19937_64 rng(2026);
  std::vector<ex> in;
  for (int i = 0; i < 300; ++i) in.push_back(random_expression(rng));
  const std::vector<ex> rewritten = take_out_numbers(
      share_reciprocals(
          horner_form(factor_denominators(in, Language::Cpp, names()), Language::Cpp, names()),
          Language::Cpp, names()),
      Language::Cpp, names());
  const std::vector<ex> back = read_back(straight_line(rewritten, Language::Cpp, names()));
  REQUIRE(back.size() == in.size());
  // x in [0.5, 1] and y in [1.5, 2]: every denominator is away from zero.
  std::uniform_real_distribution<double> u(0.5, 1.0);
  for (int n = 0; n < 5; ++n) {
    const GiNaC::exmap point = {
        {a, u(rng)}, {b, u(rng)}, {c, u(rng)}, {x, u(rng)}, {y, 1 + u(rng)}};
    for (std::size_t i = 0; i < in.size(); ++i) {
      const double want = GiNaC::ex_to<numeric>(in[i].subs(point).evalf()).to_double();
      const double got = GiNaC::ex_to<numeric>(back[i].subs(point).evalf()).to_double();
      INFO(in[i] << "\nrewritten: " << rewritten[i]);
      CHECK(got == Approx(want).epsilon(1e-9).margin(1e-9));
    }
  }
}
