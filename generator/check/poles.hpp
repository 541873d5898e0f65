// Poles of the control laws inside the domain (issue 8: a controller with
// 1/cos q3 on a domain that contains q3 = pi/2 must not pass). A pole is a
// zero of a denominator: the base of a negative power, or cos of a tan.
#pragma once

#include <ginac/ginac.h>

#include <optional>
#include <string>
#include <vector>

#include "model/symbolic_model.hpp"

namespace idapbc {

/// A denominator that vanishes in the domain, and where.
struct Pole {
  GiNaC::ex denominator;
  std::vector<std::pair<GiNaC::ex, double>> location;  ///< q_i = value
};

/// Every distinct denominator of `expressions` that depends on q (and on
/// nothing but q and the parameters), in the order of its printed text.
std::vector<GiNaC::ex> denominators(const std::vector<GiNaC::ex>& expressions,
                                    const SymbolicModel& model);

/// The first denominator that vanishes on the domain at nominal parameters,
/// if any. Searched on 201-point lines (interior points) along every coordinate the
/// denominator depends on, through the domain's center and 4 seeded points:
/// a sign change between neighbours is a zero (it is then located by
/// bisection), and so is a value below 1e-9 of the largest one on the line
/// (a zero that touches without crossing, such as cos(q)^2 at pi/2).
std::optional<Pole> find_pole(const std::vector<GiNaC::ex>& denominators,
                              const SymbolicModel& model);

}  // namespace idapbc
