// The expression printer (emit/expression_printer.hpp): one exact string per
// construct, in C++, C99 and the plain-text Math language of reports, and the
// double literals it writes parse back to the same double.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

#include "emit/codegen_error.hpp"
#include "emit/exact_constant.hpp"
#include "emit/expression_printer.hpp"
#include "emit/number_literal.hpp"

using namespace idapbc;
using GiNaC::ex;
using GiNaC::numeric;

// A function GiNaC knows nothing about (no derivative, no numeric value).
DECLARE_FUNCTION_1P(idapbc_test_abstract)
REGISTER_FUNCTION(idapbc_test_abstract, dummy())

namespace {

// Symbols named like the code that reads them, so the expected strings read
// as the expressions they come from.
const GiNaC::symbol a("a"), b("b"), c("c"), x("x"), y("y");

const NameTable& names() {
  static const NameTable table = {{a, "a"}, {b, "b"}, {c, "c"}, {x, "x"}, {y, "y"}};
  return table;
}

std::string cpp(const ex& e) { return print_expression(e, Language::Cpp, names()); }
std::string c99(const ex& e) { return print_expression(e, Language::C, names()); }
std::string math(const ex& e) { return print_expression(e, Language::Math, names()); }

/// The double that the printed text of the exact constant `e` denotes.
double parsed_back(const ex& e) {
  const std::string text = cpp(e);
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  INFO("printed: " << text);
  REQUIRE(*end == '\0');  // one literal, nothing else
  return value;
}

}  // namespace

TEST_CASE("small integer powers are repeated multiplication", "[printer][power]") {
  CHECK(cpp(pow(x, 2)) == "x*x");
  CHECK(cpp(pow(x, 3)) == "x*x*x");
  CHECK(cpp(pow(x, 4)) == "x*x*x*x");
  CHECK(cpp(pow(x, 5)) == "std::pow(x, 5)");
  CHECK(c99(pow(x, 7)) == "pow(x, 7)");
  // A parenthesized base is repeated as a whole.
  CHECK(cpp(pow(x + y, 2)) == "(x + y)*(x + y)");
  // A float exponent written in a spec is still an integer power, never pow(x, 2.0).
  CHECK(cpp(pow(x, numeric(2.0))) == "x*x");
}

TEST_CASE("half-integer powers use sqrt", "[printer][power]") {
  CHECK(cpp(sqrt(x)) == "std::sqrt(x)");
  CHECK(cpp(pow(x, numeric(1, 2))) == "std::sqrt(x)");
  CHECK(cpp(pow(x, numeric(3, 2))) == "x*std::sqrt(x)");
  CHECK(cpp(pow(x, numeric(5, 2))) == "x*x*std::sqrt(x)");
  CHECK(cpp(pow(x * x + y, numeric(3, 2))) == "(x*x + y)*std::sqrt(x*x + y)");
  CHECK(c99(pow(x, numeric(3, 2))) == "x*sqrt(x)");
  CHECK(cpp(pow(x, numeric(1, 3))) == "std::cbrt(x)");
  // Any other exponent: pow with a folded literal.
  CHECK(cpp(pow(x, numeric(2, 3))) == "std::pow(x, 0.6666666666666666)");
  CHECK(cpp(pow(x, y)) == "std::pow(x, y)");
}

TEST_CASE("negative powers print as fractions", "[printer][power]") {
  CHECK(cpp(1 / x) == "1.0/x");
  CHECK(cpp(pow(x, -2)) == "1.0/(x*x)");
  CHECK(cpp(pow(x, numeric(-1, 2))) == "1.0/std::sqrt(x)");
  CHECK(cpp(pow(x, numeric(-3, 2))) == "1.0/(x*std::sqrt(x))");
  CHECK(cpp(a / b) == "a/b");
  CHECK(cpp(a / (b * c)) == "a/(b*c)");
  CHECK(cpp(a * b / pow(c, 2)) == "a*b/(c*c)");
  CHECK(cpp(a / (b + c)) == "a/(b + c)");
  CHECK(cpp(2 * a / b) == "2.0*a/b");
  CHECK(cpp(-a / b) == "-a/b");
}

TEST_CASE("sums print positive terms first and negative terms as subtraction",
          "[printer][sum]") {
  CHECK(cpp(a + b) == "a + b");
  CHECK(cpp(a - b) == "a - b");
  CHECK(cpp(b - a) == "b - a");
  CHECK(cpp(-a - b) == "-a - b");
  CHECK(cpp(-a) == "-a");
  CHECK(cpp(-a * b) == "-a*b");
  CHECK(cpp(a - 2 * b) == "a - 2.0*b");
  CHECK(cpp(a + 1) == "a + 1.0");
  CHECK(cpp(a - 1) == "a - 1.0");
  CHECK(cpp(1 - a) == "-a + 1.0");
  // The exact part of a sum is one literal.
  CHECK(cpp(a + sqrt(ex(2)) + numeric(1, 2)) == "a + 1.9142135623730951");
}

