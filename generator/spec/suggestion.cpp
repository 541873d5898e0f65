#include "spec/suggestion.hpp"

#include "spec/diagnostics.hpp"

namespace idapbc {

std::string closest_name(std::string_view word, const std::vector<std::string>& candidates) {
  const std::string w(word);
  const int limit = std::min<int>(2, static_cast<int>(w.size()) - 1);
  std::string best;
  int best_distance = limit + 1;
  for (const auto& candidate : candidates) {
    const int d = edit_distance(w, candidate);
    if (d > 0 && d < best_distance) {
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
