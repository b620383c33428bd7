#include "froude/io/vtp_writer.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <cstring>

#include "froude/io/atomic_file.hpp"

namespace froude::io {
namespace {

// Appended raw data: each array is a UInt32 byte count followed by the bytes.
class Appended {
public:
  template <class F>
  std::size_t add(std::size_t n, std::size_t elem_bytes, F&& fill) {
    const std::size_t offset = data_.size();
    const auto bytes = std::uint32_t(n * elem_bytes);
    data_.resize(offset + 4 + bytes);
    std::memcpy(data_.data() + offset, &bytes, 4);
    fill(data_.data() + offset + 4);
    return offset;
  }
  const std::string& data() const { return data_; }

private:
  std::string data_;
};

template <class T> void put(char* d, T v) { std::memcpy(d, &v, sizeof v); }
template <class T> void put3(char* d, T a, T b, T c) {
  put(d, a);
  put(d + sizeof(T), b);
  put(d + 2 * sizeof(T), c);
}

} // namespace

void write_vtp(const std::string& path, const ParticleStore& s, const std::vector<float>& pressure) {
  const std::size_t n = s.size();
  Appended app;
  // The appended block is not aligned for its element types: every value goes in by memcpy.
  const std::size_t o_pos = app.add(n, 3 * sizeof(double), [&](char* d) {
    for (std::size_t i = 0; i < n; ++i) put3(d + 24 * i, s.x[i], s.y[i], s.z[i]);
  });
  const std::size_t o_vel = app.add(n, 3 * sizeof(float), [&](char* d) {
    for (std::size_t i = 0; i < n; ++i) put3(d + 12 * i, s.vx[i], s.vy[i], s.vz[i]);
  });
  const std::size_t o_rho = app.add(n, sizeof(float), [&](char* d) { std::memcpy(d, s.rho.data(), n * sizeof(float)); });
  const std::size_t o_p = app.add(n, sizeof(float), [&](char* d) { std::memcpy(d, pressure.data(), n * sizeof(float)); });
  const std::size_t o_type = app.add(n, 1, [&](char* d) { std::memcpy(d, s.kind.data(), n); });
  const std::size_t o_id = app.add(n, 4, [&](char* d) { std::memcpy(d, s.id.data(), n * 4); });
  const std::size_t o_conn = app.add(n, 4, [&](char* d) {
    for (std::size_t i = 0; i < n; ++i) put(d + 4 * i, std::uint32_t(i));
  });
  const std::size_t o_off = app.add(n, 4, [&](char* d) {
    for (std::size_t i = 0; i < n; ++i) put(d + 4 * i, std::uint32_t(i + 1));
  });
  std::string xml = fmt::format(
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt32\">\n"
      "<PolyData>\n<Piece NumberOfPoints=\"{0}\" NumberOfVerts=\"{0}\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
      "<PointData Scalars=\"density\" Vectors=\"velocity\">\n"
      "<DataArray type=\"Float32\" Name=\"velocity\" NumberOfComponents=\"3\" format=\"appended\" offset=\"{2}\"/>\n"
      "<DataArray type=\"Float32\" Name=\"density\" format=\"appended\" offset=\"{3}\"/>\n"
      "<DataArray type=\"Float32\" Name=\"pressure\" format=\"appended\" offset=\"{4}\"/>\n"
      "<DataArray type=\"UInt8\" Name=\"type\" format=\"appended\" offset=\"{5}\"/>\n"
      "<DataArray type=\"UInt32\" Name=\"id\" format=\"appended\" offset=\"{6}\"/>\n"
      "</PointData>\n"
      "<Points>\n<DataArray type=\"Float64\" Name=\"position\" NumberOfComponents=\"3\" format=\"appended\" offset=\"{1}\"/>\n</Points>\n"
      "<Verts>\n<DataArray type=\"UInt32\" Name=\"connectivity\" format=\"appended\" offset=\"{7}\"/>\n"
      "<DataArray type=\"UInt32\" Name=\"offsets\" format=\"appended\" offset=\"{8}\"/>\n</Verts>\n"
      "</Piece>\n</PolyData>\n<AppendedData encoding=\"raw\">\n_",
      n, o_pos, o_vel, o_rho, o_p, o_type, o_id, o_conn, o_off);
  xml += app.data();
  xml += "\n</AppendedData>\n</VTKFile>\n";
  write_file_atomic(path, xml);
}

void PvdSeries::add(double time, const std::string& relative_file) {
  entries_.emplace_back(time, relative_file);
  write();
}

void PvdSeries::write() const {
  std::string xml = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  for (const auto& [t, f] : entries_)
    xml += fmt::format("<DataSet timestep=\"{:.9g}\" part=\"0\" file=\"{}\"/>\n", t, f);
  xml += "</Collection>\n</VTKFile>\n";
  write_file_atomic(path_, xml);
}

} // namespace froude::io
