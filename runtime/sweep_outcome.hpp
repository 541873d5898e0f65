// How a run of a sweep ended, with the time it ended so.
#pragma once

#include <optional>
#include <string>

#include "simulate.hpp"

namespace idapbc::runtime {

enum class Outcome {
  Converged,  ///< reached t_end with |q(T) - q*| <= the plan's tolerance
  /// reached t_end farther from q*, every coordinate in its 2% settling band
  /// (docs/metrics.md): nearly at rest, near q* or elsewhere
  Settled,
  Unsettled,   ///< reached t_end farther from q*, still moving
  Diverged,    ///< a non-finite state or control, or the integrator gave up
  LeftDomain,  ///< q left the domain box of the spec
  Singular,    ///< the algebraic loop or the plant's mass matrix became singular
  Invalid,     ///< the run's setup was refused (e.g. q0 outside the domain)
  Error        ///< anything else went wrong in the run; the reason says what
};

/// Every outcome, in the order of the enum (and of summaries and tables).
inline constexpr Outcome kOutcomes[] = {Outcome::Converged, Outcome::Settled,    Outcome::Unsettled,
                                        Outcome::Diverged,  Outcome::LeftDomain, Outcome::Singular,
                                        Outcome::Invalid,   Outcome::Error};

/// "converged", "settled", "unsettled", "diverged", "left_domain", "singular", "invalid", "error".
const char* outcome_name(Outcome outcome);
/// The inverse; nothing for another text.
std::optional<Outcome> parse_outcome(const std::string& name);

/// The outcome of a run that stopped early, from integrate()'s failure text
/// (closed_loop.cpp and integrate.cpp word them): "left the domain",
/// "singular"/"ill-conditioned", otherwise Diverged.
Outcome failure_outcome(const std::string& failure);

/// The time a failure text names ("at t = 12.5"), or `fallback`.
double failure_time(const std::string& failure, double fallback);

struct Classification {
  Outcome outcome;
  double time;  ///< when it failed; its settling time (converged, settled); else t_end
};

/// The outcome of a run of `t_end` seconds.
Classification classify_run(const RunResult& run, double t_end, double tolerance);

}  // namespace idapbc::runtime
