// Running external programs (the compiler, gnuplot) through the shell.
#pragma once

#include <string>

namespace idapbc::runtime {

/// `text` as one POSIX shell word: single-quoted, embedded quotes escaped.
std::string shell_quote(const std::string& text);

/// Runs `command` with std::system; returns its exit status, or -1 when it
/// could not be run or was killed by a signal.
int run_shell(const std::string& command);

/// Whether `program` is found on PATH (or is an executable path).
bool program_available(const std::string& program);

}  // namespace idapbc::runtime
