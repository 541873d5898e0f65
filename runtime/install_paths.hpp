// Where the files `idapbc simulate` compiles against are, found from the
// running executable so that an installed prefix can be moved, with the
// source tree as the fallback for the build tree and the tests.
#pragma once

#include <filesystem>
#include <vector>

namespace idapbc::runtime {

/// The running executable (/proc/self/exe, symlinks resolved); empty when
/// the system does not say.
std::filesystem::path executable_path();

/// The directory holding system_abi.h, the first of include_dir_candidates()
/// that has it. Throws UserError naming every place looked at.
std::filesystem::path runtime_include_dir();

/// Where runtime_include_dir() looks, in order: <directory of the
/// executable>/<its relative include directory> (../include/idapbc for an
/// installed idapbc, configured from CMake's install directories), then the
/// source tree's runtime/ (configure time; the build tree has no include/).
std::vector<std::filesystem::path> include_dir_candidates();

/// Eigen's headers, as configured; throws UserError when they are not there
/// (an installed idapbc on a machine without libeigen3-dev).
std::filesystem::path eigen_include_dir();

}  // namespace idapbc::runtime
