#include "spec/suggestion.hpp"

#include "spec/diagnostics.hpp"

namespace idapbc {

std::string closest_name(std::string_view word, const std::vector<std::string>& candidates) {
  const std::string w(word);
  const int limit = std::min<int>(2, static_cast<int>(w.size()) - 1);
  // Ties go to the longer common prefix ('sinn': 'sin' before 'sign'), then
  // to the first candidate.
  const auto common_prefix = [&](const std::string& c) {
    std::size_t i = 0;
    while (i < w.size() && i < c.size() && w[i] == c[i]) ++i;
    return i;
  };
  std::string best;
  int best_distance = limit + 1;
  for (const auto& candidate : candidates) {
    const int d = edit_distance(w, candidate);
    if (d > 0 && (d < best_distance ||
                  (d == best_distance && common_prefix(candidate) > common_prefix(best)))) {
      best = candidate;
      best_distance = d;
    }
  }
  return best;
}

std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates) {
  const std::string best = closest_name(word, candidates);
  return best.empty() ? std::string() : "; did you mean '" + best + "'?";
}

}  // namespace idapbc
