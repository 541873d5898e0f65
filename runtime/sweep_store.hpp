// A sweep's result folder. It belongs to one plan: DIR/sweep.json holds the
// plan, its hash and what the summary and figures need besides the rows
// (names, labels, the certificate), so `sweep merge` needs no spec. While
// running, each process appends its rows to its own journal
// (journal[.part-P-of-N].csv: one complete line per finished run, flushed
// as it is written), which --resume reads back; the final files (runs.csv,
// or runs.shard-K-of-N.csv for a shard) are written atomically at the end.
#pragma once

#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "sweep_engine.hpp"

namespace idapbc::runtime {

/// A process's share of the runs: those with deal(run) % count == index.
struct Part {
  int index = 0;
  int count = 1;
  bool owns(std::size_t run) const {
    return deal(run) % static_cast<std::size_t>(count) == static_cast<std::size_t>(index);
  }
  /// splitmix64 of the run index. Not the index itself: the controllers are
  /// the innermost axis, so with two controllers and two ranks index % 2 gave
  /// one rank every adaptive run and the other every standard one (the
  /// adaptive runs cost more; 2 ranks took 1.4x the time of 2 threads).
  static std::size_t deal(std::size_t run) {
    std::uint64_t x = static_cast<std::uint64_t>(run) + 0x9e3779b97f4a7c15ull;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    return static_cast<std::size_t>(x ^ (x >> 31));
  }
};

/// sweep.json's content for `context`.
nlohmann::json sweep_meta(const SweepContext& context);

/// What a result folder's sweep.json says, read back.
struct SweepMeta {
  nlohmann::json json;
  std::string hash;
  RecordLayout layout;
  std::size_t runs = 0;
};
SweepMeta meta_from_json(const nlohmann::json& json);
/// Reads DIR/sweep.json; throws UserError when it is missing or damaged.
SweepMeta read_meta(const std::filesystem::path& dir);

/// Before anything is written: throws UserError when `dir` holds another
/// sweep (a sweep.json with another plan hash) or files without a
/// sweep.json. Returns whether it holds this sweep already.
bool check_sweep_dir(const std::filesystem::path& dir, const std::string& hash);

/// Creates `dir` and writes sweep.json (atomically) unless it is there.
void prepare_sweep_dir(const std::filesystem::path& dir, const nlohmann::json& meta);

/// "journal.csv", or "journal.part-P-of-N.csv".
std::string journal_name(const Part& part);
/// "runs.csv" (count 1) or "runs.shard-K-of-N.csv".
std::string runs_name(const Part& shard);

/// The rows of every journal in `dir` (all parts: a resumed sweep may be cut
/// differently), by run index. A line that is not a whole row of `layout`
/// (the last one of a killed process) is skipped.
std::map<std::size_t, std::string> read_journals(const std::filesystem::path& dir,
                                                 const RecordLayout& layout);

/// Removes the journals in `dir` (all of them, or only `part`'s).
void remove_journals(const std::filesystem::path& dir);
void remove_journal(const std::filesystem::path& dir, const Part& part);

/// Appends rows to a journal, each flushed as a whole line.
class JournalWriter {
 public:
  /// `fresh`: truncate first. A partial last line is cut off before appending.
  JournalWriter(const std::filesystem::path& path, bool fresh);
  ~JournalWriter();
  JournalWriter(const JournalWriter&) = delete;
  JournalWriter& operator=(const JournalWriter&) = delete;
  void append(const std::string& line);

 private:
  std::filesystem::path path_;
  std::FILE* file_ = nullptr;
};

/// The header line and the rows (sorted by index) as a CSV file's text.
std::string runs_csv_text(const RecordLayout& layout,
                          const std::map<std::size_t, std::string>& rows);

/// Reads a runs CSV file written by runs_csv_text; throws UserError when it
/// is not one of `layout`'s.
std::map<std::size_t, std::string> read_runs_csv(const std::filesystem::path& path,
                                                 const RecordLayout& layout);

}  // namespace idapbc::runtime
