// Writing a set of generated files all-or-nothing.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace idapbc {

/// Thrown when generated files cannot be written; the message names the path
/// and the system's reason.
class OutputError : public std::runtime_error {
 public:
  using runtime_error::runtime_error;
};

/// Writes `files` (name, content) into `directory`, atomically as far as
/// POSIX allows. The directory is created if missing. File names must be
/// plain names (no '/', not "." or "..") and distinct. Every target is
/// checked first (an existing target must be a regular file or a symlink),
/// then each content is written and fsync'ed to a temp file in `directory`
/// (".<name>.tmp-XXXXXX"), then the temps are renamed over their targets and
/// the directory is fsync'ed. On any failure before the renames, the temps
/// are removed and every previous file is untouched. New files get mode
/// 0666 minus the umask, like files created by any other tool. Throws
/// OutputError.
///
/// The renames themselves are separate steps: should one fail once all the
/// checks passed (practically only on I/O errors), the files renamed before
/// it are already replaced, and the message lists them.
void write_files_atomically(const std::string& directory,
                            const std::vector<std::pair<std::string, std::string>>& files);

}  // namespace idapbc
