#include "cli/init_command.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <set>
#include <stdexcept>
#include <vector>

#include "cli/exit_codes.hpp"
#include "spec/diagnostics.hpp"
#include "spec/identifiers.hpp"
#include "spec/spec_loader.hpp"

namespace idapbc::cli {

namespace {

using Rows = std::vector<std::vector<std::string>>;

/// `key = [["a", "b"],\n       ["c", "d"]]` with the columns lined up, as
/// the shipped specs write their matrices.
std::string toml_matrix(const std::string& key, const Rows& rows) {
  std::vector<std::size_t> width(rows.empty() ? 0 : rows.front().size(), 0);
  for (const auto& row : rows)
    for (std::size_t j = 0; j < row.size(); ++j) width[j] = std::max(width[j], row[j].size() + 3);
  const std::string indent(key.size() + 4, ' ');
  std::string out = key + " = [";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (i > 0) out += ",\n" + indent;
    out += "[";
    for (std::size_t j = 0; j < rows[i].size(); ++j) {
      const std::string entry = "\"" + rows[i][j] + "\"";
      if (j + 1 == rows[i].size()) {
        out += entry;
      } else {
        out += entry + ",";
        out += std::string(width[j] - entry.size(), ' ');
      }
    }
    out += "]";
  }
  return out + "]\n";
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + items[i];
  return out;
}

/// ["a", "b"]
std::string toml_strings(std::vector<std::string> items) {
  for (std::string& item : items) item = "\"" + item + "\"";
  return "[" + join(items) + "]";
}

/// [value, value, ...], `count` times.
std::string toml_numbers(std::size_t count, const std::string& value) {
  return "[" + join(std::vector<std::string>(count, value)) + "]";
}

/// `code` with `# comment` after it, the comments of a block lined up.
std::string commented(const std::string& code, const std::string& comment) {
  constexpr std::size_t kColumn = 28;
  const std::size_t pad = code.size() < kColumn ? kColumn - code.size() : 1;
  return code + std::string(pad, ' ') + "# " + comment + "\n";
}

/// The n x n identity, or `diag` on the diagonal.
Rows diagonal(std::size_t n, const std::vector<std::string>& diag) {
  Rows rows(n, std::vector<std::string>(n, "0"));
  for (std::size_t i = 0; i < n; ++i) rows[i][i] = diag[i];
  return rows;
}

/// Every name the skeleton declares, derived ones included, so that NAME
/// can be refused before writing a spec that would not load.
std::set<std::string> skeleton_names(std::size_t n, std::size_t m) {
  std::set<std::string> names = {"kp", "kv", "start"};
  for (std::size_t i = 1; i <= n; ++i) {
    for (const char* suffix : {"", "_dot", "_ddot"}) names.insert(fmt::format("q{}{}", i, suffix));
    names.insert(fmt::format("p{}", i));
    names.insert(fmt::format("beta{}", i));
    names.insert(fmt::format("beta{}_hat", i));
  }
  for (std::size_t j = 1; j <= m; ++j) names.insert(fmt::format("u{}", j));
  return names;
}

/// `name` with control characters escaped, so that the one-line error about
/// a hostile NAME stays one line.
std::string printable(const std::string& name) {
  std::string out;
  for (const char c : name) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte == 0x7f)
      out += fmt::format("\\x{:02x}", byte);
    else
      out += c;
  }
  return out;
}

}  // namespace

