#include "sweep_command.hpp"

#include <fmt/format.h>
#include <tbb/info.h>
#include <tbb/parallel_pipeline.h>
#include <tbb/task_arena.h>

#include <chrono>
#include <regex>
#include <set>

#include "output_file.hpp"
#include "sweep_engine.hpp"
#include "sweep_plots.hpp"
#include "sweep_progress.hpp"
#include "sweep_summary.hpp"
#include "user_error.hpp"

namespace idapbc::runtime {

namespace fs = std::filesystem;

namespace {

std::size_t row_index(const std::string& line) {
  return std::stoul(line.substr(0, line.find(',')));
}

// The runs of `part` missing from `rows`, as a message; empty when none is.
std::string missing_runs(std::size_t runs, const Part& part,
                         const std::map<std::size_t, std::string>& rows) {
  std::vector<std::size_t> missing;
  for (std::size_t i = 0; i < runs; ++i)
    if (part.owns(i) && !rows.count(i)) missing.push_back(i);
  if (missing.empty()) return "";
  std::string list;
  for (std::size_t k = 0; k < std::min<std::size_t>(missing.size(), 5); ++k)
    list += fmt::format("{}{}", k ? ", " : "", missing[k]);
  return fmt::format("{} runs missing (run {}{})", missing.size(), list,
                     missing.size() > 5 ? ", ..." : "");
}

// Computes `todo` on `threads` threads, in parallel, handing each row to
// `done` in the order of `todo` (serial, in order: a journal then holds the
// rows sorted whatever finished first).
template <class Done>
void compute_rows(const SweepContext& context, const std::vector<std::size_t>& todo, int threads,
                  Done&& done) {
  tbb::task_arena arena(threads);
  arena.execute([&] {
    std::size_t next = 0;
    tbb::parallel_pipeline(
        static_cast<std::size_t>(4 * threads),
        tbb::make_filter<void, std::size_t>(tbb::filter_mode::serial_in_order,
                                            [&](tbb::flow_control& control) -> std::size_t {
                                              if (next == todo.size()) {
                                                control.stop();
                                                return 0;
                                              }
                                              return todo[next++];
                                            }) &
            tbb::make_filter<std::size_t, std::pair<std::size_t, std::string>>(
                tbb::filter_mode::parallel,
                [&](std::size_t index) {
                  return std::make_pair(index,
                                        format_record(context.layout(), run_one(context, index)));
                }) &
            tbb::make_filter<std::pair<std::size_t, std::string>, void>(
                tbb::filter_mode::serial_in_order,
                [&](const std::pair<std::size_t, std::string>& row) {
                  done(row.first, row.second);
                }));
  });
}

}  // namespace

Part parse_shard(const std::string& text) {
  static const std::regex form(R"(\s*(-?\d{1,9})\s*/\s*(-?\d{1,9})\s*)");
  std::smatch m;
  if (!std::regex_match(text, m, form))
    throw UserError(fmt::format("--shard '{}': expected K/N, e.g. 0/4", text));
  const int k = std::stoi(m[1]), n = std::stoi(m[2]);
  if (n < 1) throw UserError(fmt::format("--shard '{}': N must be at least 1", text));
  if (k < 0 || k >= n)
    throw UserError(fmt::format("--shard '{}': K must be 0 to {} (N - 1)", text, n - 1));
  return {k, n};
}

nlohmann::json write_sweep_results(const SweepMeta& meta,
                                   const std::map<std::size_t, std::string>& rows,
                                   const fs::path& dir, bool plot, std::ostream& err) {
  std::vector<RunRecord> records;
  records.reserve(rows.size());
  for (const auto& [index, line] : rows)
    records.push_back(parse_record(meta.layout, line.substr(0, line.size() - 1)));
  write_output_file(dir / "runs.csv", runs_csv_text(meta.layout, rows));
  const nlohmann::json summary = sweep_summary(meta, records);
  write_output_file(dir / "summary.json", summary.dump(1) + "\n");
  if (plot) plot_sweep(meta, records, dir, err);
  return summary;
}

int run_sweep(const idapbc_system& system, const SweepOptions& options, std::ostream& out,
              std::ostream& err) {
  RankGroup single;
  RankGroup& ranks = options.ranks ? *options.ranks : single;
  const bool leader = ranks.rank() == 0;
  const int threads = options.threads > 0 ? options.threads : tbb::info::default_concurrency();
  if (options.threads < 0) throw UserError("--threads must be at least 1");

  // Everything that can be wrong with the input, before anything is written.
  const SweepContext context(system, options.plan);
  const nlohmann::json meta_json = sweep_meta(context);
  const SweepMeta meta = meta_from_json(meta_json);
  check_sweep_dir(options.out_dir, meta.hash);
  prepare_sweep_dir(options.out_dir, meta_json);

  const Part shard = options.shard;
  // deal(i) % (N R) == K + N r implies deal(i) % N == K: the ranks split
  // exactly the shard's runs.
  const Part mine{shard.index + shard.count * ranks.rank(), shard.count * ranks.size()};
  std::map<std::size_t, std::string> known;
  if (options.resume) {
    known = read_journals(options.out_dir, meta.layout);
    if (fs::exists(options.out_dir / runs_name(shard)))
      for (auto& row : read_runs_csv(options.out_dir / runs_name(shard), meta.layout))
        known.insert(std::move(row));
  }
  std::vector<std::size_t> todo;
  std::string rows_of_mine;
  for (std::size_t i = 0; i < meta.runs; ++i) {
    if (!mine.owns(i)) continue;
    if (const auto it = known.find(i); it != known.end())
      rows_of_mine += it->second;
    else
      todo.push_back(i);
  }

  const auto start = std::chrono::steady_clock::now();
  {
    JournalWriter journal(options.out_dir / journal_name(mine), !options.resume);
    SweepProgress progress(out, options.progress && leader, todo.size());
    compute_rows(context, todo, threads, [&](std::size_t, const std::string& line) {
      journal.append(line);
      rows_of_mine += line;
      progress.tick();
    });
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  // Rank 0 gathers the shard's rows and writes its files.
  const std::vector<std::string> parts = ranks.gather(rows_of_mine);
  bool written = false;
  std::string problem;
  nlohmann::json summary;
  std::size_t shard_rows = 0;
  if (leader) {
    std::map<std::size_t, std::string> rows;
    for (const std::string& part : parts)
      for (std::size_t at = 0; at < part.size();) {
        const std::size_t end = part.find('\n', at);
        const std::string line = part.substr(at, end + 1 - at);
        rows.emplace(row_index(line), line);
        at = end + 1;
      }
    shard_rows = rows.size();
    problem = missing_runs(meta.runs, shard, rows);
    if (problem.empty()) {
      try {
        if (shard.count == 1) {
          summary = write_sweep_results(meta, rows, options.out_dir, options.plot, err);
        } else {
          write_output_file(options.out_dir / runs_name(shard), runs_csv_text(meta.layout, rows));
        }
        written = true;
      } catch (const UserError& e) {
        problem = e.what();
      }
    }
  }
  // The journals go once the files are in place.
  if (ranks.broadcast(written)) {
    if (shard.count == 1 && leader)
      remove_journals(options.out_dir);
    else
      remove_journal(options.out_dir, mine);
  }
  if (!leader) return 0;
  if (!written) throw UserError(fmt::format("{}: {}", options.out_dir.string(), problem));
  std::size_t kept = 0;
  for (const auto& [index, line] : known) kept += shard.owns(index);
  const std::size_t computed = shard_rows - kept;
  const std::string rate =
      seconds > 0 && computed > 0
          ? fmt::format(", {:.1f} runs/s on {} thread{}{}", static_cast<double>(computed) / seconds,
                        threads, threads > 1 ? "s" : "",
                        ranks.size() > 1 ? fmt::format(" x {} ranks", ranks.size()) : "")
          : "";
  out << fmt::format("sweep {}: {} runs computed in {:.1f} s{}, {} kept from an earlier run\n",
                     meta.hash, computed, seconds, rate, kept);
  if (shard.count == 1) {
    out << sweep_summary_line(summary) << "\n";
    out << "  -> " << (options.out_dir / "runs.csv").string() << ", summary.json\n";
  } else {
    out << fmt::format("shard {} of {} -> {}\n", shard.index, shard.count,
                       (options.out_dir / runs_name(shard)).string());
  }
  return 0;
}

int run_merge(const std::vector<fs::path>& dirs, const fs::path& out_dir, bool plot,
              std::ostream& out, std::ostream& err) {
  if (dirs.empty()) throw UserError("sweep merge: no folders given");
  const SweepMeta meta = read_meta(dirs.front());
  static const std::regex shard_file(R"(runs\.shard-(\d+)-of-(\d+)\.csv)");
  std::map<std::size_t, std::string> rows;
  std::set<int> shards;
  int count = 0;
  for (const fs::path& dir : dirs) {
    const SweepMeta other = read_meta(dir);
    if (other.hash != meta.hash)
      throw UserError(fmt::format("{} holds a different sweep (plan hash {}) than {} ({})",
                                  dir.string(), other.hash, dirs.front().string(), meta.hash));
    std::error_code ec;
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(dir, ec)) files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    for (const fs::path& file : files) {
      std::smatch m;
      const std::string name = file.filename().string();
      if (!std::regex_match(name, m, shard_file)) continue;
      const int k = std::stoi(m[1]), n = std::stoi(m[2]);
      if (count && n != count)
        throw UserError(
            fmt::format("{}: a shard of {}, the others are of {}", file.string(), n, count));
      count = n;
      shards.insert(k);
      for (auto& row : read_runs_csv(file, meta.layout)) {
        const Part part{k, n};
        if (!part.owns(row.first))
          throw UserError(fmt::format("{}: run {} is not shard {}'s", file.string(), row.first, k));
        rows.insert(std::move(row));
      }
    }
  }
  if (count == 0) throw UserError("sweep merge: no runs.shard-K-of-N.csv in the folders given");
  for (int k = 0; k < count; ++k)
    if (!shards.count(k))
      throw UserError(fmt::format("sweep merge: shard {} of {} is missing", k, count));
  if (const std::string problem = missing_runs(meta.runs, Part{}, rows); !problem.empty())
    throw UserError("sweep merge: " + problem);
  const fs::path dir = out_dir.empty() ? dirs.front() : out_dir;
  check_sweep_dir(dir, meta.hash);
  prepare_sweep_dir(dir, meta.json);
  const nlohmann::json summary = write_sweep_results(meta, rows, dir, plot, err);
  out << fmt::format("merged {} shards of sweep {}\n", count, meta.hash)
      << sweep_summary_line(summary) << "\n  -> " << (dir / "runs.csv").string()
      << ", summary.json\n";
  return 0;
}

}  // namespace idapbc::runtime
