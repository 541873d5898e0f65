// The rules of the hardware settings of a simulation (sample rate, encoders,
// noise, derivative filter, delay, saturation, rate limit): their names, how
// many values each takes and which values are allowed. Header-only and
// standard C++ only, so that the spec loader (a scenario's keys), the command
// line (--set) and the runtime hold every value to one rule.
#pragma once

#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace idapbc::hardware {

/// How many values a setting takes.
enum class Size { One, PerCoordinate, PerInput };

/// What a value must be.
enum class Domain {
  Positive,        ///< > 0
  NonNegative,     ///< >= 0
  CountInteger,    ///< an integer in [1, kMaxCounts]
  SeedInteger,     ///< an integer in [0, 2^53]
  DelayInteger,    ///< an integer in [0, kMaxDelay]
};

/// Largest encoder count per range (2^40: far past any encoder, still exact in a double).
inline constexpr double kMaxCounts = 1099511627776.0;
/// Longest computation delay in samples.
inline constexpr double kMaxDelay = 1000;

struct Setting {
  const char* name;
  Size size;
  Domain domain;
  const char* meaning;  ///< for messages and --help
};

/// Every setting, in the order summaries list them. `rate` alone is the
/// sampled-data mode of today; any other one switches to the firmware loop.
inline const std::vector<Setting>& settings() {
  static const std::vector<Setting> all = {
      {"rate", Size::One, Domain::Positive, "sample rate [Hz]"},
      {"encoder_counts", Size::PerCoordinate, Domain::CountInteger, "encoder counts over encoder_range"},
      {"encoder_range", Size::PerCoordinate, Domain::Positive, "span covered by encoder_counts [unit of q]"},
      {"noise", Size::PerCoordinate, Domain::NonNegative, "standard deviation of the position noise [unit of q]"},
      {"noise_seed", Size::One, Domain::SeedInteger, "seed of the noise"},
      {"filter_cutoff", Size::One, Domain::Positive, "cut-off of the derivative filter [Hz]"},
      {"delay_samples", Size::One, Domain::DelayInteger, "computation delay [samples]"},
      {"u_max", Size::PerInput, Domain::Positive, "saturation |u| <= u_max [unit of u]"},
      {"du_max", Size::PerInput, Domain::Positive, "rate limit |du/dt| <= du_max [unit of u per s]"},
  };
  return all;
}

/// The setting called `name`, or nullptr.
inline const Setting* find_setting(std::string_view name) {
  for (const Setting& s : settings())
    if (name == s.name) return &s;
  return nullptr;
}

/// How many values `setting` takes for a system with n coordinates and m inputs.
inline std::size_t expected_size(const Setting& setting, std::size_t n, std::size_t m) {
  switch (setting.size) {
    case Size::PerCoordinate: return n;
    case Size::PerInput: return m;
    case Size::One: break;
  }
  return 1;
}

/// "n" or "m" or "" (one value), for messages.
inline const char* size_name(const Setting& setting) {
  return setting.size == Size::PerCoordinate ? "n" : setting.size == Size::PerInput ? "m" : "";
}

namespace detail {

inline std::string shortest(double x) {
  // Whole numbers as such ("-20", not "-2e+01"); others in the fewest digits
  // that read back the same.
  if (std::isfinite(x) && std::floor(x) == x && std::abs(x) < 1e15) {
    std::ostringstream s;
    s << static_cast<long long>(x);
    return s.str();
  }
  for (int digits = 1; digits < 17; ++digits) {
    std::ostringstream t;
    t.precision(digits);
    t << x;
    if (std::stod(t.str()) == x) return t.str();
  }
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}

inline bool is_integer(double x) { return std::isfinite(x) && std::floor(x) == x; }

}  // namespace detail

/// Why `value` cannot be a value of `setting`, or "" when it can. The
/// message names the setting: "u_max must be > 0, got -1".
inline std::string value_problem(const Setting& setting, double value) {
  const std::string got = ", got " + detail::shortest(value);
  const std::string name = setting.name;
  if (!std::isfinite(value)) return name + " must be a finite number" + got;
  switch (setting.domain) {
    case Domain::Positive:
      if (!(value > 0)) return name + " must be > 0" + got;
      break;
    case Domain::NonNegative:
      if (!(value >= 0)) return name + " must be >= 0" + got;
      break;
    case Domain::CountInteger:
      if (!detail::is_integer(value) || value < 1 || value > kMaxCounts)
        return name + " must be a whole number of counts from 1 to 2^40" + got;
      break;
    case Domain::SeedInteger:
      if (!detail::is_integer(value) || value < 0 || value > 9007199254740992.0)
        return name + " must be a whole number from 0 to 2^53" + got;
      break;
    case Domain::DelayInteger:
      if (!detail::is_integer(value) || value < 0 || value > kMaxDelay)
        return name + " must be a whole number of samples from 0 to 1000" + got;
      break;
  }
  return {};
}

/// Why `values` cannot be given to `setting` for a system with n coordinates
/// and m inputs (wrong count or a bad value), or "" when they can.
inline std::string values_problem(const Setting& setting, const std::vector<double>& values,
                                  std::size_t n, std::size_t m) {
  const std::size_t expected = expected_size(setting, n, m);
  if (values.size() != expected)
    return std::string(setting.name) + " expects " + std::to_string(expected) +
           (expected == 1 ? " value" : " comma-separated values") + ", got " +
           std::to_string(values.size());
  for (double v : values)
    if (std::string problem = value_problem(setting, v); !problem.empty()) return problem;
  return {};
}

}  // namespace idapbc::hardware
