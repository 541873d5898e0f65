#include "object_cache.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "install_paths.hpp"
#include "output_file.hpp"
#include "runtime_build_config.hpp"
#include "user_error.hpp"

namespace idapbc::runtime {

namespace fs = std::filesystem;

namespace {

constexpr const char* kManifestHeader = "idapbc object manifest 1";

// The compile flags as one line (build_config holds them one argument each).
std::string flags_text() {
  std::string text;
  for (const char* flag : build_config::cxx_flags) text += (text.empty() ? "" : " ") + std::string(flag);
  return text;
}

// An open file descriptor, closed when it goes.
struct Descriptor {
  int fd = -1;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

std::map<std::string, std::string> read_manifest(const fs::path& path) {
  std::ifstream in(path);
  std::map<std::string, std::string> fields;
  std::string line;
  if (!std::getline(in, line) || line != kManifestHeader) return {};
  while (std::getline(in, line)) {
    const auto space = line.find(' ');
    if (space != std::string::npos) fields[line.substr(0, space)] = line.substr(space + 1);
  }
  return fields;
}

// Size and hash of what `fd` holds, read to its end.
bool hash_descriptor(int fd, std::uint64_t& hash, std::uint64_t& bytes) {
  std::vector<char> buffer(1 << 16);
  hash = fnv1a64({});
  bytes = 0;
  while (true) {
    const ssize_t got = ::read(fd, buffer.data(), buffer.size());
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) return false;
    if (got == 0) return true;
    hash = fnv1a64(std::string_view(buffer.data(), static_cast<std::size_t>(got)), hash);
    bytes += static_cast<std::uint64_t>(got);
  }
}

}  // namespace

std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t hash) {
  for (const unsigned char c : bytes) {
    hash ^= c;
    hash *= 1099511628211ull;
  }
  return hash;
}

std::string build_key(const std::string& compiler, const std::string& flags,
                      const std::string& include_dirs) {
  std::string identity = compiler;
  std::error_code ec;
  const fs::path resolved = fs::canonical(compiler, ec);
  struct stat st {};
  if (!ec && ::stat(resolved.c_str(), &st) == 0)
    identity += fmt::format("|{}|{}|{}.{}", resolved.string(), st.st_size, st.st_mtim.tv_sec,
                            st.st_mtim.tv_nsec);
  // The separators keep "a b" + "c" apart from "a" + "b c".
  const std::string text =
      fmt::format("{}\n{}\n{}\n{}", identity, flags, include_dirs, IDAPBC_ABI_VERSION);
  return fmt::format("{:016x}", fnv1a64(text));
}

std::string current_build_key() {
  return build_key(build_config::cxx_compiler, flags_text(),
                   fmt::format("{}|{}", eigen_include_dir().string(),
                               runtime_include_dir().string()));
}

fs::path manifest_path(const fs::path& so) { return fs::path(so.string() + ".manifest"); }

void write_manifest(const fs::path& so) {
  Descriptor d{::open(so.c_str(), O_RDONLY | O_CLOEXEC)};
  std::uint64_t hash = 0, bytes = 0;
  if (d.fd < 0 || !hash_descriptor(d.fd, hash, bytes))
    throw UserError(fmt::format("cannot read {}: {}", so.string(), std::strerror(errno)));
  write_output_file(manifest_path(so),
                    fmt::format("{}\nobject {}\nbytes {}\nfnv1a64 {:016x}\ncompiler {}\nflags {}\n"
                                "include {} {}\n",
                                kManifestHeader, so.filename().string(), bytes, hash,
                                build_config::cxx_compiler, flags_text(),
                                eigen_include_dir().string(), runtime_include_dir().string()));
}

std::unique_ptr<LoadedSystem> load_verified(const fs::path& so, std::string& problem) {
  problem.clear();
  std::error_code ec;
  const bool has_object = fs::exists(so, ec), has_manifest = fs::exists(manifest_path(so), ec);
  if (!has_object && !has_manifest) return nullptr;
  if (!has_object) {
    problem = "is missing (its manifest is there)";
    return nullptr;
  }
  const std::map<std::string, std::string> manifest = read_manifest(manifest_path(so));
  if (manifest.count("bytes") == 0 || manifest.count("fnv1a64") == 0) {
    problem = "has no valid manifest (it may be half-written or from an older idapbc)";
    return nullptr;
  }
  // The checks and dlopen use one descriptor: the bytes checked are the
  // bytes loaded, whatever happens to the path meanwhile.
  Descriptor d{::open(so.c_str(), O_RDONLY | O_CLOEXEC)};
  if (d.fd < 0) {
    problem = fmt::format("cannot be opened: {}", std::strerror(errno));
    return nullptr;
  }
  std::uint64_t hash = 0, bytes = 0;
  if (!hash_descriptor(d.fd, hash, bytes)) {
    problem = fmt::format("cannot be read: {}", std::strerror(errno));
    return nullptr;
  }
  if (std::to_string(bytes) != manifest.at("bytes")) {
    problem = fmt::format("is damaged: it has {} bytes, {} when it was built", bytes,
                          manifest.at("bytes"));
    return nullptr;
  }
  if (fmt::format("{:016x}", hash) != manifest.at("fnv1a64")) {
    problem = "is damaged: its hash differs from the one recorded when it was built";
    return nullptr;
  }
  try {
    return std::make_unique<LoadedSystem>(so, fmt::format("/proc/self/fd/{}", d.fd));
  } catch (const LoadError& e) {
    problem = fmt::format("cannot be used ({})", e.what());
    return nullptr;
  }
}

EntryLock::EntryLock(const fs::path& entry, std::ostream* notes) {
  const fs::path path = entry / ".lock";
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw LoadError(fmt::format("cannot create {}: {}", path.string(), std::strerror(errno)));
  if (::flock(fd_, LOCK_EX | LOCK_NB) == 0) return;
  if (notes && errno == EWOULDBLOCK)
    *notes << fmt::format("idapbc: waiting for another idapbc that is building {} ...\n",
                          entry.string())
           << std::flush;
  while (::flock(fd_, LOCK_EX) != 0) {
    if (errno == EINTR) continue;
    const int error = errno;
    ::close(fd_);
    throw LoadError(fmt::format("cannot lock {}: {}", path.string(), std::strerror(error)));
  }
}

EntryLock::~EntryLock() { ::close(fd_); }  // closing releases the lock

int remove_entry_temporaries(const fs::path& entry) {
  int removed = 0;
  std::error_code ec;
  for (fs::directory_iterator it(entry, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() > 1 && name[0] == '.' && name.find(".tmp-") != std::string::npos) {
      std::error_code ignored;
      removed += fs::remove_all(it->path(), ignored) > 0;
    }
  }
  return removed;
}

}  // namespace idapbc::runtime
