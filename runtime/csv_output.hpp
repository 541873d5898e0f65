// Trajectories as CSV files: one header line of column names, then one line
// per grid instant, numbers in shortest round-trip form.
#pragma once

#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "simulate.hpp"
#include "system_abi.h"
#include "trajectory.hpp"

namespace idapbc::runtime {

/// "adaptive.csv", or "adaptive.failed.csv" for a run that stopped before t_end.
std::string csv_file_name(Controller controller, bool failed);

/// "adaptive.exact.csv" (".exact.failed.csv"): the exact-loop run beside a firmware run.
std::string exact_csv_file_name(Controller controller, bool failed);

/// The file of `run`: csv_file_name, or exact_csv_file_name for a reference run.
std::string run_csv_name(const RunResult& run);

/// A CSV file written as the rows come (RowSink): the header line first, then
/// the rows through a buffer, so a long run needs no memory for them. Throws
/// UserError naming the path and the system's reason when the file
/// cannot be created or written.
class CsvWriter : public RowSink {
 public:
  CsvWriter(const std::filesystem::path& path, const std::vector<std::string>& header);
  ~CsvWriter() override;
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  void add(const double* row) override;
  /// Writes what is buffered and closes the file; throws on any write error.
  void close();

 private:
  void flush();
  [[noreturn]] void fail(int error);

  std::filesystem::path path_;
  std::size_t width_;
  std::FILE* file_ = nullptr;
  fmt::memory_buffer buffer_;
};

/// Writes `header` and the rows of `trajectory`; throws UserError when
/// the file cannot be written.
void write_csv(const std::filesystem::path& path, const std::vector<std::string>& header,
               const Trajectory& trajectory);

/// Writes `run` into dir/csv_file_name(...) with the table's column names and
/// removes the other variant (failed or not) an earlier run may have left.
/// Returns the path written.
std::filesystem::path write_run_csv(const std::filesystem::path& dir, const idapbc_system& system,
                                    const RunResult& run);

}  // namespace idapbc::runtime
