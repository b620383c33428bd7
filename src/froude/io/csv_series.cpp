#include "froude/io/csv_series.hpp"

#include <fmt/format.h>

#include <cerrno>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "froude/io/output_error.hpp"

namespace froude::io {
namespace {
constexpr std::size_t kFlushBytes = 1 << 16; // write out once this much is pending
}

CsvSeries::CsvSeries(const std::string& path, const std::vector<std::string>& columns) : path_(path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd_ < 0) throw output_error(path, "cannot write", errno);
  pending_ = fmt::format("{}\n", fmt::join(columns, ","));
  flush();
}

CsvSeries::CsvSeries(const std::string& path, std::uint64_t bytes) : path_(path) {
  fd_ = ::open(path.c_str(), O_WRONLY);
  if (fd_ < 0) throw output_error(path, "cannot reopen", errno);
  struct stat st {};
  if (::fstat(fd_, &st) != 0) throw output_error(path, "cannot reopen", errno);
  if (std::uint64_t(st.st_size) < bytes)
    throw OutputError(fmt::format("{}: shorter ({} bytes) than when the checkpoint was written ({} bytes)", path,
                                  st.st_size, bytes),
                      false);
  if (::ftruncate(fd_, off_t(bytes)) != 0 || ::lseek(fd_, off_t(bytes), SEEK_SET) < 0)
    throw output_error(path, "cannot cut back", errno);
  on_disk_ = bytes;
}

CsvSeries::~CsvSeries() {
  if (fd_ >= 0) ::close(fd_);
}

void CsvSeries::row(const std::vector<double>& values) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) pending_ += ',';
    fmt::format_to(std::back_inserter(pending_), "{:.9g}", values[i]);
  }
  pending_ += '\n';
  if (pending_.size() >= kFlushBytes) flush();
}

void CsvSeries::flush() {
  if (pending_.empty()) return;
  try {
    write_all(fd_, pending_.data(), pending_.size(), path_);
  } catch (const OutputError&) {
    // A partial write would leave half a line: cut back to the last whole one.
    if (::ftruncate(fd_, off_t(on_disk_)) == 0) ::lseek(fd_, off_t(on_disk_), SEEK_SET);
    throw;
  }
  on_disk_ += pending_.size();
  pending_.clear();
}

} // namespace froude::io
