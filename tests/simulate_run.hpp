// What the end-to-end tests of `idapbc simulate` share: a scratch folder per
// test process, reading a file, shell quoting, and running the real
// executable (IDAPBC_EXE) through the shell with its own cache.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace simulate_run {

namespace fs = std::filesystem;

inline std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// `s` as one shell word (the tests' paths hold no single quote).
inline std::string quote(const std::string& s) { return "'" + s + "'"; }

/// <tmp>/<name>_<pid>, emptied and created: call once per process and keep it.
inline fs::path make_scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / (name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

struct Run {
  int status;
  std::string out, err;
};

/// `idapbc <args>` with `cache` as IDAPBC_CACHE_DIR; stdout and stderr go
/// through <dir>/<tag>.out and .err (distinct tags for concurrent runs).
inline Run idapbc_in(const fs::path& dir, const std::string& args, const fs::path& cache,
                     const std::string& tag = "run") {
  const fs::path out = dir / (tag + ".out"), err = dir / (tag + ".err");
  const std::string command = "IDAPBC_CACHE_DIR=" + quote(cache.string()) + " " + quote(IDAPBC_EXE) +
                              " " + args + " > " + quote(out.string()) + " 2> " + quote(err.string());
  const int raw = std::system(command.c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, read(out), read(err)};
}

}  // namespace simulate_run