TEST_CASE("parentheses follow precedence, and only where needed", "[printer][precedence]") {
  CHECK(cpp((a + b) * c) == "(a + b)*c");
  CHECK(cpp(c * (a - b)) == "(a - b)*c");
  CHECK(cpp(a * (b + c) + x) == "a*(b + c) + x");
  CHECK(cpp(a - (b - c) * x) == "a - (b - c)*x");
  CHECK(cpp(a / (b - c)) == "a/(b - c)");
  CHECK(cpp((a + b) / c) == "(a + b)/c");
  CHECK(cpp(-(a + b) * c) == "-(a + b)*c");
  CHECK(cpp(a * b * c) == "a*b*c");
  CHECK(cpp(sin(a + b) * c) == "c*std::sin(a + b)");
  CHECK(cpp(a - pow(b, 2)) == "a - b*b");
}

TEST_CASE("the sign of a sum factor is canonical, whatever GiNaC stored", "[printer][sum]") {
  // (b - a)*c and -(a - b)*c are the same expression; GiNaC may hold either
  // depending on hash values, the printer prints one text for both.
  CHECK(cpp((b - a) * c) == cpp(-(a - b) * c));
  CHECK(cpp(pow(b - a, 3)) == cpp(-pow(a - b, 3)));
  CHECK(cpp(pow(b - a, 2)) == cpp(pow(a - b, 2)));
}

TEST_CASE("function calls in C++, C99 and Math", "[printer][call]") {
  CHECK(cpp(sin(x)) == "std::sin(x)");
  CHECK(cpp(cos(x) * sin(y)) == "std::cos(x)*std::sin(y)");
  CHECK(cpp(asinh(x / a)) == "std::asinh(x/a)");
  CHECK(cpp(atan2(y, x)) == "std::atan2(y, x)");
  CHECK(cpp(exp(-x)) == "std::exp(-x)");
  CHECK(cpp(abs(x)) == "std::abs(x)");
  CHECK(c99(sin(x)) == "sin(x)");
  CHECK(c99(asinh(x / a)) == "asinh(x/a)");
  CHECK(c99(abs(x)) == "fabs(x)");
  CHECK(c99(sqrt(x + y)) == "sqrt(x + y)");
  CHECK(math(sin(x)) == "sin(x)");
  CHECK(math(abs(x)) == "abs(x)");
}

TEST_CASE("exact constants fold to one correctly rounded literal", "[printer][constant]") {
  CHECK(cpp(ex(2)) == "2.0");
  CHECK(cpp(ex(-3)) == "-3.0");
  CHECK(cpp(numeric(1, 3)) == "0.3333333333333333");
  CHECK(cpp(sqrt(ex(2))) == "1.4142135623730951");
  CHECK(cpp(GiNaC::Pi) == "3.141592653589793");
  CHECK(cpp(sqrt(ex(2)) * GiNaC::Pi) == "4.442882938158366");
  CHECK(cpp(sqrt(ex(2)) * x) == "1.4142135623730951*x");
  CHECK(cpp(x / 3) == "0.3333333333333333*x");
  CHECK(cpp(x / sqrt(ex(2))) == "0.7071067811865476*x");
  CHECK(cpp(sin(GiNaC::Pi / 7)) == "0.4338837391175581");
  CHECK(cpp(numeric(1, 10)) == "0.1");
  CHECK(cpp(pow(numeric(10), -300)) == "1e-300");
}

TEST_CASE("printed constants parse back to the same double", "[printer][constant]") {
  CHECK(parsed_back(numeric(1, 10)) == 0.1);
  CHECK(parsed_back(numeric(1, 3)) == 1.0 / 3.0);
  CHECK(parsed_back(numeric(2, 3)) == 2.0 / 3.0);
  CHECK(parsed_back(pow(numeric(10), -300)) == 1e-300);
  CHECK(parsed_back(sqrt(ex(2))) == std::sqrt(2.0));  // IEEE sqrt is correctly rounded
  CHECK(parsed_back(GiNaC::Pi) == 3.141592653589793238462643383279502884);
  CHECK(parsed_back(numeric(602214076) * pow(numeric(10), 15)) == 6.02214076e23);
  // format_double on its own: every double round-trips, including the extremes.
  for (const double v : {0.1, 1.0 / 3.0, 1e-300, std::sqrt(2.0), -0.0, 5e-324,
                         std::numeric_limits<double>::max(), 123456789012345678.0}) {
    const std::string text = format_double(v);
    INFO(text);
    CHECK(std::strtod(text.c_str(), nullptr) == v);
    CHECK(std::signbit(std::strtod(text.c_str(), nullptr)) == std::signbit(v));
    CHECK(text.find_first_of(".e") != std::string::npos);  // a double literal, never an int
  }
  CHECK(format_double(2.0) == "2.0");
  CHECK(format_double(-0.0) == "-0.0");
  CHECK(format_double(1e-300) == "1e-300");
  CHECK(format_double(6.02214076e23) == "6.02214076e+23");
}

