#pragma once
// Helpers of the `froude tow` end-to-end tests: a scratch folder, the command line of the tiny tow
// (tests/data/tow/tiny.yaml) and the first row of a CSV by column name.
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "test_support.hpp"

namespace froude::test {

inline std::filesystem::path tow_test_dir(const std::string& name) {
  const std::filesystem::path d =
      std::filesystem::temp_directory_path() / ("froude_tow_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  return d;
}

inline std::vector<std::string> tiny_tow_args(const std::filesystem::path& out, std::vector<std::string> extra = {}) {
  std::vector<std::string> a = {FROUDE_BINARY, "tow", source_path("tests/data/tow/tiny.yaml"), "-o", out.string(),
                                "--threads", "2", "--no-plots"};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

inline std::map<std::string, std::string> first_row(const std::string& csv) {
  std::map<std::string, std::string> m;
  const auto nl = csv.find('\n');
  std::stringstream h(csv.substr(0, nl)), r(csv.substr(nl + 1, csv.find('\n', nl + 1) - nl - 1));
  for (std::string k, v; std::getline(h, k, ',') && std::getline(r, v, ',');) m[k] = v;
  return m;
}

} // namespace froude::test
