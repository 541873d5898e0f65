#include "stale_files.hpp"

#include <signal.h>
#include <unistd.h>

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>

namespace idapbc::runtime {

namespace fs = std::filesystem;

std::string temporary_name(const std::string& name, const char* kind) {
  return fmt::format(".{}.{}-{}", name, kind, ::getpid());
}

std::optional<long> temporary_owner(const std::string& file_name) {
  if (file_name.size() < 2 || file_name[0] != '.') return std::nullopt;
  const std::size_t dash = file_name.rfind('-');
  if (dash == std::string::npos || dash + 1 == file_name.size())
    return std::nullopt;
  const std::string digits = file_name.substr(dash + 1);
  if (digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos)
    return std::nullopt;
  const std::string head = file_name.substr(0, dash);
  const auto ends_with = [&](const char* suffix) {
    const std::string s(suffix);
    return head.size() > s.size() && head.compare(head.size() - s.size(), s.size(), s) == 0;
  };
  if (!ends_with(".tmp") && !ends_with(".old")) return std::nullopt;
  return std::stol(digits);
}

bool process_alive(long pid) {
  if (pid <= 0) return false;
  // Signal 0 checks existence only; EPERM means it exists under another user.
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

int remove_stale_temporaries(const fs::path& dir, const std::vector<std::string>& names) {
  int removed = 0;
  std::error_code ec;
  fs::directory_iterator it(dir, ec), end;
  for (; !ec && it != end; it.increment(ec)) {
    const std::string file = it->path().filename().string();
    const std::optional<long> owner = temporary_owner(file);
    if (!owner || *owner == ::getpid() || process_alive(*owner)) continue;
    // ".<name>.tmp-<pid>": the name is what lies between the dot and the kind.
    const std::string name = file.substr(1, file.rfind('-') - 5);
    if (std::find(names.begin(), names.end(), name) == names.end()) continue;
    std::error_code ignored;
    if (fs::remove_all(it->path(), ignored) > 0) ++removed;
  }
  return removed;
}

}  // namespace idapbc::runtime
