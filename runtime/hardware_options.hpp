// What hardware does to a run: how the controller measures (sample rate,
// encoder quantization, noise, derivative filter) and how its command reaches
// the plant (computation delay, saturation, rate limit). The rules of each
// value are hardware_rules.hpp; this is the settings of one run.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "system_abi.h"

namespace idapbc::runtime {

/// The hardware settings of a run; a setting not given is absent. With only
/// `rate` (or none) the run is today's exact loop; any other setting switches
/// the controller to the firmware loop of firmware.hpp.
struct HardwareOptions {
  std::optional<double> rate_hz;              ///< sample rate [Hz]
  std::optional<std::vector<double>> encoder_counts;  ///< n: counts over encoder_range
  std::optional<std::vector<double>> encoder_range;   ///< n: span of the counts [unit of q]
  std::optional<std::vector<double>> noise;           ///< n: std. deviation of position noise
  std::optional<std::uint64_t> noise_seed;            ///< default 1
  std::optional<double> filter_cutoff_hz;     ///< first-order derivative filter; absent: raw differences
  std::optional<int> delay_samples;           ///< computation delay; absent: 0
  std::optional<std::vector<double>> u_max;   ///< m: saturation
  std::optional<std::vector<double>> du_max;  ///< m: rate limit [unit of u per s]

  /// True when a measurement or actuation setting is given (rate alone is not).
  bool firmware() const;
  /// The same run with the exact loop: only the rate kept.
  HardwareOptions exact_loop() const;
  /// Position resolution of coordinate i (encoder_range / encoder_counts), 0 without encoders.
  double resolution(int i) const;
  std::uint64_t seed() const { return noise_seed.value_or(1); }
};

/// Sets `name` (a name of hardware::settings()) to `values`; throws
/// UserError with hardware::values_problem's message when the
/// count or a value is wrong. Returns false (and changes nothing) when `name`
/// is not a hardware setting.
bool set_hardware(const idapbc_system& system, const std::string& name,
                  const std::vector<double>& values, HardwareOptions& hardware);

/// Throws UserError when the settings cannot be simulated
/// together at sample rate `rate_hz` (0: continuous): every value by the
/// rules, encoder_counts and encoder_range given together, the firmware
/// settings without a sample rate, a filter cut-off at or above the Nyquist
/// frequency rate/2. Messages name the setting.
void validate_hardware(const idapbc_system& system, const HardwareOptions& hardware,
                       double rate_hz);

/// The given settings as JSON ({"u_max": {"u": 20}, "filter_cutoff": 50, ...}),
/// vectors by coordinate or input name.
nlohmann::json hardware_json(const idapbc_system& system, const HardwareOptions& hardware);

/// One line, e.g. "4096 counts over 40 m (q1), 4096 over 6.28 rad (q2); noise ...".
std::string hardware_text(const idapbc_system& system, const HardwareOptions& hardware);

}  // namespace idapbc::runtime
