// The exit status of every `idapbc` command, as compilers have one policy
// for all their diagnostics (documented in docs/spec-format.md, "Exit codes",
// and in `idapbc --help`):
//   0  success: the checks passed, the files were written, every run finished
//   1  a check failed (check, generate, simulate of a spec that is not
//      shipped; diff: also when the files differ; simulate: a run failed)
//   2  bad input: the spec (InputError), the command line (CLI11), or what
//      the user controls around a run (runtime::UserError: options, output
//      folders, the compiler of a generated system)
//   3  internal error: any other exception, such as GiNaC's own; a bug in
//      idapbc, reported with the version
#pragma once

#include <string>

namespace idapbc::cli {

enum ExitCode : int {
  kExitSuccess = 0,
  kExitCheckFailed = 1,
  kExitBadInput = 2,
  kExitInternalError = 3,
};

/// The exit-status paragraph of `idapbc --help`.
extern const char* const kExitCodeHelp;

/// Prints "idapbc: internal error: WHAT" and that it is a bug in idapbc
/// VERSION to stderr; returns kExitInternalError.
int report_internal_error(const std::string& what);

}  // namespace idapbc::cli
