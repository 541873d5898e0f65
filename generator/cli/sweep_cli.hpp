// `idapbc sweep SPEC [--plan FILE] [--axis NAME=KIND:ARGS ...] [--samples N]
// [--seed S] [--controllers LIST] [--scenario NAME] [--set NAME=VALUE ...]
// [--out DIR] [--threads N] [--resume] [--shard K/N] [--no-plot]` and
// `idapbc sweep merge DIR... [--out DIR]` (issue 9; docs/sweeps.md).
//
// The command line and the plan file (TOML, read here with the spec's
// number rules: "pi/2" is a value) fill a runtime::SweepPlan; the runs
// themselves are runtime::run_sweep's, on the one system table that
// `simulate` would use (shipped, or the cached shared object).
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

namespace idapbc::cli {

struct SweepArgs {
  std::string spec;
  std::string plan;  ///< a plan file (TOML); empty: none
  std::string scenario;
  std::string controllers;  ///< "paper,standard"; empty: the plan's, else default law + standard
  std::vector<std::string> set;   ///< NAME=VALUE for every run
  std::vector<std::string> axes;  ///< NAME=grid:FROM:TO:POINTS, NAME=values:A,B,...,
                                  ///< NAME=uniform:LO:HI, NAME=normal:MEAN:SD
  std::optional<int> samples;     ///< not given: the plan's (else 0)
  std::optional<long long> seed;  ///< not given: the plan's (else 1)
  // Not given: the plan file's, else the defaults (1e-3, 1e-9, 1e-12, 0.01 s, continuous).
  std::optional<double> tolerance, rtol, atol, dt, rate_hz;
  std::string integrator;  ///< dopri5, rosenbrock4, cvode; empty: the plan's, else the default
  std::string out_dir;
  int threads = 0;
  bool resume = false;
  std::string shard;  ///< "K/N"
  bool no_plot = false;
  // sweep merge
  std::vector<std::string> merge_dirs;
};

/// Registers `sweep` (and its `merge`) on `app`; returns the sweep command
/// and sets `merge` to its merge subcommand.
CLI::App* add_sweep_command(CLI::App& app, SweepArgs& args, CLI::App*& merge);

/// Runs `idapbc sweep` (0 done, 1 the design fails its checks, 2 bad input).
int sweep(const SweepArgs& args);
/// Runs `idapbc sweep merge`.
int sweep_merge(const SweepArgs& args);

}  // namespace idapbc::cli
