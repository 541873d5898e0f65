// `idapbc generate`: the files of one system, rendered in memory from
// templates/ and the verified design. Writing them is the caller's business
// (emit/write_files_atomically), so a failure never leaves half an output.
#pragma once

#include <string>
#include <vector>

#include "check/verification.hpp"

namespace idapbc {

enum class Target { Cpp, C };

/// Floating-point type of the C target's code (C++ is double).
enum class Precision { Double, Float };

struct GenerateOptions {
  Target target = Target::Cpp;
  bool cse = true;  ///< common-subexpression elimination (--no-cse turns it off)
  Precision precision = Precision::Double;  ///< C only: --precision float
};

struct GeneratedFile {
  std::string name;  ///< file name inside the output directory
  std::string text;
};

/// The files of `target`: for C++ <name>_controller.hpp, <name>_plant.hpp,
/// <name>_jacobian.hpp, <name>_system.cpp and check_report.txt; for C <name>_controller.h/.c.
/// Throws InputError if the design did not verify.
std::vector<GeneratedFile> generate_files(const Spec& spec, const Verification& verification,
                                          const GenerateOptions& options = {});

/// 64-bit FNV-1a of the spec text, as 16 hex digits (stamped on every file).
std::string spec_hash(const std::string& text);

}  // namespace idapbc
