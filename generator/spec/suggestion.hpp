// "Did you mean ...?" hints for misspelt keys and names.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace idapbc {

/// The candidate closest to `word` by edit distance, if that distance is at
/// most 2 and smaller than the length of `word` (so that a one-letter typo
/// is not "corrected" into an unrelated one-letter name); ties go to the
/// earlier candidate. Empty when no candidate is close.
std::string closest_name(std::string_view word, const std::vector<std::string>& candidates);

/// "; did you mean 'X'?" for the closest candidate, or "" when none is close.
std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace idapbc
