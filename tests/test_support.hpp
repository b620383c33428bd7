#pragma once
// Helpers shared by the tests: building a simulation from a case file in the repository and
// reading the reference data that lives beside the tests.
#include <cstddef>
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
