#pragma once
// Helpers shared by the tests: building a simulation from a case file in the repository and
// reading the reference data that lives beside the tests.
#include <unistd.h>

#include <cstddef>
#include <filesystem>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "froude/setup/case_builder.hpp"
#include "froude/setup/case_reader.hpp"
#include "froude/solver/simulation.hpp"

namespace froude::test {

inline std::string source_path(const std::string& rel) { return std::string(FROUDE_SOURCE_DIR) + "/" + rel; }

inline CaseConfig load_case(const std::string& rel, const std::vector<std::string>& overrides = {}) {
  return read_case(source_path(rel), overrides);
}

// The number after "key": in a summary.json's text (-1 where the key is missing).
inline double json_number(const std::string& json, const std::string& key) {
  const auto at = json.find("\"" + key + "\":");
  if (at == std::string::npos) return -1;
  return std::stod(json.substr(at + key.size() + 3));
}

// This test program's own folder under the system's temporary folder, named prefix_PID, removed
// with all it holds when the process ends (ctest runs each test as its own process, so no run
// leaves folders behind). One prefix per test program: the first call names it.
inline std::filesystem::path process_scratch(const std::string& prefix) {
  struct Removed {
    std::filesystem::path path;
    ~Removed() {
      std::error_code ignored;
      std::filesystem::remove_all(path, ignored);
    }
  };
  static const Removed root{std::filesystem::temp_directory_path() / (prefix + "_" + std::to_string(::getpid()))};
  std::filesystem::create_directories(root.path);
  return root.path;
}

// Two-column numeric table (comment lines start with '#'; NaN rows are skipped).
std::vector<std::pair<double, double>> read_table(const std::string& path);
// Linear interpolation in a table sorted by its first column.
double interpolate(const std::vector<std::pair<double, double>>& t, double x);
// Mean of y over the x in [a, b) (NaN when none).
inline double mean_between(const std::vector<double>& x, const std::vector<double>& y, double a, double b) {
  double s = 0;
  int n = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (x[i] >= a && x[i] < b) { s += y[i]; ++n; }
  return n ? s / n : std::numeric_limits<double>::quiet_NaN();
}

} // namespace froude::test
