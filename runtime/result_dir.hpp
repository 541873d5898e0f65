// A scenario's result folder written as a whole: the run goes into a fresh
// folder beside the destination (".<name>.tmp-<pid>") that is renamed into
// place once complete, so the destination always holds one run, the previous
// one or this one, never CSV files of one beside the summary of another. A
// killed run leaves only the temporary folder, which the next run removes.
#pragma once

#include <filesystem>

namespace idapbc::runtime {

/// Throws UserError unless `dir` may be replaced by a result
/// folder: it does not exist, or it is a folder holding only what idapbc
/// writes there (CSV, JSON, gnuplot scripts and logs, PNG, temporaries). A
/// user's own files are never deleted.
void check_replaceable(const std::filesystem::path& dir);

/// One result folder being written.
class ResultDir {
 public:
  /// Checks `dir` (check_replaceable), removes the stale temporaries of dead
  /// processes beside it, and creates the empty staging folder.
  explicit ResultDir(const std::filesystem::path& dir);
  /// Removes the staging folder unless commit() moved it into place.
  ~ResultDir();
  ResultDir(const ResultDir&) = delete;
  ResultDir& operator=(const ResultDir&) = delete;

  /// Where the files are written until commit().
  const std::filesystem::path& staging() const { return staging_; }
  /// Where they end up.
  const std::filesystem::path& destination() const { return destination_; }

  /// Puts the staging folder in place of the destination: one atomic exchange
  /// (renameat2 RENAME_EXCHANGE) when the destination exists, then the
  /// previous run is deleted. Throws UserError naming the folder.
  void commit();

 private:
  std::filesystem::path destination_, staging_;
  bool committed_ = false;
};

}  // namespace idapbc::runtime
