// The idapbc command line: parses options, hands them to cli/commands, and
// turns every error into one exit status (cli/exit_codes.hpp).
#include <CLI/CLI.hpp>
#include <ginac/ginac.h>

#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>

#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"
#include "cli/init_command.hpp"
#include "cli/list_command.hpp"
#include "cli/simulate_cli.hpp"
#include "cli/sweep_cli.hpp"
#include "emit/atomic_files.hpp"
#include "spec/diagnostics.hpp"
#include "user_error.hpp"

namespace idapbc::cli {

const char* const kExitCodeHelp =
    "Exit status:\n"
    "  0  success: the checks passed, the files were written, every run finished\n"
    "  1  a check failed (check, generate, simulate of a spec that is not shipped;\n"
    "     diff: also when the files differ; simulate: a run failed)\n"
    "  2  bad input: the spec, the command line, an output folder, or a generated\n"
    "     system that does not compile\n"
    "  3  internal error: a bug in idapbc (the message gives the version)\n";

int report_internal_error(const std::string& what) {
  std::cerr << "idapbc: internal error: " << what << "\n"
            << "idapbc: this is a bug in idapbc " << IDAPBC_VERSION
            << ", not in your input; please report it with the command line and the spec\n";
  return kExitInternalError;
}

}  // namespace idapbc::cli

