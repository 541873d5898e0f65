#include "install_paths.hpp"

#include <fmt/format.h>

#include <string>

#include "runtime_build_config.hpp"
#include "user_error.hpp"

namespace idapbc::runtime {

namespace fs = std::filesystem;

fs::path executable_path() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : self;
}

std::vector<fs::path> include_dir_candidates() {
  std::vector<fs::path> dirs;
  if (const fs::path exe = executable_path(); !exe.empty())
    dirs.push_back((exe.parent_path() / build_config::include_dir_from_bindir).lexically_normal());
  dirs.emplace_back(build_config::source_runtime_dir);
  return dirs;
}

fs::path runtime_include_dir() {
  std::string looked;
  for (const fs::path& dir : include_dir_candidates()) {
    std::error_code ec;
    if (fs::is_regular_file(dir / "system_abi.h", ec)) return dir;
    looked += fmt::format("\n  {}", dir.string());
  }
  throw UserError(fmt::format(
      "cannot find system_abi.h, which a spec that is not shipped is compiled against; looked "
      "in:{}\n(reinstall idapbc: the header belongs in <prefix>/include/idapbc)",
      looked));
}

fs::path eigen_include_dir() {
  const fs::path dir = build_config::eigen_include_dir;
  std::error_code ec;
  if (!fs::is_directory(dir / "Eigen", ec))
    throw UserError(fmt::format(
        "Eigen's headers are not in {}, where idapbc was built against them; a spec that is not "
        "shipped cannot be compiled without them (Debian: apt-get install libeigen3-dev)",
        dir.string()));
  return dir;
}

}  // namespace idapbc::runtime
