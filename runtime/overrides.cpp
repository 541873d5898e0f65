#include "overrides.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>
#include <stdexcept>

#include "hardware_rules.hpp"
#include "user_error.hpp"

namespace idapbc::runtime {

namespace {

const char* const kVectorNames[] = {"q0", "q_dot0", "beta_hat0", "beta_true", "gamma"};

[[noreturn]] void fail(const std::string& assignment, const std::string& message) {
  throw UserError(fmt::format("--set '{}': {}", assignment, message));
}

std::string trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  const auto last = text.find_last_not_of(" \t");
  return text.substr(first, last - first + 1);
}

// A decimal literal: [+-] digits [. digits] [(e|E) [+-] digits], with at least
// one digit before the exponent. strtod alone would also take "0x10", "inf"
// and "nan", which a spec never accepts.
bool is_decimal(const std::string& s) {
  std::size_t i = 0, digits = 0;
  const auto is_digit = [&](std::size_t at) { return at < s.size() && s[at] >= '0' && s[at] <= '9'; };
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  for (; is_digit(i); ++i) ++digits;
  if (i < s.size() && s[i] == '.')
    for (++i; is_digit(i); ++i) ++digits;
  if (digits == 0) return false;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    if (!is_digit(i)) return false;
    while (is_digit(i)) ++i;
  }
  return i == s.size();
}

double parse_number(const std::string& assignment, const std::string& text) {
  const std::string value = trim(text);
  if (!is_decimal(value)) fail(assignment, fmt::format("'{}' is not a number", value));
  errno = 0;
  const double x = std::strtod(value.c_str(), nullptr);
  // ERANGE also flags a subnormal result (1e-310), which is a fine double;
  // only an overflow is out of range.
  if (!std::isfinite(x)) fail(assignment, fmt::format("'{}' is out of double range", value));
  return x;
}

std::vector<double> parse_list(const std::string& assignment, const std::string& text) {
  std::vector<double> values;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    values.push_back(parse_number(assignment, text.substr(start, comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return values;
}

std::vector<double> parse_vector(const std::string& assignment, const std::string& name,
                                 const std::string& text, int expected) {
  const std::vector<double> values = parse_list(assignment, text);
  if (static_cast<int>(values.size()) != expected)
    fail(assignment, fmt::format("{} expects {} comma-separated values, got {}", name, expected,
                                 values.size()));
  return values;
}

// Levenshtein distance, for "did you mean".
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = above;
    }
  }
  return row[b.size()];
}

[[noreturn]] void fail_unknown(const idapbc_system& system, const std::string& assignment,
                               const std::string& name) {
  const std::vector<std::string> names = override_names(system);
  std::string hint;
  std::size_t best = 3;  // suggest only close names
  for (const std::string& candidate : names) {
    const std::size_t d = edit_distance(name, candidate);
    if (d < best) {
      best = d;
      hint = fmt::format(" (did you mean '{}'?)", candidate);
    }
  }
  fail(assignment, fmt::format("unknown name '{}'{}; valid names: {}", name, hint,
                               fmt::join(names, ", ")));
}

// What each assignment changed, so that a second assignment of the same
// number (kv twice, or gamma after gamma2) is an error instead of silently
// winning.
class Assigned {
 public:
  void take(const std::string& assignment, const std::string& target) {
    const auto [it, inserted] = by_.emplace(target, assignment);
    if (!inserted)
      fail(assignment, fmt::format("{} is already set by --set '{}'", target, it->second));
  }

 private:
  std::map<std::string, std::string> by_;
};

void apply_one(const idapbc_system& system, const std::string& assignment, RunSetup& setup,
               Assigned& assigned) {
  const std::size_t equals = assignment.find('=');
  if (equals == std::string::npos) fail(assignment, "expected NAME=VALUE");
  const std::string name = trim(assignment.substr(0, equals));
  const std::string value = assignment.substr(equals + 1);

  for (int i = 0; i < system.n_prm; ++i)
    if (name == system.prm_info[i].name) {
      setup.prm[i] = parse_number(assignment, value);
      assigned.take(assignment, name);
      return;
    }
  if (hardware::find_setting(name)) {
    try {
      set_hardware(system, name, parse_list(assignment, value), setup.hardware);
    } catch (const UserError& e) {
      fail(assignment, e.what());
    }
  } else if (name == "t_end") {
    setup.t_end = parse_number(assignment, value);
  } else if (name == "q0") {
    setup.q0 = parse_vector(assignment, name, value, system.n);
  } else if (name == "q_dot0") {
    setup.q_dot0 = parse_vector(assignment, name, value, system.n);
  } else if (name == "beta_hat0") {
    setup.beta_hat0 = parse_vector(assignment, name, value, system.k);
  } else if (name == "beta_true") {
    setup.beta_true = parse_vector(assignment, name, value, system.k);
  } else if (name == "gamma") {
    const std::vector<double> gamma = parse_vector(assignment, name, value, system.k);
    std::copy(gamma.begin(), gamma.end(), setup.prm.begin() + gamma_index(system, 0));
    for (int i = 0; i < system.k; ++i) assigned.take(assignment, system.prm_info[gamma_index(system, i)].name);
    return;
  } else {
    fail_unknown(system, assignment, name);
  }
  assigned.take(assignment, name);
}

}  // namespace

std::vector<std::string> override_names(const idapbc_system& system) {
  std::vector<std::string> names;
  for (int i = 0; i < system.n_prm; ++i) names.emplace_back(system.prm_info[i].name);
  names.insert(names.end(), std::begin(kVectorNames), std::end(kVectorNames));
  names.emplace_back("t_end");
  for (const hardware::Setting& setting : hardware::settings()) names.emplace_back(setting.name);
  return names;
}

void apply_overrides(const idapbc_system& system, const std::vector<std::string>& assignments,
                     RunSetup& setup) {
  Assigned assigned;
  for (const std::string& assignment : assignments) apply_one(system, assignment, setup, assigned);
}

}  // namespace idapbc::runtime
