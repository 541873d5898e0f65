#include "emit/atomic_files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <set>
#include <system_error>

namespace idapbc {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& what, const std::string& path, int error) {
  throw OutputError("cannot " + what + " " + path + ": " + std::strerror(error));
}

/// The process umask (reading it means setting it, briefly).
mode_t current_umask() {
  const mode_t mask = ::umask(0022);
  ::umask(mask);
  return mask;
}

/// Temp files written so far; removed on destruction unless committed.
class TempFiles {
 public:
  ~TempFiles() {
    for (const std::string& path : paths_) ::unlink(path.c_str());
  }
  void add(std::string path) { paths_.push_back(std::move(path)); }
  void forget_first() { paths_.erase(paths_.begin()); }

 private:
  std::vector<std::string> paths_;
};

void check_name(const std::string& name, std::set<std::string>& seen) {
  if (name.empty() || name == "." || name == ".." || name.find('/') != std::string::npos ||
      name.find('\0') != std::string::npos)
    throw OutputError("invalid output file name \"" + name + "\": expected a plain file name");
  if (!seen.insert(name).second) throw OutputError("output file " + name + " is listed twice");
}

void check_target(const std::string& path) {
  struct stat info {};
  if (::lstat(path.c_str(), &info) != 0) {
    if (errno == ENOENT) return;
    fail("inspect", path, errno);
  }
  if (!S_ISREG(info.st_mode) && !S_ISLNK(info.st_mode))
    throw OutputError("cannot write " + path + ": it exists and is not a regular file");
}

void write_all(int fd, const std::string& content, const std::string& path) {
  const char* data = content.data();
  size_t left = content.size();
  while (left > 0) {
    const ssize_t written = ::write(fd, data, left);
    if (written < 0) {
      if (errno == EINTR) continue;
      fail("write", path, errno);
    }
    data += written;
    left -= static_cast<size_t>(written);
  }
}

/// Writes `content` to a new temp file next to `target`; returns its path.
std::string write_temp(const std::string& directory, const std::string& name, const std::string& content,
                       mode_t mode, TempFiles& temps) {
  std::string path = directory + "/." + name + ".tmp-XXXXXX";
  const int fd = ::mkstemp(path.data());
  if (fd < 0) fail("create a temporary file in", directory, errno);
  temps.add(path);
  try {
    write_all(fd, content, path);
    if (::fchmod(fd, mode) != 0) fail("set the mode of", path, errno);
    if (::fsync(fd) != 0) fail("flush", path, errno);
  } catch (...) {
    ::close(fd);
    throw;
  }
  if (::close(fd) != 0) fail("close", path, errno);
  return path;
}

void sync_directory(const std::string& directory) {
  const int fd = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return;  // durability only; the files are already in place
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

void write_files_atomically(const std::string& directory,
                            const std::vector<std::pair<std::string, std::string>>& files) {
  std::set<std::string> seen;
  for (const auto& file : files) check_name(file.first, seen);

  std::error_code error;
  fs::create_directories(directory, error);
  if (error) throw OutputError("cannot create directory " + directory + ": " + error.message());
  if (!fs::is_directory(directory))
    throw OutputError("cannot write into " + directory + ": it is not a directory");
  for (const auto& file : files) check_target(directory + "/" + file.first);

  const mode_t mode = 0666 & ~current_umask();
  TempFiles temps;
  std::vector<std::string> temp_paths;
  for (const auto& [name, content] : files) temp_paths.push_back(write_temp(directory, name, content, mode, temps));

  std::string replaced;
  for (size_t i = 0; i < files.size(); ++i) {
    const std::string target = directory + "/" + files[i].first;
    if (::rename(temp_paths[i].c_str(), target.c_str()) != 0) {
      const int reason = errno;
      throw OutputError("cannot rename " + temp_paths[i] + " to " + target + ": " + std::strerror(reason) +
                        (replaced.empty() ? std::string() : " (already replaced:" + replaced + ")"));
    }
    temps.forget_first();
    replaced += " " + files[i].first;
  }
  sync_directory(directory);
}

}  // namespace idapbc
