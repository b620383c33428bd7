#include "froude/io/vtp_reader.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace froude::io {
namespace {

std::string attribute(const std::string& tag, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const auto k = tag.find(key);
  if (k == std::string::npos) return "";
  const auto e = tag.find('"', k + key.size());
  return tag.substr(k + key.size(), e - k - key.size());
}

template <class T>
void decode(const char* src, std::size_t count, std::vector<double>& out) {
  out.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    T v;
    std::memcpy(&v, src + i * sizeof(T), sizeof(T));
    out[i] = double(v);
  }
}

} // namespace

const VtpArray& VtpData::at(const std::string& name, const std::string& file) const {
  const auto it = arrays.find(name);
  if (it == arrays.end()) throw std::runtime_error(fmt::format("{}: no point array '{}'", file, name));
  return it->second;
}

// A .pvtp: its pieces (paths relative to it) read and joined, arrays in piece order.
VtpData read_pieces(const std::string& path, const std::string& raw) {
  VtpData all;
  for (std::size_t k = raw.find("<Piece"); k != std::string::npos; k = raw.find("<Piece", k + 1)) {
    const std::string src = attribute(raw.substr(k, raw.find('>', k) - k), "Source");
    if (src.empty()) continue;
    const VtpData d = read_vtp((std::filesystem::path(path).parent_path() / src).string());
    all.points += d.points;
    for (const auto& [name, a] : d.arrays) {
      VtpArray& into = all.arrays[name];
      into.components = a.components;
      into.values.insert(into.values.end(), a.values.begin(), a.values.end());
    }
  }
  return all;
}

VtpData read_vtp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot read", path));
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string raw = ss.str();
  if (raw.find("<PPolyData") != std::string::npos) return read_pieces(path, raw);
  const std::string mark = "<AppendedData encoding=\"raw\">";
  const auto m = raw.find(mark);
  const auto start = m == std::string::npos ? std::string::npos : raw.find('_', m + mark.size());
  if (start == std::string::npos) throw std::runtime_error(fmt::format("{}: not an appended-raw VTK file", path));
  const std::size_t base = start + 1;
  VtpData d;
  d.points = std::size_t(std::stoull(attribute(raw.substr(raw.find("<Piece"), 200), "NumberOfPoints")));
  for (std::size_t k = raw.find("<DataArray"); k < m; k = raw.find("<DataArray", k + 1)) {
    const std::string tag = raw.substr(k, raw.find('>', k) - k);
    const std::string type = attribute(tag, "type"), name = attribute(tag, "Name"), comps = attribute(tag, "NumberOfComponents");
    const std::size_t off = std::size_t(std::stoull(attribute(tag, "offset")));
    if (base + off + 4 > raw.size()) throw std::runtime_error(fmt::format("{}: array '{}' lies beyond the file", path, name));
    std::uint32_t bytes;
    std::memcpy(&bytes, raw.data() + base + off, 4);
    if (base + off + 4 + bytes > raw.size()) throw std::runtime_error(fmt::format("{}: array '{}' is cut short", path, name));
    VtpArray a;
    a.components = comps.empty() ? 1 : std::stoi(comps);
    const char* src = raw.data() + base + off + 4;
    if (type == "Float64") decode<double>(src, bytes / 8, a.values);
    else if (type == "Float32") decode<float>(src, bytes / 4, a.values);
    else if (type == "UInt32") decode<std::uint32_t>(src, bytes / 4, a.values);
    else if (type == "UInt8") decode<std::uint8_t>(src, bytes, a.values);
    else throw std::runtime_error(fmt::format("{}: array '{}' has type {}", path, name, type));
    d.arrays[name] = std::move(a);
  }
  return d;
}

} // namespace froude::io
