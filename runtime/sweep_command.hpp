// `idapbc sweep` and `idapbc sweep merge`: a plan's runs on all cores (TBB),
// shared between MPI ranks and shards, journaled for --resume, and the
// result files: runs.csv, summary.json and the figures (sweep_store.hpp for
// the folder, sweep_plots.hpp for the figures).
#pragma once

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "sweep_plan.hpp"
#include "sweep_ranks.hpp"
#include "sweep_store.hpp"

namespace idapbc::runtime {

struct SweepOptions {
  SweepPlan plan;
  std::filesystem::path out_dir;  ///< the result folder
  int threads = 0;                ///< 0: every core
  bool resume = false;            ///< keep the journaled rows of this plan, run the others
  Part shard;                     ///< --shard K/N: this job's share (count 1: the whole sweep)
  bool plot = true;
  bool progress = false;       ///< draw the progress bar on `out` (a terminal)
  RankGroup* ranks = nullptr;  ///< MPI ranks; null: one process
};

/// Parses "K/N" (0 <= K < N, N >= 1); throws UserError otherwise.
Part parse_shard(const std::string& text);

/// Runs the sweep. Rows are computed in parallel and journaled in run-index
/// order; rank 0 of the shard writes the final files, byte for byte the same
/// whatever the threads, ranks or interruptions. Every bad input (plan,
/// folder holding another sweep) throws UserError before anything is
/// written. Returns 0; a failed run is a row, not an error.
int run_sweep(const idapbc_system& system, const SweepOptions& options, std::ostream& out,
              std::ostream& err);

/// `idapbc sweep merge DIR... --out OUT`: the shard files of one plan found
/// in `dirs` (every shard K of N, every run once) into the files one
/// process would have written, in `out_dir` (default: the first DIR).
/// Throws UserError when the folders hold different sweeps or a shard or a
/// run is missing.
int run_merge(const std::vector<std::filesystem::path>& dirs, const std::filesystem::path& out_dir,
              bool plot, std::ostream& out, std::ostream& err);

/// Writes runs.csv, summary.json and (with `plot`) the figures of a complete
/// sweep into `dir`; returns summary.json's content.
nlohmann::json write_sweep_results(const SweepMeta& meta,
                                   const std::map<std::size_t, std::string>& rows,
                                   const std::filesystem::path& dir, bool plot, std::ostream& err);

}  // namespace idapbc::runtime
