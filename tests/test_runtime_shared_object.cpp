// runtime/shared_object.hpp: where the cache is, compiling a generated
// system into a shared object with the project's compiler and flags, loading
// it, and the errors a user sees when either step fails.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "object_cache.hpp"
#include "shared_object.hpp"
#include "stale_files.hpp"

namespace {

namespace fs = std::filesystem;
using namespace idapbc::runtime;

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() /
                     ("idapbc_test_shared_object_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A minimal table (sizes and names only): enough to load and inspect.
std::string tiny_system(int abi_version) {
  return "#include \"system_abi.h\"\n"
         "static const idapbc_system table = {" + std::to_string(abi_version) +
         ", \"tiny\", \"Tiny\", \"0123456789abcdef\", \"0.1.0\", 1, 1, 0, 0};\n"
         "extern \"C\" const idapbc_system* idapbc_system_entry(void) { return &table; }\n";
}

// Restores an environment variable when the test is done with it.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old, had_ = true;
    if (value)
      ::setenv(name, value, 1);
    else
      ::unsetenv(name);
  }
  ~ScopedEnv() {
    if (had_)
      ::setenv(name_, old_.c_str(), 1);
    else
      ::unsetenv(name_);
  }

 private:
  const char* name_;
  std::string old_;
  bool had_ = false;
};

}  // namespace

TEST_CASE("the cache lives in $IDAPBC_CACHE_DIR, else $XDG_CACHE_HOME/idapbc, else ~/.cache/idapbc") {
  ScopedEnv home("HOME", "/home/someone");
  {
    ScopedEnv xdg("XDG_CACHE_HOME", nullptr);
    ScopedEnv own("IDAPBC_CACHE_DIR", nullptr);
    CHECK(cache_root() == fs::path("/home/someone/.cache/idapbc"));
  }
  {
    ScopedEnv xdg("XDG_CACHE_HOME", "/var/cache/me");
    ScopedEnv own("IDAPBC_CACHE_DIR", "");  // empty counts as unset
    CHECK(cache_root() == fs::path("/var/cache/me/idapbc"));
  }
  {
    ScopedEnv xdg("XDG_CACHE_HOME", "/var/cache/me");
    ScopedEnv own("IDAPBC_CACHE_DIR", "/tmp/c");
    CHECK(cache_root() == fs::path("/tmp/c"));
  }
  {
    ScopedEnv none("HOME", nullptr);
    ScopedEnv xdg("XDG_CACHE_HOME", nullptr);
    ScopedEnv own("IDAPBC_CACHE_DIR", nullptr);
    CHECK_THROWS_AS(cache_root(), LoadError);
  }
  CHECK(cache_entry("/c", "pendulum", "00ff", "0.1.0") == fs::path("/c/pendulum-00ff-0.1.0"));
  CHECK(shared_object_path("/c/e", "pendulum") == fs::path("/c/e/libpendulum.so"));
}

TEST_CASE("a generated system is compiled into a shared object and loaded") {
  const fs::path entry = scratch("tiny");
  std::ofstream(entry / "tiny_system.cpp") << tiny_system(IDAPBC_ABI_VERSION);
  const std::vector<std::string> command = compile_command(entry, "tiny", entry / "libtiny.so");
  // One argument each (no shell splits them): the flags are whole words.
  for (const char* flag : {"-shared", "-fPIC", "-DIDAPBC_SHARED_ENTRY", "-std=c++17"})
    CHECK(std::count(command.begin(), command.end(), flag) == 1);
  CHECK(command.back() == (entry / "libtiny.so").string());
  const fs::path so = compile_system(entry, "tiny");
  CHECK(so == entry / "libtiny.so");
  // Only the object is left: no temporary or log files.
  int files = 0;
  for (const auto& f : fs::directory_iterator(entry)) files += f.is_regular_file();
  CHECK(files == 2);

  const LoadedSystem loaded(so);
  CHECK(std::string(loaded.table().name) == "tiny");
  CHECK(std::string(loaded.table().spec_hash) == "0123456789abcdef");
  CHECK(loaded.table().n == 1);
}

TEST_CASE("a compiler error names the generated file and quotes the compiler") {
  const fs::path entry = scratch("broken");
  std::ofstream(entry / "broken_system.cpp") << "#include \"system_abi.h\"\nint f() { return nope; }\n";
  try {
    compile_system(entry, "broken");
    FAIL("broken code compiled");
  } catch (const CompileError& e) {
    const std::string what = e.what();
    CHECK_THAT(what, Catch::Contains("compiling the generated " +
                                     (entry / "broken_system.cpp").string() + " failed"));
    CHECK_THAT(what, Catch::Contains("nope"));         // the compiler's own diagnostic
    CHECK_THAT(what, Catch::Contains("broken_system.cpp:2"));  // with file and line
  }
  CHECK_FALSE(fs::exists(entry / "libbroken.so"));
}