std::string spec_skeleton(const std::string& name, int dof, int inputs) {
  if (const std::string problem = name_problem(name); !problem.empty())
    throw std::invalid_argument(fmt::format("invalid NAME '{}': {}", printable(name), problem));
  if (dof < 1) throw std::invalid_argument(fmt::format("--dof must be at least 1, got {}", dof));
  if (inputs < 1 || inputs > dof)
    throw std::invalid_argument(
        fmt::format("--inputs must be between 1 and --dof ({}), got {}", dof, inputs));
  const auto n = static_cast<std::size_t>(dof);
  const auto m = static_cast<std::size_t>(inputs);
  if (skeleton_names(n, m).count(name))
    throw std::invalid_argument(
        fmt::format("invalid NAME '{}': the skeleton uses that name for one of its symbols", name));

  std::vector<std::string> q, p, u, beta, beta_labels, ones, velocities;
  for (std::size_t i = 1; i <= n; ++i) {
    q.push_back(fmt::format("q{}", i));
    p.push_back(fmt::format("p{}", i));
    beta.push_back(fmt::format("beta{}", i));
    beta_labels.push_back(fmt::format("viscous friction on q{}", i));
    ones.push_back("1");
    velocities.push_back(fmt::format("q{}_dot", i));
  }
  for (std::size_t j = 1; j <= m; ++j) u.push_back(fmt::format("u{}", j));
  // G = [0; I_m]: the last m coordinates are actuated.
  Rows G(n, std::vector<std::string>(m, "0"));
  for (std::size_t j = 0; j < m; ++j) G[n - m + j][j] = "1";
  Rows Kv(m, std::vector<std::string>(m, "0"));
  for (std::size_t j = 0; j < m; ++j) Kv[j][j] = "kv";

  std::string s;
  s += fmt::format(
      "# {0}: system spec skeleton written by `idapbc init` (n = {1}, m = {2}).\n"
      "# Every field is described in docs/spec-format.md.\n"
      "#\n"
      "# The placeholders below make a spec that loads: identity inertia M, zero\n"
      "# potential V, the last m coordinates actuated, M_d = M and V_d = 0.\n"
      "# `idapbc check` fails on \"Hess V_d(q*) > 0\" until V_d has a strict minimum\n"
      "# at q_star. Replace [model] by your system's equations and [design] by your\n"
      "# IDA-PBC design, then run `idapbc check` until every line passes.\n"
      "#\n"
      "# Expressions are strings over the names declared in this file, their\n"
      "# velocities <q>_dot and accelerations <q>_ddot, and pi; operators + - * / ^,\n"
      "# functions sin cos tan asin acos atan sinh cosh tanh asinh acosh atanh exp\n"
      "# log sqrt abs pow. Decimal numbers are exact (0.1 is 1/10).\n"
      "\n"
      "name = \"{0}\"\n"
      "{4}"
      "description = \"New system from idapbc init: model and design still to be written\"\n"
      "\n"
      "# One momentum name per coordinate, in the same order: p = M(q) q_dot.\n"
      "momenta = {3}\n",
      name, n, m, toml_strings(p),
      commented("title = \"" + name + "\"", "shown in reports and plots"));

  s += "\n# The generalized coordinates q, in order. Each also declares <name>_dot and\n"
       "# <name>_ddot. `domain` is the open box the numeric checks sample (numbers or\n"
       "# constant expressions such as \"-pi\"); keep it where the model is valid.\n";
  for (std::size_t i = 0; i < n; ++i)
    s += fmt::format(
        "[[coordinates]]\n"
        "name = \"{0}\"\n"
        "{2}"
        "{3}"
        "domain = [-1, 1]\n\n",
        q[i], i + 1, commented(fmt::format("label = \"coordinate {}\"", i + 1), "for plots"),
        commented("unit = \"\"", "e.g. \"m\" or \"rad\""));

  s += "# Physical parameters with nominal values, one [[parameters]] block each.\n"
       "# `positive = true` lets the simplifier use it (sqrt(L^2) = L). Example:\n"
       "# [[parameters]]\n"
       "# name = \"g\"\n"
       "# label = \"gravitational acceleration\"\n"
       "# unit = \"m/s^2\"\n"
       "# value = 9.81\n"
       "# positive = true\n"
       "\n"
       "# Controller gains with defaults (positive unless `positive = false`); V_d,\n"
       "# J2 and Kv may use them, scenarios may change them with `set`.\n"
       "[[gains]]\n"
       "name = \"kp\"\n"
       "label = \"potential shaping gain\"\n"
       "value = 1\n"
       "\n"
       "[[gains]]\n"
       "name = \"kv\"\n"
       "label = \"damping injection gain\"\n"
       "value = 1\n"
       "\n"
       "# Design constants: numbers of the controller that M_d may use too (the\n"
       "# plant M, V, G, Phi may not); tunable with `set` and `--set`.\n"
       "# [[design_constants]]\n"
       "# name = \"a\"\n"
       "# value = 1\n"
       "\n"
       "# Named subexpressions, in order, each using what is declared and the ones\n"
       "# above it; any field may use them (docs/spec-format.md, Definitions).\n"
       "# [definitions]\n"
       "# r2 = \"q1^2 + 1\"\n"
       "\n"
       "# The control inputs, one per column of G.\n";
  for (std::size_t j = 0; j < m; ++j)
    s += fmt::format(
        "[[inputs]]\n"
        "name = \"{0}\"\n"
        "label = \"input {1}\"\n"
        "unit = \"\"\n\n",
        u[j], j + 1);

  s += "[model]\n"
       "# Inertia matrix M(q): n x n, symmetric, positive definite; coordinates and\n"
       "# parameters only. Placeholder: the identity.\n";
  s += toml_matrix("M", diagonal(n, ones));
  s += "# Potential energy V(q). Placeholder: 0.\n"
       "V = \"0\"\n"
       "# Input matrix G(q): n x m, full column rank. Placeholder: the last m\n"
       "# coordinates are actuated.\n";
  s += toml_matrix("G", G);

  s += "\n[design]\n"
       "# Desired inertia M_d(q): n x n, symmetric, positive definite on the domain,\n"
       "# solving the kinetic matching PDE with J2. Placeholder: M_d = M.\n";
  s += toml_matrix("M_d", diagonal(n, ones));
  s += "# Desired potential V_d(q) (may use gains): must solve the potential matching\n"
       "# PDE and have a strict minimum at q_star. Placeholder: 0, which has no\n"
       "# strict minimum, so `idapbc check` fails here until you write yours.\n"
       "V_d = \"0\"\n"
       "# \"solve\": derived from the kinetic PDE; or an explicit skew n x n matrix in\n"
       "# coordinates, momenta, parameters and gains.\n"
       "J2 = \"solve\"\n"
       "# Damping injection: m x m, symmetric, positive definite.\n";
  s += toml_matrix("Kv", Kv);
  s += fmt::format(
      "# The equilibrium q* to stabilize: constant expressions in the parameters.\n"
      "q_star = {}\n"
      "# The box of every momentum sampled by the kinetic-PDE certificate.\n"
      "momentum_domain = [-1, 1]\n",
      toml_numbers(n, "\"0\""));

  s += "\n[uncertainty]\n"
       "# The true plant is p_dot = -grad_q H + G u - Phi^T beta. Row i of Phi holds\n"
       "# the coefficients of beta_i in the n momentum equations; it may use\n"
       "# coordinates, velocities, accelerations (affinely) and parameters.\n"
       "# Placeholder: viscous friction on every joint. Say here which terms are\n"
       "# matched (in the range of G) and which are not.\n";
  s += fmt::format("parameters = {}\n", toml_strings(beta));
  s += fmt::format("labels = {}\n", toml_strings(beta_labels));
  s += toml_matrix("Phi", diagonal(n, velocities));
  s += commented("gamma = " + toml_numbers(n, "0.1"), "adaptation gains: Gamma = diag(gamma) > 0");
  s += commented("law = \"matched\"", "or \"paper\" (docs/mathematics.md §8)");

  std::vector<std::string> q0(n, "0");
  q0[0] = "0.1";
  s += fmt::format(
      "\n# Closed-loop simulations: initial state, estimates, true parameters, horizon.\n"
      "[[scenarios]]\n"
      "name = \"start\"\n"
      "title = \"From a small offset of q1\"\n"
      "t_end = 10\n"
      "q0 = {}\n"
      "p0 = {}\n"
      "beta_hat0 = {}\n"
      "beta_true = {}\n",
      "[" + join(q0) + "]", toml_numbers(n, "0"),
      toml_numbers(n, "0"), toml_numbers(n, "0.1"));
  return s;
}

