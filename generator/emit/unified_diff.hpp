// Showing how a generated file differs from the one on disk.
#pragma once

#include <string>

namespace idapbc {

/// Unified diff of `old_text` (e.g. the file on disk; pass "" when it is
/// missing) against `new_text`, in the format of `diff -u` without
/// timestamps: "--- old_name" and "+++ new_name" headers, then @@ hunks with
/// 3 lines of context (hunks closer than 7 lines merge), deleted lines before
/// added ones within a change, and "\ No newline at end of file" after a last
/// line without newline. Empty string when the texts are identical.
std::string unified_diff(const std::string& old_name, const std::string& old_text,
                         const std::string& new_name, const std::string& new_text);

}  // namespace idapbc