TEST_CASE("constants that are not a finite real double are errors", "[printer][constant]") {
  CHECK_THROWS_AS(cpp(pow(numeric(10), 400)), CodegenError);
  CHECK_THROWS_AS(cpp(pow(numeric(10), -400)), CodegenError);
  CHECK_THROWS_AS(cpp(GiNaC::I), CodegenError);
  CHECK_THROWS_AS(format_double(std::numeric_limits<double>::infinity()), CodegenError);
  CHECK_THROWS_AS(format_double(std::nan("")), CodegenError);
}

TEST_CASE("the Math language keeps exact constants and writes powers with ^", "[printer][math]") {
  CHECK(math(pow(x, 2)) == "x^2");
  CHECK(math(pow(x, 5)) == "x^5");
  CHECK(math(sqrt(x)) == "sqrt(x)");
  CHECK(math(pow(x, numeric(3, 2))) == "x*sqrt(x)");
  CHECK(math(pow(x, numeric(2, 3))) == "x^(2/3)");
  CHECK(math(sqrt(ex(2)) * x) == "sqrt(2)*x");
  CHECK(math(x / 2) == "1/2*x");
  CHECK(math(a - b / 3) == "a - 1/3*b");
  CHECK(math(a + numeric(1, 2)) == "a + 1/2");
  CHECK(math(1 / pow(x, 2)) == "1/(x^2)");
}

TEST_CASE("nodes the printer cannot print are errors, never wrong code", "[printer][error]") {
  const GiNaC::symbol unnamed("z");
  SECTION("a symbol without a name") {
    CHECK_THROWS_WITH(cpp(x + unnamed),
                      "cannot print symbol 'z': it has no entry in the name table");
  }
  SECTION("a function without a <cmath> counterpart") {
    CHECK_THROWS_WITH(cpp(GiNaC::zeta(x)),
                      "cannot print zeta(x): the function 'zeta' has no C++ counterpart");
    CHECK_THROWS_WITH(c99(GiNaC::tgamma(x)),
                      "cannot print tgamma(x): the function 'tgamma' has no C counterpart");
  }
  SECTION("a derivative of a function") {
    // An abstract function has no derivative rule: GiNaC keeps D[0](f)(x).
    const ex d = idapbc_test_abstract(x).diff(x);
    REQUIRE(GiNaC::is_a<GiNaC::fderivative>(d));
    CHECK_THROWS_AS(cpp(d), CodegenError);
    CHECK_THROWS_AS(cpp(idapbc_test_abstract(x)), CodegenError);
  }
  SECTION("a relation, a matrix, a list") {
    CHECK_THROWS_AS(cpp(x == y), CodegenError);
    CHECK_THROWS_AS(cpp(GiNaC::matrix{{x, y}}), CodegenError);
    CHECK_THROWS_AS(cpp(GiNaC::lst{x, y}), CodegenError);
  }
  SECTION("a name table entry that is not a primary expression") {
    for (const char* bad : {"x; y", "x + y", "x*/", "q[0", "a.", "1x", "x\ny", "q[i]", ""}) {
      const NameTable table = {{x, bad}};
      INFO("entry: " << bad);
      CHECK_THROWS_AS(print_expression(x, Language::Cpp, table), CodegenError);
    }
    const NameTable good = {{x, "prm->L"}, {y, "out.U1(0)"}};
    CHECK(print_expression(x * y, Language::C, good) == "out.U1(0)*prm->L");
  }
}

TEST_CASE("printing is deterministic and independent of GiNaC's internal order",
          "[printer][determinism]") {
  // Operands are ordered by their text: the same expression built in another
  // order, or with symbols created in another order, prints the same.
  const GiNaC::symbol z2("z2"), z1("z1");
  const NameTable table = {{z1, "z1"}, {z2, "z2"}, {x, "x"}};
  const ex e1 = z2 * sin(x) + z1 * cos(x) - pow(z2 - z1, 2);
  const ex e2 = -pow(z1 - z2, 2) + cos(x) * z1 + sin(x) * z2;
  const std::string t1 = print_expression(e1, Language::Cpp, table);
  CHECK(t1 == print_expression(e2, Language::Cpp, table));
  // Ordered by text: "std::cos(x)" < "z1".
  CHECK(t1 == "std::cos(x)*z1 + std::sin(x)*z2 - (z1 - z2)*(z1 - z2)");
}
