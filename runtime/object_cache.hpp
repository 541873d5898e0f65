// The entries of the simulation cache checked before they are loaded. A
// cached lib<system>.so is dlopen'ed only if it is byte for byte the object
// that was built: its size and FNV-1a hash are recorded in a manifest beside
// it when it is built, and checked on the very descriptor dlopen then loads.
// A truncated or overwritten object (which dlopen would map and crash on,
// SIGBUS or SIGSEGV) is reported and rebuilt instead. Builds of one entry
// are serialized by a lock file, so concurrent runs build it once.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <ostream>
#include <string>
#include <string_view>

#include "shared_object.hpp"

namespace idapbc::runtime {

/// FNV-1a, 64 bits, continuing from `hash` (start from the offset basis).
std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t hash = 14695981039346656037ull);

/// 16 hex digits naming a build configuration: the compiler (its path and,
/// when it exists, the size and time of the file it resolves to, so an
/// upgraded compiler counts as another), its flags and the include folders.
std::string build_key(const std::string& compiler, const std::string& flags,
                      const std::string& include_dirs);

/// build_key of the compiler and flags compile_system uses (build_config.hpp).
std::string current_build_key();

/// <so>.manifest: what write_manifest records about `so`.
std::filesystem::path manifest_path(const std::filesystem::path& so);

/// Records the size and hash of the object at `so` (and the compiler and
/// flags, for people) in manifest_path(so), written atomically. Throws
/// UserError when the object cannot be read or the manifest written.
void write_manifest(const std::filesystem::path& so);

/// The object at `so`, loaded after its bytes were checked against its
/// manifest (and then the ABI and entry checks of LoadedSystem). Returns null
/// and says why in `problem` ("is damaged: ...") when it cannot be used;
/// `problem` is empty when there is no object at all (nothing built yet).
std::unique_ptr<LoadedSystem> load_verified(const std::filesystem::path& so, std::string& problem);

/// An exclusive lock on a cache entry (flock on <entry>/.lock), held while
/// the entry is built: a second run waits, then finds the object built.
class EntryLock {
 public:
  /// Blocks until the lock is held, saying so on `notes` (when given) if
  /// another process holds it. Throws LoadError when the lock file cannot be
  /// created (a read-only cache).
  explicit EntryLock(const std::filesystem::path& entry, std::ostream* notes = nullptr);
  ~EntryLock();
  EntryLock(const EntryLock&) = delete;
  EntryLock& operator=(const EntryLock&) = delete;

 private:
  int fd_ = -1;
};

/// Removes every temporary (".*.tmp-*") in `entry`: under its EntryLock
/// nobody else writes there, so any temporary is a killed run's. Returns how
/// many were removed.
int remove_entry_temporaries(const std::filesystem::path& entry);

}  // namespace idapbc::runtime
