// Common-subexpression elimination (emit/straight_line.hpp): shared
// subexpressions become temps computed once, the code still computes the
// same values (checked by reading it back with GiNaC's parser), the no-CSE
// path prints each output whole, and the text is deterministic.
#include <catch2/catch.hpp>

#include <algorithm>
#include <random>
#include <regex>
#include <string>
#include <vector>

#include "emit/codegen_error.hpp"
#include "emit/expression_printer.hpp"
#include "emit/straight_line.hpp"
#include "straight_line_reading.hpp"

using namespace idapbc;
using namespace emit_test;
using GiNaC::ex;
using GiNaC::numeric;

namespace {

StraightLine cse(const std::vector<ex>& outputs, Language lang = Language::Cpp) {
  return straight_line(outputs, lang, names(), {});
}


/// The code computes what `want` says, to 1e-13 (seed 3).
bool same_values(const std::vector<ex>& got, const std::vector<ex>& want) {
  return emit_test::same_values(got, want, 1e-13, 3);
}

}  // namespace

TEST_CASE("a subexpression shared by several outputs is computed once", "[cse]") {
  const ex r = x * x + y * y;
  const std::vector<ex> outputs = {a * sqrt(r), b / sqrt(r), c * pow(r, numeric(3, 2)),
                                   sin(x) * a, cos(x) + sin(x)};
  const StraightLine code = cse(outputs);
  const std::string text = all_text(code);
  INFO(text);
  CHECK(count(text, "std::sqrt(") == 1);
  CHECK(count(text, "std::sin(") == 1);
  CHECK(count(text, "x*x + y*y") == 1);
  // sqrt(r) and the sum under it each get a temp. Calls of the math library
  // are hoisted: sin(x) and cos(x), used once, get temps too, and come first
  // (a call clobbers every floating-point register).
  CHECK(count(text, "std::cos(x)") == 1);
  REQUIRE(code.temps.size() == 4);
  CHECK(code.temps[0] == std::pair<std::string, std::string>{"t0", "std::sin(x)"});
  CHECK(code.temps[1] == std::pair<std::string, std::string>{"t1", "std::cos(x)"});
  CHECK(code.temps[2] == std::pair<std::string, std::string>{"t2", "x*x + y*y"});
  CHECK(code.temps[3] == std::pair<std::string, std::string>{"t3", "std::sqrt(t2)"});
  CHECK(code.outputs[0] == "a*t3");
  CHECK(code.outputs[1] == "b/t3");
  CHECK(code.outputs[2] == "t2*t3*c");  // factors in text order: "(x*x..." < "c"
  CHECK(code.outputs[4] == "t1 + t0");
  CHECK(same_values(read_back(code), outputs));
}

TEST_CASE("signs and constant factors do not hide sharing", "[cse]") {
  const ex s = a + b;
  const std::vector<ex> outputs = {s * c, -s * x, 2 * s * y, sin(x) * 3, -sin(x)};
  const StraightLine code = cse(outputs);
  INFO(all_text(code));
  REQUIRE(code.temps.size() == 2);
  CHECK(count(all_text(code), "a + b") == 1);
  CHECK(count(all_text(code), "std::sin(x)") == 1);
  CHECK(same_values(read_back(code), outputs));
}

TEST_CASE("a node used once, a symbol or a number never gets a temp", "[cse]") {
  const StraightLine code = cse({a * b + x, a * c + y, numeric(1, 3) * a});
  CHECK(code.temps.empty());
  CHECK(code.outputs == std::vector<std::string>{"a*b + x", "a*c + y", "0.3333333333333333*a"});
}

TEST_CASE("temps are defined before use and numbered in evaluation order", "[cse]") {
  // A chain of shared nodes, each inside the next.
  const ex s1 = x + y, s2 = sin(s1) + a, s3 = sqrt(s2 * s2 + b);
  const std::vector<ex> outputs = {s3 * c, s3 + s2 + s1, s1 * s2, pow(s1, 2) * s3};
  const StraightLine code = cse(outputs);
  INFO(all_text(code));
  REQUIRE(code.temps.size() >= 3);
  const std::regex temp_name("t([0-9]+)");
  for (std::size_t i = 0; i < code.temps.size(); ++i) {
    CHECK(code.temps[i].first == "t" + std::to_string(i));
    const std::string& value = code.temps[i].second;
    for (std::sregex_iterator m(value.begin(), value.end(), temp_name), end; m != end; ++m)
      CHECK(std::stoul((*m)[1]) < i);
  }
  // read_back() would throw on a temp read before its definition.
  CHECK(same_values(read_back(code), outputs));
}

