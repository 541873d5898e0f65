#include "hardware_options.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "hardware_rules.hpp"
#include "user_error.hpp"

namespace idapbc::runtime {

bool HardwareOptions::firmware() const {
  return encoder_counts || encoder_range || noise || noise_seed || filter_cutoff_hz ||
         delay_samples || u_max || du_max;
}

HardwareOptions HardwareOptions::exact_loop() const {
  HardwareOptions exact;
  exact.rate_hz = rate_hz;
  return exact;
}

double HardwareOptions::resolution(int i) const {
  if (!encoder_counts || !encoder_range) return 0;
  return (*encoder_range)[i] / (*encoder_counts)[i];
}

bool set_hardware(const idapbc_system& system, const std::string& name,
                  const std::vector<double>& values, HardwareOptions& h) {
  const hardware::Setting* setting = hardware::find_setting(name);
  if (!setting) return false;
  if (const std::string problem = hardware::values_problem(
          *setting, values, static_cast<std::size_t>(system.n), static_cast<std::size_t>(system.m));
      !problem.empty())
    throw UserError(problem);
  if (name == "rate") h.rate_hz = values[0];
  else if (name == "encoder_counts") h.encoder_counts = values;
  else if (name == "encoder_range") h.encoder_range = values;
  else if (name == "noise") h.noise = values;
  else if (name == "noise_seed") h.noise_seed = static_cast<std::uint64_t>(values[0]);
  else if (name == "filter_cutoff") h.filter_cutoff_hz = values[0];
  else if (name == "delay_samples") h.delay_samples = static_cast<int>(values[0]);
  else if (name == "u_max") h.u_max = values;
  else if (name == "du_max") h.du_max = values;
  return true;
}

namespace {

void check(const idapbc_system& system, const char* name, const std::vector<double>& values) {
  const std::string problem = hardware::values_problem(
      *hardware::find_setting(name), values, static_cast<std::size_t>(system.n),
      static_cast<std::size_t>(system.m));
  if (!problem.empty()) throw UserError(problem);
}

}  // namespace

void validate_hardware(const idapbc_system& system, const HardwareOptions& h, double rate_hz) {
  if (h.rate_hz) check(system, "rate", {*h.rate_hz});
  if (h.encoder_counts) check(system, "encoder_counts", *h.encoder_counts);
  if (h.encoder_range) check(system, "encoder_range", *h.encoder_range);
  if (h.noise) check(system, "noise", *h.noise);
  if (h.noise_seed) check(system, "noise_seed", {static_cast<double>(*h.noise_seed)});
  if (h.filter_cutoff_hz) check(system, "filter_cutoff", {*h.filter_cutoff_hz});
  if (h.delay_samples) check(system, "delay_samples", {static_cast<double>(*h.delay_samples)});
  if (h.u_max) check(system, "u_max", *h.u_max);
  if (h.du_max) check(system, "du_max", *h.du_max);
  if (h.encoder_counts.has_value() != h.encoder_range.has_value())
    throw UserError(
        h.encoder_counts ? "encoder_counts needs encoder_range, the span the counts cover"
                         : "encoder_range needs encoder_counts, the counts over that span");
  if (h.firmware() && !(rate_hz > 0))
    throw UserError(
        "the hardware settings (encoders, noise, filter_cutoff, delay_samples, u_max, du_max) "
        "need a sample rate: give rate or --rate");
  if (h.filter_cutoff_hz && !(*h.filter_cutoff_hz < rate_hz / 2))
    throw UserError(fmt::format(
        "filter_cutoff = {:g} Hz must be below the Nyquist frequency {:g} Hz of the sample rate "
        "{:g} Hz",
        *h.filter_cutoff_hz, rate_hz / 2, rate_hz));
}

namespace {

nlohmann::json by_name(const idapbc_named* names, const std::vector<double>& values) {
  nlohmann::json object = nlohmann::json::object();
  for (std::size_t i = 0; i < values.size(); ++i) object[names[i].name] = values[i];
  return object;
}

// x to six significant digits ({:g}), then its unit if it has one.
std::string with_short_unit(double x, const char* unit) {
  return *unit ? fmt::format("{:g} {}", x, unit) : fmt::format("{:g}", x);
}

}  // namespace

nlohmann::json hardware_json(const idapbc_system& system, const HardwareOptions& h) {
  nlohmann::json j = nlohmann::json::object();
  if (h.rate_hz) j["rate"] = *h.rate_hz;
  if (h.encoder_counts) j["encoder_counts"] = by_name(system.coordinates, *h.encoder_counts);
  if (h.encoder_range) j["encoder_range"] = by_name(system.coordinates, *h.encoder_range);
  if (h.encoder_counts && h.encoder_range) {
    std::vector<double> resolution;
    for (int i = 0; i < system.n; ++i) resolution.push_back(h.resolution(i));
    j["resolution"] = by_name(system.coordinates, resolution);
  }
  if (h.noise) j["noise"] = by_name(system.coordinates, *h.noise);
  if (h.noise_seed) j["noise_seed"] = *h.noise_seed;
  if (h.filter_cutoff_hz) j["filter_cutoff"] = *h.filter_cutoff_hz;
  if (h.delay_samples) j["delay_samples"] = *h.delay_samples;
  if (h.u_max) j["u_max"] = by_name(system.inputs, *h.u_max);
  if (h.du_max) j["du_max"] = by_name(system.inputs, *h.du_max);
  j["firmware_loop"] = h.firmware();
  return j;
}

std::string hardware_text(const idapbc_system& system, const HardwareOptions& h) {
  std::vector<std::string> parts;
  if (h.encoder_counts && h.encoder_range) {
    std::string text = "encoders";
    for (int i = 0; i < system.n; ++i)
      text += fmt::format("{} {} {:g} counts over {} ({})", i ? "," : "",
                          system.coordinates[i].name, (*h.encoder_counts)[i],
                          with_short_unit((*h.encoder_range)[i], system.coordinates[i].unit),
                          with_short_unit(h.resolution(i), system.coordinates[i].unit));
    parts.push_back(text);
  }
  if (h.noise) {
    std::string text = "noise";
    for (int i = 0; i < system.n; ++i)
      text += fmt::format("{} {} {}", i ? "," : "", system.coordinates[i].name,
                          with_short_unit((*h.noise)[i], system.coordinates[i].unit));
    parts.push_back(fmt::format("{} (seed {})", text, h.seed()));
  }
  parts.push_back(h.filter_cutoff_hz ? fmt::format("derivative filter {:g} Hz", *h.filter_cutoff_hz)
                                     : std::string("raw differences"));
  if (h.delay_samples)
    parts.push_back(fmt::format("delay {} sample{}", *h.delay_samples, *h.delay_samples == 1 ? "" : "s"));
  for (int j = 0; j < system.m; ++j) {
    if (h.u_max)
      parts.push_back(fmt::format("|{}| <= {}", system.inputs[j].name,
                                  with_short_unit((*h.u_max)[j], system.inputs[j].unit)));
    if (h.du_max)
      parts.push_back(fmt::format("|d{}/dt| <= {}{}", system.inputs[j].name,
                                  with_short_unit((*h.du_max)[j], system.inputs[j].unit),
                                  *system.inputs[j].unit ? "/s" : " /s"));
  }
  std::string text;
  for (const std::string& p : parts) text += (text.empty() ? "" : "; ") + p;
  return text;
}

}  // namespace idapbc::runtime
