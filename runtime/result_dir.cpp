#include "result_dir.hpp"

#include <fcntl.h>
#include <stdio.h>

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "stale_files.hpp"
#include "user_error.hpp"

namespace idapbc::runtime {

namespace fs = std::filesystem;

namespace {

// `dir` without a trailing slash: "out/" names the folder "out".
fs::path normalized(const fs::path& dir) {
  fs::path d = dir.lexically_normal();
  if (d.filename().empty()) d = d.parent_path();
  return d;
}

bool written_by_idapbc(const fs::directory_entry& entry) {
  const std::string name = entry.path().filename().string();
  if (temporary_owner(name)) return true;
  if (!entry.is_regular_file()) return false;
  const std::string ext = entry.path().extension().string();
  return ext == ".csv" || ext == ".json" || ext == ".gp" || ext == ".png" || ext == ".log";
}

}  // namespace

void check_replaceable(const fs::path& dir) {
  const fs::path d = normalized(dir);
  if (d.empty() || d.filename().empty() || d.filename() == "." || d.filename() == "..")
    throw UserError(
        fmt::format("the output folder '{}' must be named: idapbc replaces it as a whole", dir.string()));
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(d, ec);
  if (ec || !fs::exists(status)) return;
  if (!fs::is_directory(status))
    throw UserError(fmt::format("the output folder {} exists and is not a folder", d.string()));
  for (const fs::directory_entry& entry : fs::directory_iterator(d, ec))
    if (!written_by_idapbc(entry))
      throw UserError(fmt::format(
          "the output folder {} holds '{}', which idapbc did not write; results replace the "
          "whole folder, so give a new or empty one with --out",
          d.string(), entry.path().filename().string()));
  if (ec)
    throw UserError(fmt::format("cannot read the output folder {}: {}", d.string(), ec.message()));
}

ResultDir::ResultDir(const fs::path& dir) : destination_(normalized(dir)) {
  check_replaceable(destination_);
  fs::path parent = destination_.parent_path();
  if (parent.empty()) parent = ".";
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec)
    throw UserError(fmt::format("cannot create {}: {}", parent.string(), ec.message()));
  // A killed run of this folder, and the summary.md of a killed --all.
  remove_stale_temporaries(parent, {destination_.filename().string(), "summary.md"});
  staging_ = parent / temporary_name(destination_.filename().string());
  fs::remove_all(staging_, ec);  // a leftover of an earlier process with this pid
  if (!fs::create_directory(staging_, ec) || ec)
    throw UserError(fmt::format("cannot create {}: {}", staging_.string(),
                                         ec ? ec.message() : "it exists"));
}

ResultDir::~ResultDir() {
  if (committed_) return;
  std::error_code ignored;
  fs::remove_all(staging_, ignored);
}

void ResultDir::commit() {
  const auto fail = [&](int error) {
    throw UserError(
        fmt::format("cannot move the results into {}: {}", destination_.string(), std::strerror(error)));
  };
  const auto unsupported = [](int error) { return error == EINVAL || error == ENOSYS; };
  if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, destination_.c_str(), RENAME_NOREPLACE) == 0) {
    committed_ = true;
    return;
  }
  std::error_code ignored;
  if (errno == EEXIST) {
    // The destination exists: swap in one step, then the previous run (now
    // at the staging name) goes.
    if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, destination_.c_str(), RENAME_EXCHANGE) == 0) {
      committed_ = true;
      fs::remove_all(staging_, ignored);
      return;
    }
    if (!unsupported(errno)) fail(errno);
  } else if (!unsupported(errno)) {
    fail(errno);
  }
  // A file system without these renameat2 flags: two renames, the
  // destination briefly absent (never mixed).
  const fs::path old = destination_.parent_path() / temporary_name(destination_.filename().string(), "old");
  if (fs::exists(destination_, ignored) && std::rename(destination_.c_str(), old.c_str()) != 0) fail(errno);
  if (std::rename(staging_.c_str(), destination_.c_str()) != 0) fail(errno);
  committed_ = true;
  fs::remove_all(old, ignored);
}

}  // namespace idapbc::runtime