TEST_CASE("objects that are not usable systems are refused with the reason") {
  CHECK_THROWS_WITH(LoadedSystem("/nonexistent/libx.so"), Catch::Contains("cannot load /nonexistent/libx.so"));

  const fs::path entry = scratch("old");
  std::ofstream(entry / "old_system.cpp") << tiny_system(IDAPBC_ABI_VERSION + 98);
  const fs::path so = compile_system(entry, "old");
  CHECK_THROWS_WITH(LoadedSystem(so), Catch::Contains("ABI version " +
                                                      std::to_string(IDAPBC_ABI_VERSION + 98)));

  const fs::path none = scratch("none");
  std::ofstream(none / "none_system.cpp") << "extern \"C\" int something_else() { return 1; }\n";
  CHECK_THROWS_WITH(LoadedSystem(compile_system(none, "none")),
                    Catch::Contains("has no idapbc_system_entry"));
}

// ------------------------------------------------------------ the cache

TEST_CASE("the cache key names the build: another compiler or other flags, another entry") {
  CHECK(cache_entry("/c", "pendulum", "00ff", "0.1.0", "abcd") == fs::path("/c/pendulum-00ff-0.1.0-abcd"));
  CHECK(fnv1a64("a") == 0xaf63dc4c8601ec8cull);  // the FNV-1a test vector
  const std::string key = build_key("/usr/bin/c++", "-O3", "/i");
  CHECK(key.size() == 16);
  CHECK(build_key("/usr/bin/c++", "-O3", "/i") == key);
  CHECK(build_key("/usr/bin/c++", "-O2", "/i") != key);
  CHECK(build_key("/usr/bin/clang++", "-O3", "/i") != key);
  CHECK(build_key("/usr/bin/c++", "-O3", "/j") != key);
  CHECK(current_build_key() == current_build_key());
}

TEST_CASE("a cached object is loaded only if its bytes are the ones built") {
  const fs::path entry = scratch("verified");
  std::ofstream(entry / "tiny_system.cpp") << tiny_system(IDAPBC_ABI_VERSION);
  const fs::path so = entry / "libtiny.so";
  std::string problem = "stale";
  CHECK(load_verified(so, problem) == nullptr);
  CHECK(problem.empty());  // nothing built yet is not a problem

  compile_system(entry, "tiny");
  CHECK(load_verified(so, problem) == nullptr);
  CHECK_THAT(problem, Catch::Contains("no valid manifest"));
  write_manifest(so);
  {
    const auto loaded = load_verified(so, problem);
    REQUIRE(loaded);
    CHECK(problem.empty());
    CHECK(std::string(loaded->table().name) == "tiny");
    CHECK(loaded->path() == so);
  }

  std::ifstream in(so, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // Half of it: dlopen would map it and die of SIGBUS.
  fs::resize_file(so, bytes.size() / 2);
  CHECK(load_verified(so, problem) == nullptr);
  CHECK(problem == "is damaged: it has " + std::to_string(bytes.size() / 2) + " bytes, " +
                       std::to_string(bytes.size()) + " when it was built");
  // An ELF header and garbage of the right size: SIGSEGV in dlopen before.
  std::ofstream(so, std::ios::binary) << bytes.substr(0, 64) << std::string(bytes.size() - 64, 'Z');
  CHECK(load_verified(so, problem) == nullptr);
  CHECK(problem == "is damaged: its hash differs from the one recorded when it was built");
}

TEST_CASE("an entry's temporaries are removed under its lock") {
  const fs::path entry = scratch("temporaries");
  std::ofstream(entry / ".libx.so.tmp-999999") << "half";
  std::ofstream(entry / ".x_system.cpp.tmp-Ab12Cd") << "half";  // write_files_atomically's
  std::ofstream(entry / "x_system.cpp") << "kept";
  const EntryLock lock(entry);
  CHECK(remove_entry_temporaries(entry) == 2);
  CHECK(fs::exists(entry / "x_system.cpp"));
  CHECK(fs::exists(entry / ".lock"));
  CHECK_THROWS_WITH(EntryLock(entry / "missing"), Catch::Contains("cannot create"));
}

TEST_CASE("temporary names carry their process id") {
  CHECK(temporary_owner(".adaptive.csv.tmp-123") == 123L);
  CHECK(temporary_owner(".case1.old-45") == 45L);
  CHECK_FALSE(temporary_owner("adaptive.csv.tmp-123"));  // not hidden: not ours
  CHECK_FALSE(temporary_owner(".x.tmp-12a"));
  CHECK_FALSE(temporary_owner(".lock"));
  CHECK(temporary_name("case1") == ".case1.tmp-" + std::to_string(::getpid()));
  CHECK(process_alive(::getpid()));
  CHECK_FALSE(process_alive(0));
}
