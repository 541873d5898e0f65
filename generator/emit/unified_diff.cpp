#include "emit/unified_diff.hpp"

#include <dtl/dtl.hpp>

#include <algorithm>
#include <vector>

namespace idapbc {
namespace {

constexpr long kContext = 3;

/// Lines with their '\n' (the last one may lack it, which makes it differ
/// from the same text with a newline, as in diff).
std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  size_t start = 0;
  while (start < text.size()) {
    const size_t end = text.find('\n', start);
    const size_t stop = end == std::string::npos ? text.size() : end + 1;
    lines.push_back(text.substr(start, stop - start));
    start = stop;
  }
  return lines;
}

enum class Edit { Keep, Remove, Insert };

struct Step {
  Edit edit;
  const std::string* line;
};

/// The shortest edit script, with each run of changes written as all its
/// removals followed by all its insertions (the order diff prints them in).
std::vector<Step> edit_script(const std::vector<std::string>& before, const std::vector<std::string>& after) {
  dtl::Diff<std::string, std::vector<std::string>> diff(before, after);
  diff.compose();
  std::vector<Step> steps;
  for (const auto& [line, info] : diff.getSes().getSequence()) {
    if (info.type == dtl::SES_COMMON) {
      steps.push_back({Edit::Keep, &before[static_cast<size_t>(info.beforeIdx - 1)]});
    } else if (info.type == dtl::SES_DELETE) {
      steps.push_back({Edit::Remove, &before[static_cast<size_t>(info.beforeIdx - 1)]});
    } else {
      steps.push_back({Edit::Insert, &after[static_cast<size_t>(info.afterIdx - 1)]});
    }
  }
  for (auto run = steps.begin(); run != steps.end();) {
    if (run->edit == Edit::Keep) {
      ++run;
      continue;
    }
    const auto end = std::find_if(run, steps.end(), [](const Step& s) { return s.edit == Edit::Keep; });
    std::stable_partition(run, end, [](const Step& s) { return s.edit == Edit::Remove; });
    run = end;
  }
  return steps;
}

/// A hunk header range, as diff writes it: "start,count", just "start" for
/// one line, and "line-before,0" for none.
std::string range(long first, long count) {
  if (count == 1) return std::to_string(first);
  return std::to_string(count == 0 ? first - 1 : first) + "," + std::to_string(count);
}

}  // namespace

std::string unified_diff(const std::string& old_name, const std::string& old_text,
                         const std::string& new_name, const std::string& new_text) {
  if (old_text == new_text) return {};
  const std::vector<std::string> before = split_lines(old_text);
  const std::vector<std::string> after = split_lines(new_text);
  const std::vector<Step> steps = edit_script(before, after);
  const long size = static_cast<long>(steps.size());

  std::string out = "--- " + old_name + "\n+++ " + new_name + "\n";
  long old_line = 1, new_line = 1;  // line numbers at `position`
  long position = 0;
  const auto advance_to = [&](long target) {
    for (; position < target; ++position) {
      if (steps[static_cast<size_t>(position)].edit != Edit::Insert) ++old_line;
      if (steps[static_cast<size_t>(position)].edit != Edit::Remove) ++new_line;
    }
  };
  const auto is_change = [&](long i) { return steps[static_cast<size_t>(i)].edit != Edit::Keep; };

  long next = 0;
  while (true) {
    while (next < size && !is_change(next)) ++next;
    if (next == size) break;
    // Extend the hunk over every change that follows within 2 * context lines.
    long last = next;  // last change step in the hunk
    for (long i = next + 1; i < size && i - last <= 2 * kContext + 1; ++i)
      if (is_change(i)) last = i;
    const long begin = std::max(0L, next - kContext);
    const long end = std::min(size, last + 1 + kContext);

    advance_to(begin);
    long old_count = 0, new_count = 0;
    for (long i = begin; i < end; ++i) {
      if (steps[static_cast<size_t>(i)].edit != Edit::Insert) ++old_count;
      if (steps[static_cast<size_t>(i)].edit != Edit::Remove) ++new_count;
    }
    out += "@@ -" + range(old_line, old_count) + " +" + range(new_line, new_count) + " @@\n";
    for (long i = begin; i < end; ++i) {
      const Step& step = steps[static_cast<size_t>(i)];
      out += step.edit == Edit::Keep ? ' ' : step.edit == Edit::Remove ? '-' : '+';
      out += *step.line;
      if (step.line->empty() || step.line->back() != '\n') out += "\n\\ No newline at end of file\n";
    }
    next = end;
  }
  return out;
}

}  // namespace idapbc
