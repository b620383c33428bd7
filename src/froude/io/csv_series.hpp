#pragma once
// A time series in CSV: a header line, then one line per sample. Lines are collected in memory
// and written whole by flush(), so a reader (or a run killed at any moment) never leaves half a
// line on disk; a failed write is cut back to the last whole line. bytes() is the length of what
// is on disk, which a checkpoint records so a resumed run can cut the file back to that point.
#include <cstdint>
#include <string>
#include <vector>

namespace froude::io {

class CsvSeries {
public:
  // Creates (or empties) the file and writes the header.
  CsvSeries(const std::string& path, const std::vector<std::string>& columns);
  // Reopens a file written by an earlier run and cuts it to its first `bytes` bytes; throws
  // OutputError if the file is shorter than that.
  CsvSeries(const std::string& path, std::uint64_t bytes);
  ~CsvSeries();
  CsvSeries(const CsvSeries&) = delete;
  CsvSeries& operator=(const CsvSeries&) = delete;

  void row(const std::vector<double>& values);
  void flush();
  std::uint64_t bytes() const { return on_disk_; }

private:
  std::string path_;
  int fd_ = -1;
  std::string pending_;
  std::uint64_t on_disk_ = 0;
};

} // namespace froude::io