std::filesystem::path default_spec_path(const std::string& name) {
  // A checkout (or a project laid out like one) keeps its specs in systems/;
  // anywhere else the spec goes where the user is.
  std::error_code ec;
  const std::filesystem::path file = name + ".toml";
  return std::filesystem::is_directory("systems", ec) ? "systems" / file : file;
}

CLI::App* add_init_command(CLI::App& app, InitArgs& args) {
  CLI::App* cmd = app.add_subcommand(
      "init", "Write a commented spec skeleton for a new system (it loads; check says what to fill in)");
  cmd->add_option("NAME", args.name, "System name (an identifier)")->required();
  cmd->add_option("--dof", args.dof, "Number of generalized coordinates n (default 2)");
  cmd->add_option("--inputs", args.inputs, "Number of control inputs m, 1 <= m <= n (default 1)");
  cmd->add_option("-o,--out", args.out, "Spec file to write (default systems/NAME.toml where ./systems exists, else NAME.toml)");
  return cmd;
}

int init(const InitArgs& args) {
  std::string text;
  try {
    text = spec_skeleton(args.name, args.dof, args.inputs);
  } catch (const std::invalid_argument& e) {
    std::cerr << "idapbc init: error: " << e.what() << "\n";
    return 2;
  }
  const std::filesystem::path out = args.out.empty() ? default_spec_path(args.name)
                                                    : std::filesystem::path(args.out);
  // The promise of init: what it writes loads. A failure here is a bug in
  // spec_skeleton, reported before anything reaches the disk.
  try {
    load_spec_text(text, out.string());
  } catch (const InputError& e) {
    return report_internal_error(std::string("the skeleton of init does not load:\n") + e.what());
  }

  std::error_code ec;
  if (std::filesystem::exists(out, ec)) {
    std::cerr << out.string() << ": error: already exists; not overwritten (choose another NAME "
              << "or -o FILE)\n";
    return 2;
  }
  const std::filesystem::path dir = out.parent_path().empty() ? "." : out.parent_path();
  if (!std::filesystem::is_directory(dir, ec)) {
    std::cerr << out.string() << ": error: directory '" << dir.string() << "' does not exist\n";
    return 2;
  }
  // "x": exclusive creation, so a file that appeared since the test above is
  // not overwritten either.
  std::FILE* file = std::fopen(out.c_str(), "wx");
  if (!file) {
    std::cerr << out.string() << ": error: cannot create: " << std::strerror(errno) << "\n";
    return 2;
  }
  const bool written = std::fwrite(text.data(), 1, text.size(), file) == text.size();
  const bool closed = std::fclose(file) == 0;
  if (!written || !closed) {
    std::filesystem::remove(out, ec);
    std::cerr << out.string() << ": error: cannot write the file\n";
    return 2;
  }
  std::cout << fmt::format(
      "wrote {0} (n = {1}, m = {2}): fill in [model] and [design], then run\n"
      "  idapbc check {0}\n",
      out.string(), args.dof, args.inputs);
  return 0;
}

}  // namespace idapbc::cli
