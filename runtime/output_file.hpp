// Writing one result file so that a reader never sees half of it.
#pragma once

#include <filesystem>
#include <string_view>

namespace idapbc::runtime {

/// Writes `text` to `path` through a temporary file in the same folder
/// (".<name>.tmp-<pid>") renamed over `path`: an interrupted or failed write
/// leaves the previous file, not a truncated one. Throws UserError
/// naming the path and the system's reason.
void write_output_file(const std::filesystem::path& path, std::string_view text);

}  // namespace idapbc::runtime
