#pragma once
// A time series in CSV: a header line, then one whole line per sample (each line is formatted
// first and written in one call, so a reader never meets half a line).
#include <cstdio>
#include <string>
#include <vector>

namespace froude::io {

class CsvSeries {
public:
  CsvSeries(const std::string& path, const std::vector<std::string>& columns);
  ~CsvSeries();
  CsvSeries(const CsvSeries&) = delete;
  CsvSeries& operator=(const CsvSeries&) = delete;

  void row(const std::vector<double>& values);
  void flush();

private:
  std::string path_;
  std::FILE* f_ = nullptr;
  std::string line_;
};

} // namespace froude::io