TEST_CASE("the no-CSE path prints every output whole", "[cse][no-cse]") {
  const ex r = x * x + y * y;
  const std::vector<ex> outputs = {a * sqrt(r), b / sqrt(r), c * pow(r, numeric(3, 2))};
  const StraightLine code = straight_line(outputs, Language::Cpp, names(), {false, "t"});
  CHECK(code.temps.empty());
  REQUIRE(code.outputs.size() == outputs.size());
  for (std::size_t i = 0; i < outputs.size(); ++i)
    CHECK(code.outputs[i] == print_expression(outputs[i], Language::Cpp, names()));
  CHECK(code.outputs[1] == "b/std::sqrt(x*x + y*y)");
  CHECK(count(all_text(code), "std::sqrt(") == 3);  // once per output
  CHECK(same_values(read_back(code), outputs));
  // Same values with and without CSE.
  CHECK(same_values(read_back(cse(outputs)), outputs));
}

TEST_CASE("CSE in C99 uses the C spellings", "[cse]") {
  const StraightLine code = cse({abs(x) * a, abs(x) + sqrt(y), sqrt(y) * b}, Language::C);
  REQUIRE(code.temps.size() == 2);
  CHECK(code.temps[0].second == "fabs(x)");
  CHECK(code.temps[1].second == "sqrt(y)");
}

TEST_CASE("CSE output is deterministic", "[cse][determinism]") {
  const auto build = [](bool reversed) {
    // The same expressions, built in another order.
    const ex r = reversed ? y * y + x * x : x * x + y * y;
    const ex s = reversed ? sin(y) * cos(x) : cos(x) * sin(y);
    return std::vector<ex>{s * sqrt(r) + a, reversed ? b * s - r : -r + s * b, pow(r, -2) * c};
  };
  const StraightLine first = cse(build(false));
  for (int run = 0; run < 3; ++run) {
    const StraightLine again = cse(build(run % 2 == 1));
    CHECK(again.temps == first.temps);
    CHECK(again.outputs == first.outputs);
  }
}

TEST_CASE("temp names are checked", "[cse][error]") {
  const std::vector<ex> outputs = {sin(x) * a, sin(x) * b};
  SECTION("a custom prefix") {
    const StraightLine code = straight_line(outputs, Language::Cpp, names(), {true, "tmp_"});
    REQUIRE(code.temps.size() == 1);
    CHECK(code.temps[0].first == "tmp_0");
  }
  SECTION("a prefix that is not an identifier") {
    CHECK_THROWS_AS(straight_line(outputs, Language::Cpp, names(), {true, "1t"}), CodegenError);
    CHECK_THROWS_AS(straight_line(outputs, Language::Cpp, names(), {true, "t;"}), CodegenError);
  }
  SECTION("a temp that would shadow a name of the table") {
    const NameTable table = {{a, "t0"}, {b, "b"}, {x, "x"}};
    CHECK_THROWS_AS(straight_line(outputs, Language::Cpp, table, {true, "t"}), CodegenError);
    // t7 cannot be shadowed by the one temp t0.
    const NameTable fine = {{a, "t7"}, {b, "b"}, {x, "x"}};
    CHECK(straight_line(outputs, Language::Cpp, fine, {true, "t"}).temps.size() == 1);
  }
}

TEST_CASE("divisions by one shared denominator use one reciprocal", "[cse][reciprocal]") {
  const ex d = x * x + y;
  const std::vector<ex> outputs = {a / d, b / d, c / sqrt(x)};
  const StraightLine code = cse(outputs);
  INFO(all_text(code));
  // x*x + y itself is used only by its reciprocal, so it stays inline there.
  REQUIRE(code.temps.size() == 1);
  CHECK(code.temps[0].second == "1.0/(x*x + y)");
  CHECK(code.outputs == std::vector<std::string>{"a*t0", "b*t0", "c/std::sqrt(x)"});
  CHECK(count(all_text(code), "/") == 2);  // one per distinct denominator
  CHECK(same_values(read_back(code), outputs));
  // Without CSE every division stays a division.
  const StraightLine plain = straight_line(outputs, Language::Cpp, names(), {false, "t"});
  CHECK(plain.outputs[0] == "a/(x*x + y)");
}

