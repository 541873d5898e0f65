#include "shell.hpp"

#include <sys/wait.h>

#include <cstdlib>

namespace idapbc::runtime {

std::string shell_quote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

int run_shell(const std::string& command) {
  const int status = std::system(command.c_str());
  if (status == -1 || !WIFEXITED(status)) return -1;
  return WEXITSTATUS(status);
}

bool program_available(const std::string& program) {
  return run_shell("command -v " + shell_quote(program) + " > /dev/null 2>&1") == 0;
}

}  // namespace idapbc::runtime
