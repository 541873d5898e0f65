// `idapbc init NAME [--dof N --inputs M] [-o FILE]`: writes a commented spec
// skeleton for a new system (format: docs/spec-format.md), to systems/NAME.toml
// in a checkout and to NAME.toml anywhere else.
//
// The skeleton loads as written: its placeholders are a valid model
// (identity M, zero V, the last m coordinates actuated) and a valid design
// (M_d = M, V_d = 0, J2 = "solve", Kv = kv I, viscous friction on every
// joint as the uncertainty). `idapbc check` then fails on the Hessian of
// V_d, which has no strict minimum, until the user writes their own model and
// design; the comments say what each field is.
#pragma once

#include <CLI/CLI.hpp>

#include <filesystem>
#include <string>

namespace idapbc::cli {

struct InitArgs {
  std::string name;   ///< the system's name, a valid spec identifier
  int dof = 2;        ///< n, the number of generalized coordinates
  int inputs = 1;     ///< m, the number of control inputs (1 <= m <= n)
  std::string out;    ///< default: default_spec_path(name)
};

/// systems/<name>.toml when the working directory has a systems/ folder (a
/// checkout, or a project laid out like one), else <name>.toml.
std::filesystem::path default_spec_path(const std::string& name);

/// The skeleton's text for `name` with n = `dof`, m = `inputs`. Throws
/// std::invalid_argument when the name or the sizes are not acceptable
/// (the message says why).
std::string spec_skeleton(const std::string& name, int dof, int inputs);

/// Registers the `init` subcommand on `app`, filling `args`.
CLI::App* add_init_command(CLI::App& app, InitArgs& args);

/// Writes the skeleton; never overwrites a file. Returns 0, or 2 for a bad
/// name, bad sizes, an existing file or a directory that does not exist
/// (one line on stderr, nothing written), 3 if the skeleton does not load.
int init(const InitArgs& args);

}  // namespace idapbc::cli
