// `idapbc list [--dir systems]`: the system specs of a directory, one line
// each (name, title, n, m, k, description), sorted by name.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace idapbc::cli {

struct ListArgs {
  std::string dir = "systems";
};

/// Registers the `list` subcommand on `app`, filling `args`.
CLI::App* add_list_command(CLI::App& app, ListArgs& args);

/// Loads every *.toml of the directory and prints the table. A spec that
/// does not load is reported on stderr (file:line:column) and the others are
/// still listed; the exit code is then 2, as it is when the directory does not
/// exist. 0 otherwise.
int list(const ListArgs& args);

}  // namespace idapbc::cli
