// Temporary files and folders named after the process that writes them
// (".<name>.tmp-<pid>"), and the removal of those whose process is gone: a
// run that was killed leaves its temporaries, the next run clears them.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace idapbc::runtime {

/// ".<name>.<kind>-<pid of this process>": the name of this process's
/// temporary for `name` (kind "tmp", or "old" for a replaced result folder).
std::string temporary_name(const std::string& name, const char* kind = "tmp");

/// The process id in a temporary's name (".x.tmp-123" -> 123), or none when
/// `file_name` is not such a name.
std::optional<long> temporary_owner(const std::string& file_name);

/// True when process `pid` exists (it may belong to another user).
bool process_alive(long pid);

/// Removes the temporaries of `names` in `dir` (".<name>.tmp-<pid>" and
/// ".<name>.old-<pid>", files or folders) whose process no longer runs. Only
/// the given names: `dir` may be a shared folder such as /tmp, where other
/// programs' files look alike. Best effort: what cannot be removed stays.
/// Returns how many were removed.
int remove_stale_temporaries(const std::filesystem::path& dir, const std::vector<std::string>& names);

}  // namespace idapbc::runtime
