// A user's generated system compiled into a shared object at run time and
// loaded with dlopen (issue 4, "How it runs"): no CMake edit, no rebuild.
// The compiled objects live in a cache keyed by the spec's hash, the tool's
// version and the build (compiler and flags), so the second run of the same
// spec skips the compiler; object_cache.hpp checks an object before loading.
#pragma once

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "user_error.hpp"

#include "system_abi.h"

namespace idapbc::runtime {

/// The compiler rejected the generated code; what() quotes its output, which
/// names the generated file (and the command is given too).
class CompileError : public UserError {
 public:
  using UserError::UserError;
};

/// A shared object that cannot be loaded or does not hold a usable table.
class LoadError : public UserError {
 public:
  using UserError::UserError;
};

/// The root of the cache: $IDAPBC_CACHE_DIR if set and not empty, else
/// $XDG_CACHE_HOME/idapbc, else $HOME/.cache/idapbc. Throws LoadError when
/// none of them is set.
std::filesystem::path cache_root();

/// The cache folder of one spec: <root>/<system>-<spec hash>-<tool version>,
/// followed by -<build> when given (object_cache.hpp's build_key: another
/// compiler or other flags never reuse an object).
std::filesystem::path cache_entry(const std::filesystem::path& root, const std::string& system,
                                  const std::string& spec_hash, const std::string& version,
                                  const std::string& build = {});

/// <entry>/lib<system>.so, the shared object compile_system writes.
std::filesystem::path shared_object_path(const std::filesystem::path& entry,
                                         const std::string& system);

/// The compiler's argv that compiles <entry>/<system>_system.cpp into
/// `output`: the project's compiler and flags (build_config.hpp), -fPIC
/// -shared, -DIDAPBC_SHARED_ENTRY, and the include paths of Eigen, of
/// system_abi.h (install_paths.hpp) and `entry`. Throws UserError when Eigen
/// or system_abi.h cannot be found. It is run without a shell (process.hpp).
std::vector<std::string> compile_command(const std::filesystem::path& entry, const std::string& system,
                            const std::filesystem::path& output);

/// Compiles the generated files in `entry` into shared_object_path(entry,
/// system). The object is written under a temporary name and renamed into
/// place, so an interrupted or failed compile never leaves a half object
/// that a later run would load. Throws CompileError with the command and the
/// compiler's output.
std::filesystem::path compile_system(const std::filesystem::path& entry, const std::string& system);

/// A dlopen'ed system table; the library stays loaded while this lives.
class LoadedSystem {
 public:
  /// dlopen's `path` and calls its idapbc_system_entry. Throws LoadError when
  /// the file does not load, has no entry, returns no table, or its ABI
  /// version differs from IDAPBC_ABI_VERSION. `load_from`, when given, is
  /// what dlopen opens instead ("/proc/self/fd/N", a descriptor whose bytes
  /// were checked); messages still name `path`.
  explicit LoadedSystem(const std::filesystem::path& path, const std::string& load_from = {});

  const idapbc_system& table() const { return *table_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  std::shared_ptr<void> handle_;  // dlclose'd by its deleter
  const idapbc_system* table_ = nullptr;
};

}  // namespace idapbc::runtime
