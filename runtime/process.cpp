#include "process.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

extern char** environ;

namespace idapbc::runtime {

namespace fs = std::filesystem;

namespace {

/// posix_spawn's file actions, destroyed on every path out.
class FileActions {
 public:
  FileActions() { ::posix_spawn_file_actions_init(&actions_); }
  ~FileActions() { ::posix_spawn_file_actions_destroy(&actions_); }
  FileActions(const FileActions&) = delete;
  FileActions& operator=(const FileActions&) = delete;
  posix_spawn_file_actions_t* get() { return &actions_; }

 private:
  posix_spawn_file_actions_t actions_;
};

bool is_executable_file(const fs::path& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec) && ::access(path.c_str(), X_OK) == 0;
}

}  // namespace

std::optional<fs::path> find_program(const std::string& program) {
  if (program.empty()) return std::nullopt;
  if (program.find('/') != std::string::npos)
    return is_executable_file(program) ? std::optional<fs::path>(program) : std::nullopt;
  const char* path = std::getenv("PATH");
  const std::string dirs = path ? path : "/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    // An empty PATH entry means the current directory (POSIX).
    const fs::path dir = end == start ? fs::path(".") : fs::path(dirs.substr(start, end - start));
    if (is_executable_file(dir / program)) return dir / program;
    start = end + 1;
  }
  return std::nullopt;
}

ProcessResult run_program(const std::vector<std::string>& argv, const fs::path& working_dir,
                          const fs::path& output) {
  ProcessResult result;
  if (argv.empty()) {
    result.failure = "no program given";
    return result;
  }
  const std::optional<fs::path> program = find_program(argv[0]);
  if (!program) {
    result.failure = fmt::format("{} not found", argv[0]);
    return result;
  }
  FileActions actions;
  // Relative to the child's working directory, so resolve them first.
  const fs::path log = fs::absolute(output);
  const fs::path executable = fs::absolute(*program);
  if (!working_dir.empty())
    ::posix_spawn_file_actions_addchdir_np(actions.get(), working_dir.c_str());
  ::posix_spawn_file_actions_addopen(actions.get(), STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  ::posix_spawn_file_actions_addopen(actions.get(), STDOUT_FILENO, log.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  ::posix_spawn_file_actions_adddup2(actions.get(), STDOUT_FILENO, STDERR_FILENO);

  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  if (const int error = ::posix_spawn(&pid, executable.c_str(), actions.get(), nullptr,
                                      args.data(), environ)) {
    result.failure = fmt::format("cannot run {}: {}", argv[0], std::strerror(error));
    return result;
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      result.failure = fmt::format("cannot wait for {}: {}", argv[0], std::strerror(errno));
      return result;
    }
  }
  if (WIFEXITED(status)) {
    result.status = WEXITSTATUS(status);
    // posix_spawn reports a failed chdir or open in the child as exit 127.
  } else if (WIFSIGNALED(status)) {
    result.failure = fmt::format("{} was killed by signal {}", argv[0], WTERMSIG(status));
  }
  return result;
}

std::string shell_quote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::string command_line(const std::vector<std::string>& argv) {
  std::string line;
  for (const std::string& a : argv) line += (line.empty() ? "" : " ") + shell_quote(a);
  return line;
}

}  // namespace idapbc::runtime
