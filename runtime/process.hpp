// Running external programs (the compiler, gnuplot) without a shell: the
// arguments go to execve as they are, so no character of a spec, a path or
// an option can be read as shell syntax.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace idapbc::runtime {

/// How one program run ended.
struct ProcessResult {
  /// The exit status, or -1 when the program could not be started or was
  /// killed by a signal (`failure` then says which).
  int status = -1;
  std::string failure;
  bool ok() const { return status == 0; }
};

/// Runs argv[0] (looked up on PATH when it has no slash) with the arguments
/// argv[1..], in `working_dir` (the current directory when empty), with
/// stdin from /dev/null and stdout and stderr both written to `output`
/// (truncated first). Waits for it to end.
ProcessResult run_program(const std::vector<std::string>& argv,
                          const std::filesystem::path& working_dir,
                          const std::filesystem::path& output);

/// Where `program` is: itself when it contains a slash and is executable,
/// else the first executable PATH entry of that name; nothing when absent.
std::optional<std::filesystem::path> find_program(const std::string& program);

/// `text` as one POSIX shell word (single-quoted), only for showing a
/// command to a person, e.g. in a compiler error; nothing here runs a shell.
std::string shell_quote(const std::string& text);

/// argv shown as a command line a person can paste into a shell.
std::string command_line(const std::vector<std::string>& argv);

}  // namespace idapbc::runtime