TEST_CASE("long expressions are cut into temps until every line fits", "[cse][width]") {
  // A long sum of products of sums, and a long call argument: each cut must
  // keep the values, and every expression must end up within the limit.
  ex big = 0, arg = 0;
  for (int i = 1; i <= 12; ++i) {
    big += (a + i * x) * (b - i * y) * sin(c + i * x);
    arg += i * a * x * y + b;
  }
  const std::vector<ex> outputs = {big, exp(arg) * big + c, -big * x};
  CseOptions options;
  options.max_expression_length = 60;
  const StraightLine code = straight_line(outputs, Language::Cpp, names(), options);
  // What stays longer has nothing left to cut: a sum or product of temps
  // only (render_function then wraps the statement's text).
  const std::regex of_temps(R"(-?t\d+( [-+] t\d+|\*t\d+)*)");
  for (const auto& [name, value] : code.temps) CHECK((value.size() <= 60 || std::regex_match(value, of_temps)));
  for (const std::string& o : code.outputs) CHECK((o.size() <= 60 || std::regex_match(o, of_temps)));
  CHECK(same_values(read_back(code), outputs));
  // Without the limit the same outputs print longer lines.
  const StraightLine unlimited = straight_line(outputs, Language::Cpp, names(), {});
  std::size_t longest = 0;
  for (const std::string& o : unlimited.outputs) longest = std::max(longest, o.size());
  for (const auto& [name, value] : unlimited.temps) longest = std::max(longest, value.size());
  CHECK(longest > 60);
  // And the cut is deterministic.
  CHECK(all_text(straight_line(outputs, Language::Cpp, names(), options)) == all_text(code));
}

TEST_CASE("powers reuse the smaller powers the code computes", "[cse][power]") {
  // L^4 beside L^2 (issue 11): x^4 = (x^2)^2, x^3 = x^2*x, and x^7 a few
  // multiplications of temps instead of pow().
  const std::vector<ex> outputs = {a * pow(x, 2), b * pow(x, 4), c * pow(x, 3), pow(y, 7)};
  const StraightLine code = cse(outputs);
  const std::string text = all_text(code);
  INFO(text);
  CHECK(count(text, "x*x") == 1);
  CHECK(count(text, "pow") == 0);
  CHECK(code.temps[0] == std::pair<std::string, std::string>{"t0", "x*x"});
  CHECK(code.outputs[1] == "b*t0*t0");
  CHECK(code.outputs[2] == "c*t0*x");
  CHECK(same_values(read_back(code), outputs));
  // Without CSE, x^4 prints as before and large powers call pow.
  const StraightLine plain = straight_line(outputs, Language::Cpp, names(), {false, "t"});
  CHECK(plain.outputs[1] == "b*x*x*x*x");
  CHECK(plain.outputs[3] == "std::pow(y, 7)");
}

TEST_CASE("C++ and C order operands alike, so they round alike", "[cse][determinism]") {
  // std::cos(x) sorts after q-like names in C++ text and cos(x) before them
  // in C; operands are ordered by the C text in both.
  const std::vector<ex> outputs = {a * x * cos(y) + b, sin(y) * b * y};
  const StraightLine cpp = cse(outputs, Language::Cpp);
  const StraightLine c = cse(outputs, Language::C);
  INFO(all_text(cpp) << "\n" << all_text(c));
  for (std::size_t i = 0; i < outputs.size(); ++i) CHECK(cpp.outputs[i] == c.outputs[i]);
  for (std::size_t i = 0; i < cpp.temps.size(); ++i) {
    std::string t = cpp.temps[i].second;
    for (std::size_t at; (at = t.find("std::")) != std::string::npos;) t.erase(at, 5);
    CHECK(t == c.temps[i].second);
  }
}
