#include "shared_object.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <fmt/format.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "install_paths.hpp"
#include "process.hpp"
#include "runtime_build_config.hpp"

namespace idapbc::runtime {

namespace fs = std::filesystem;

namespace {

std::string environment(const char* name) {
  const char* value = std::getenv(name);
  return value ? value : "";
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

fs::path cache_root() {
  if (const std::string dir = environment("IDAPBC_CACHE_DIR"); !dir.empty()) return dir;
  if (const std::string dir = environment("XDG_CACHE_HOME"); !dir.empty())
    return fs::path(dir) / "idapbc";
  if (const std::string home = environment("HOME"); !home.empty())
    return fs::path(home) / ".cache" / "idapbc";
  throw LoadError("no cache directory: set IDAPBC_CACHE_DIR (or XDG_CACHE_HOME or HOME)");
}

fs::path cache_entry(const fs::path& root, const std::string& system,
                     const std::string& spec_hash, const std::string& version,
                     const std::string& build) {
  return root / fmt::format("{}-{}-{}{}{}", system, spec_hash, version, build.empty() ? "" : "-",
                            build);
}

fs::path shared_object_path(const fs::path& entry, const std::string& system) {
  return entry / fmt::format("lib{}.so", system);
}

std::vector<std::string> compile_command(const fs::path& entry, const std::string& system,
                                         const fs::path& output) {
  std::vector<std::string> argv = {build_config::cxx_compiler};
  for (const char* flag : build_config::cxx_flags) argv.emplace_back(flag);
  for (const char* arg : {"-fPIC", "-shared", "-DIDAPBC_SHARED_ENTRY"}) argv.emplace_back(arg);
  for (const fs::path& dir : {eigen_include_dir(), runtime_include_dir(), entry})
    argv.push_back("-I" + dir.string());
  argv.push_back((entry / (system + "_system.cpp")).string());
  argv.push_back("-o");
  argv.push_back(output.string());
  return argv;
}

fs::path compile_system(const fs::path& entry, const std::string& system) {
  const fs::path target = shared_object_path(entry, system);
  // The process id keeps two simultaneous runs of the same spec apart; the
  // last rename wins, and both objects are identical.
  const fs::path temp = entry / fmt::format(".lib{}.so.tmp-{}", system, ::getpid());
  const fs::path log = entry / fmt::format(".compile.log.tmp-{}", ::getpid());
  const std::vector<std::string> command = compile_command(entry, system, temp);
  const ProcessResult run = run_program(command, {}, log);
  const std::string output = read_text(log);
  std::error_code ignored;
  fs::remove(log, ignored);
  if (!run.ok()) {
    fs::remove(temp, ignored);
    throw CompileError(fmt::format(
        "compiling the generated {} failed ({}).\ncommand: {}\n{}",
        (entry / (system + "_system.cpp")).string(),
        run.failure.empty() ? fmt::format("exit status {}", run.status) : run.failure,
        command_line(command), output));
  }
  std::error_code ec;
  fs::rename(temp, target, ec);
  if (ec) {
    fs::remove(temp, ignored);
    throw CompileError(fmt::format("cannot move the compiled object to {}: {}", target.string(),
                                   ec.message()));
  }
  return target;
}

LoadedSystem::LoadedSystem(const fs::path& path, const std::string& load_from) : path_(path) {
  // RTLD_LOCAL: two user systems may both define the same internal symbols.
  void* handle = ::dlopen(load_from.empty() ? path.c_str() : load_from.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) throw LoadError(fmt::format("cannot load {}: {}", path.string(), ::dlerror()));
  handle_ = std::shared_ptr<void>(handle, [](void* h) { ::dlclose(h); });
  void* symbol = ::dlsym(handle, IDAPBC_ENTRY_SYMBOL);
  if (!symbol)
    throw LoadError(fmt::format("{} has no {} function", path.string(), IDAPBC_ENTRY_SYMBOL));
  const auto entry = reinterpret_cast<idapbc_system_fn>(symbol);
  table_ = entry();
  if (!table_) throw LoadError(fmt::format("{}: {} returned no table", path.string(),
                                           IDAPBC_ENTRY_SYMBOL));
  if (table_->abi_version != IDAPBC_ABI_VERSION)
    throw LoadError(fmt::format("{} was built for ABI version {}, this runtime has {}",
                                path.string(), table_->abi_version, IDAPBC_ABI_VERSION));
}

}  // namespace idapbc::runtime
