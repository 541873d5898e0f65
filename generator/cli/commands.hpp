// The `idapbc` subcommands. Each returns the process exit code:
// 0 success, 1 a check failed (or, for diff, the files differ), 2 bad input.
#pragma once

#include <string>
#include <vector>

namespace idapbc::cli {

struct CheckArgs {
  std::string spec;
  bool json = false;
  bool show = false;
  bool latex = false;
  std::string derivation = "auto";  ///< auto, symbolic or structured
};
int check(const CheckArgs& args);

struct GenerateArgs {
  std::string spec;
  std::string out_dir;       ///< default generated/<system> (C: generated/<system>/c)
  std::string target = "cpp";
  bool no_cse = false;
  std::string derivation = "auto";  ///< auto, symbolic or structured
  std::string precision = "double";  ///< C target only: double or float
};
int generate(const GenerateArgs& args);

/// Regenerates in memory and prints a unified diff against `out_dir`.
int diff(const GenerateArgs& args);

}  // namespace idapbc::cli