namespace {

const char* const kFooter =
    "Environment:\n"
    "  IDAPBC_CACHE_DIR  where `simulate` keeps the compiled systems of specs that\n"
    "                    are not shipped (default $XDG_CACHE_HOME/idapbc, else\n"
    "                    ~/.cache/idapbc)\n"
    "\n"
    "Files:\n"
    "  `simulate` compiles a spec that is not shipped with the C++ compiler idapbc\n"
    "  was built with, against Eigen and the runtime header system_abi.h, which an\n"
    "  installed idapbc finds relative to its own executable (../include/idapbc).\n"
    "  Shipped specs: ../share/idapbc/systems. Documentation: ../share/doc/idapbc,\n"
    "  with the mathematics in docs/mathematics.md.\n";

// Test hook, for tests/test_cli_exit_codes.cpp only: IDAPBC_TEST_INTERNAL_ERROR=1
// throws a GiNaC exception where a subcommand would run, to check that an
// error that is not the user's exits 3 with the internal-error message.
void test_hook_internal_error() {
  const char* hook = std::getenv("IDAPBC_TEST_INTERNAL_ERROR");
  if (hook && std::string(hook) == "1")
    throw GiNaC::pole_error("IDAPBC_TEST_INTERNAL_ERROR=1 (test hook)", 1);
}

// Test hook, for tests/golden_repeatable.cmake only: IDAPBC_TEST_SYMBOL_SHIFT=k
// creates k GiNaC symbols before any other, which shifts every symbol's serial
// number and so GiNaC's order of terms and factors (it follows hash values of
// the serials). Address randomization changes that order between runs too,
// but rarely enough that a repeatability test would need hundreds of runs
// to see output that depends on it; with the hook, a few runs do.
void test_hook_symbol_shift() {
  const char* hook = std::getenv("IDAPBC_TEST_SYMBOL_SHIFT");
  if (hook == nullptr) return;
  const long shift = std::strtol(hook, nullptr, 10);
  for (long i = 0; i < shift && i < 1000; ++i) GiNaC::symbol unused;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace idapbc::cli;
  test_hook_symbol_shift();
  CLI::App app{"idapbc: verified, generated, adaptive IDA-PBC controllers from a system spec"};
  app.require_subcommand(1);
  app.set_version_flag("--version", IDAPBC_VERSION);
  // Subcommands inherit the footer when they are added, so every --help has it.
  app.footer(std::string("\n") + kExitCodeHelp + "\n" + kFooter);

  CheckArgs check;
  CLI::App* check_cmd = app.add_subcommand(
      "check", "Verify a spec: matching PDEs, equilibrium, stability, adaptive audit");
  check_cmd->add_option("SPEC", check.spec, "System spec (TOML)")->required();
  check_cmd->add_flag("--json", check.json, "Machine-readable report");
  check_cmd->add_flag("--show", check.show, "Also print J2, u_es, u_di, u_di*, the law, the remainder");
  check_cmd->add_flag("--latex", check.latex, "Like --show, in LaTeX");
  const std::string derivation_help =
      "How M^-1 and M_d^-1 enter: symbolic (closed forms), structured (symbols, solved "
      "numerically by the code) or auto (symbolic for n <= 2)";
  check_cmd->add_option("--derivation", check.derivation, derivation_help)
      ->check(CLI::IsMember({"auto", "symbolic", "structured"}));

  GenerateArgs gen;
  CLI::App* gen_cmd = app.add_subcommand(
      "generate", "Verify a spec and emit its controller, plant and runtime table");
  gen_cmd->add_option("SPEC", gen.spec, "System spec (TOML)")->required();
  gen_cmd->add_option("-o,--out", gen.out_dir,
                      "Output directory (default generated/<system>, C: generated/<system>/c)");
  gen_cmd->add_option("--target", gen.target, "cpp (C++17, Eigen) or c (C99, no heap)")
      ->check(CLI::IsMember({"cpp", "c"}));
  gen_cmd->add_flag("--no-cse", gen.no_cse, "Turn off common-subexpression elimination");
  gen_cmd->add_option("--derivation", gen.derivation, derivation_help)
      ->check(CLI::IsMember({"auto", "symbolic", "structured"}));
  const std::string precision_help =
      "C target: double (default) or float (float literals, sinf, no promotion to double)";
  gen_cmd->add_option("--precision", gen.precision, precision_help);

  GenerateArgs diff;
  CLI::App* diff_cmd = app.add_subcommand(
      "diff", "Regenerate in memory and show a unified diff against DIR (exit 1 if different)");
  diff_cmd->add_option("SPEC", diff.spec, "System spec (TOML)")->required();
  diff_cmd->add_option("DIR", diff.out_dir, "Directory holding the committed output")->required();
  diff_cmd->add_option("--target", diff.target, "cpp or c")->check(CLI::IsMember({"cpp", "c"}));
  diff_cmd->add_flag("--no-cse", diff.no_cse, "Compare against output made with --no-cse");
  diff_cmd->add_option("--derivation", diff.derivation, derivation_help)
      ->check(CLI::IsMember({"auto", "symbolic", "structured"}));
  diff_cmd->add_option("--precision", diff.precision, precision_help);

  InitArgs init;
  CLI::App* init_cmd = add_init_command(app, init);
  ListArgs list;
  CLI::App* list_cmd = add_list_command(app, list);
  SimulateArgs simulate;
  CLI::App* simulate_cmd = add_simulate_command(app, simulate);
  SweepArgs sweep;
  CLI::App* sweep_merge_cmd = nullptr;
  CLI::App* sweep_cmd = add_sweep_command(app, sweep, sweep_merge_cmd);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitBadInput;
  }

  // Bad input is what the user can act on: the spec (InputError), an option
  // value, a folder or the compiler (runtime::UserError), an output file
  // (OutputError). Anything else, GiNaC's and CLN's exceptions included, is
  // a bug here.
  try {
    test_hook_internal_error();
    if (check_cmd->parsed()) return idapbc::cli::check(check);
    if (gen_cmd->parsed()) return idapbc::cli::generate(gen);
    if (diff_cmd->parsed()) return idapbc::cli::diff(diff);
    if (init_cmd->parsed()) return idapbc::cli::init(init);
    if (list_cmd->parsed()) return idapbc::cli::list(list);
    if (simulate_cmd->parsed()) return idapbc::cli::simulate(simulate);
    if (sweep_merge_cmd->parsed()) return idapbc::cli::sweep_merge(sweep);
    if (sweep_cmd->parsed()) return idapbc::cli::sweep(sweep);
  } catch (const idapbc::InputError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const idapbc::runtime::UserError& e) {
    std::cerr << "idapbc: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const idapbc::OutputError& e) {
    std::cerr << "idapbc: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    return report_internal_error(e.what());
  } catch (...) {
    return report_internal_error("an exception that is not a std::exception");
  }
  return kExitSuccess;
}
