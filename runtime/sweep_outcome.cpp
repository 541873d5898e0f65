#include "sweep_outcome.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace idapbc::runtime {

namespace {

bool contains(const std::string& text, const char* part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

const char* outcome_name(Outcome outcome) {
  switch (outcome) {
    case Outcome::Converged:
      return "converged";
    case Outcome::Settled:
      return "settled";
    case Outcome::Unsettled:
      return "unsettled";
    case Outcome::Diverged:
      return "diverged";
    case Outcome::LeftDomain:
      return "left_domain";
    case Outcome::Singular:
      return "singular";
    case Outcome::Invalid:
      return "invalid";
    case Outcome::Error:
      return "error";
  }
  return "?";
}

std::optional<Outcome> parse_outcome(const std::string& name) {
  for (Outcome o : kOutcomes)
    if (name == outcome_name(o)) return o;
  return std::nullopt;
}

Outcome failure_outcome(const std::string& failure) {
  if (contains(failure, "left the domain")) return Outcome::LeftDomain;
  if (contains(failure, "singular") || contains(failure, "ill-conditioned"))
    return Outcome::Singular;
  return Outcome::Diverged;
}

double failure_time(const std::string& failure, double fallback) {
  for (const char* key : {"at t = ", "after t = "}) {
    const std::size_t at = failure.find(key);
    if (at == std::string::npos) continue;
    const char* start = failure.c_str() + at + std::char_traits<char>::length(key);
    char* end = nullptr;
    const double t = std::strtod(start, &end);
    if (end != start && std::isfinite(t)) return t;
  }
  return fallback;
}

Classification classify_run(const RunResult& run, double t_end, double tolerance) {
  if (run.integration.failed) {
    const Outcome outcome = failure_outcome(run.integration.failure);
    return {outcome, failure_time(run.integration.failure, run.metrics.t_final)};
  }
  // The latest settling of the coordinates: when the whole q has settled.
  double settled = 0;
  bool all_settled = true;
  for (const CoordinateMetrics& c : run.metrics.coordinates) {
    all_settled = all_settled && !std::isnan(c.settling.time);
    if (!std::isnan(c.settling.time)) settled = std::max(settled, c.settling.time);
  }
  if (run.metrics.final_error <= tolerance)
    return {Outcome::Converged, all_settled ? settled : t_end};
  if (all_settled) return {Outcome::Settled, settled};
  return {Outcome::Unsettled, t_end};
}

}  // namespace idapbc::runtime
