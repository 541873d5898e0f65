#include "csv_output.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "output_file.hpp"
#include "user_error.hpp"

namespace idapbc::runtime {

std::string csv_file_name(Controller controller, bool failed) {
  return fmt::format("{}{}.csv", controller_name(controller), failed ? ".failed" : "");
}

std::string exact_csv_file_name(Controller controller, bool failed) {
  return fmt::format("{}.exact{}.csv", controller_name(controller), failed ? ".failed" : "");
}

std::string run_csv_name(const RunResult& run) {
  return run.reference ? exact_csv_file_name(run.controller, run.integration.failed)
                       : csv_file_name(run.controller, run.integration.failed);
}

namespace {

// Rows are written out in pieces of about this size.
constexpr std::size_t kFlushBytes = std::size_t{1} << 20;

}  // namespace

CsvWriter::CsvWriter(const std::filesystem::path& path, const std::vector<std::string>& header)
    : path_(path), width_(header.size()) {
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) fail(errno);
  fmt::format_to(std::back_inserter(buffer_), "{}\n", fmt::join(header, ","));
}

CsvWriter::~CsvWriter() {
  if (file_) std::fclose(file_);
}

void CsvWriter::add(const double* row) {
  fmt::format_to(std::back_inserter(buffer_), "{}\n", fmt::join(row, row + width_, ","));
  if (buffer_.size() >= kFlushBytes) flush();
}

void CsvWriter::flush() {
  if (buffer_.size() > 0 && std::fwrite(buffer_.data(), 1, buffer_.size(), file_) != buffer_.size())
    fail(errno);
  buffer_.clear();
}

void CsvWriter::close() {
  flush();
  std::FILE* file = file_;
  file_ = nullptr;
  if (std::fclose(file) != 0) fail(errno);
}

void CsvWriter::fail(int error) {
  throw UserError(fmt::format("cannot write {}: {}", path_.string(), std::strerror(error)));
}

void write_csv(const std::filesystem::path& path, const std::vector<std::string>& header,
               const Trajectory& trajectory) {
  fmt::memory_buffer text;
  fmt::format_to(std::back_inserter(text), "{}\n", fmt::join(header, ","));
  const int width = trajectory.layout().width();
  for (std::size_t r = 0; r < trajectory.rows(); ++r) {
    const double* row = trajectory.row(r);
    fmt::format_to(std::back_inserter(text), "{}\n", fmt::join(row, row + width, ","));
  }
  write_output_file(path, std::string_view(text.data(), text.size()));
}

std::filesystem::path write_run_csv(const std::filesystem::path& dir, const idapbc_system& system,
                                    const RunResult& run) {
  const bool failed = run.integration.failed;
  const Trajectory& trajectory = run.integration.trajectory;
  const std::filesystem::path path = dir / csv_file_name(run.controller, failed);
  write_csv(path, trajectory.layout().column_names(system), trajectory);
  std::error_code ignored;  // a stale file that is not there is fine
  std::filesystem::remove(dir / csv_file_name(run.controller, !failed), ignored);
  return path;
}

}  // namespace idapbc::runtime
