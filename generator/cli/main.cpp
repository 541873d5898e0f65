// The idapbc command line: parses options and hands them to cli/commands.
#include <CLI/CLI.hpp>

#include <iostream>

#include "cli/commands.hpp"
#include "cli/init_command.hpp"
#include "cli/list_command.hpp"
#include "cli/simulate_cli.hpp"
#include "spec/diagnostics.hpp"

int main(int argc, char** argv) {
  CLI::App app{"idapbc: verified, generated, adaptive IDA-PBC controllers from a system spec"};
  app.require_subcommand(1);
  app.set_version_flag("--version", IDAPBC_VERSION);

  idapbc::cli::CheckArgs check;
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

  idapbc::cli::GenerateArgs gen;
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

  idapbc::cli::GenerateArgs diff;
  CLI::App* diff_cmd = app.add_subcommand(
      "diff", "Regenerate in memory and show a unified diff against DIR (exit 1 if different)");
  diff_cmd->add_option("SPEC", diff.spec, "System spec (TOML)")->required();
  diff_cmd->add_option("DIR", diff.out_dir, "Directory holding the committed output")->required();
  diff_cmd->add_option("--target", diff.target, "cpp or c")->check(CLI::IsMember({"cpp", "c"}));
  diff_cmd->add_flag("--no-cse", diff.no_cse, "Compare against output made with --no-cse");
  diff_cmd->add_option("--derivation", diff.derivation, derivation_help)
      ->check(CLI::IsMember({"auto", "symbolic", "structured"}));
  diff_cmd->add_option("--precision", diff.precision, precision_help);

  idapbc::cli::InitArgs init;
  CLI::App* init_cmd = idapbc::cli::add_init_command(app, init);
  idapbc::cli::ListArgs list;
  CLI::App* list_cmd = idapbc::cli::add_list_command(app, list);
  idapbc::cli::SimulateArgs simulate;
  CLI::App* simulate_cmd = idapbc::cli::add_simulate_command(app, simulate);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }

  try {
    if (check_cmd->parsed()) return idapbc::cli::check(check);
    if (gen_cmd->parsed()) return idapbc::cli::generate(gen);
    if (diff_cmd->parsed()) return idapbc::cli::diff(diff);
    if (init_cmd->parsed()) return idapbc::cli::init(init);
    if (list_cmd->parsed()) return idapbc::cli::list(list);
    if (simulate_cmd->parsed()) return idapbc::cli::simulate(simulate);
  } catch (const idapbc::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "idapbc: error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
