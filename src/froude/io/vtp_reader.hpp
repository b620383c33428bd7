#pragma once
// Reads back the .vtp files froude writes (appended raw, UInt32 headers): every DataArray by name,
// as doubles, with its component count. For post-processing (the tow's hull and spray analysis);
// throws std::runtime_error naming the file for anything else.
#include <map>
#include <string>
#include <vector>

namespace froude::io {

struct VtpArray {
  int components = 1;
  std::vector<double> values; // points x components
};

struct VtpData {
  std::size_t points = 0;
  std::map<std::string, VtpArray> arrays; // "position" holds the points
  const VtpArray& at(const std::string& name, const std::string& file) const;
};

// A partitioned run's .pvtp reads as the points of all its pieces, in piece order.
VtpData read_vtp(const std::string& path);

} // namespace froude::io
