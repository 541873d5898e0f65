// How big an expression is, counted with a ceiling: the budgets that keep
// every symbolic step of `check` bounded (docs/codegen.md, "Budgets").
#pragma once

#include <ginac/ginac.h>

#include <cstddef>

namespace idapbc {

/// Nodes of `e` as a tree (shared subexpressions counted at every use),
/// counting stops at `ceiling` + 1, so the cost is O(min(size, ceiling)).
std::size_t expression_size(const GiNaC::ex& e, std::size_t ceiling);

/// Whether `e` has at most `budget` nodes.
inline bool within_budget(const GiNaC::ex& e, std::size_t budget) {
  return expression_size(e, budget) <= budget;
}

/// Node budget of a symbolic simplification (simplify_radicals, normal,
/// factor): past it the step is skipped and the numeric certificate decides.
inline constexpr std::size_t kSimplifyBudget = 4000;

}  // namespace idapbc
