#include "test_support.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace froude::test {

std::vector<std::pair<double, double>> read_table(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::vector<std::pair<double, double>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    std::string a, b;
    ss >> a >> b;
    const double x = std::stod(a), y = std::stod(b);
    if (std::isfinite(x) && std::isfinite(y)) rows.emplace_back(x, y);
  }
  return rows;
}

double interpolate(const std::vector<std::pair<double, double>>& t, double x) {
  if (x <= t.front().first) return t.front().second;
  for (std::size_t i = 1; i < t.size(); ++i)
    if (x <= t[i].first) {
      const double w = (x - t[i - 1].first) / (t[i].first - t[i - 1].first);
      return t[i - 1].second + w * (t[i].second - t[i - 1].second);
    }
  return t.back().second;
}

} // namespace froude::test
