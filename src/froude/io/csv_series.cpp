#include "froude/io/csv_series.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace froude::io {

CsvSeries::CsvSeries(const std::string& path, const std::vector<std::string>& columns) : path_(path) {
  f_ = std::fopen(path.c_str(), "w");
  if (!f_) throw std::runtime_error(fmt::format("{}: cannot write: {}", path, std::strerror(errno)));
  line_ = fmt::format("{}\n", fmt::join(columns, ","));
  if (std::fwrite(line_.data(), 1, line_.size(), f_) != line_.size())
    throw std::runtime_error(fmt::format("{}: write failed: {}", path, std::strerror(errno)));
}

CsvSeries::~CsvSeries() {
  if (f_) std::fclose(f_);
}

void CsvSeries::row(const std::vector<double>& values) {
  line_.clear();
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) line_ += ',';
    fmt::format_to(std::back_inserter(line_), "{:.9g}", values[i]);
  }
  line_ += '\n';
  if (std::fwrite(line_.data(), 1, line_.size(), f_) != line_.size())
    throw std::runtime_error(fmt::format("{}: write failed{}: {}", path_, errno == ENOSPC ? " (disk full)" : "",
                                         std::strerror(errno)));
}

void CsvSeries::flush() {
  if (std::fflush(f_) != 0)
    throw std::runtime_error(fmt::format("{}: write failed{}: {}", path_, errno == ENOSPC ? " (disk full)" : "",
                                         std::strerror(errno)));
}

} // namespace froude::io
