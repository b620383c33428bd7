#include "froude/io/vtp_writer.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <algorithm>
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

namespace {

// The VTK PolyData file: n points (positions from `xyz`, 3 doubles each), one vertex per point,
// and the point arrays, all appended raw.
void write_poly_points(const std::string& path, std::size_t n, const std::vector<double>& xyz,
                       const std::vector<const VtpField*>& std_fields, const std::vector<VtpField>& extra,
                       const std::string& scalars_attr) {
  Appended app;
  // The appended block is not aligned for its element types: every value goes in by memcpy.
  const std::size_t o_pos = app.add(n, 3 * sizeof(double), [&](char* d) { std::memcpy(d, xyz.data(), n * 24); });
  std::string arrays;
  auto add_field = [&](const VtpField& f) {
    const bool f32 = !f.f32.empty(), u32 = !f.u32.empty();
    const std::size_t elem = f32 || u32 ? 4 : 1;
    const std::size_t size = f32 ? f.f32.size() : u32 ? f.u32.size() : f.u8.size();
    const std::size_t comps = n ? std::max<std::size_t>(1, size / n) : 1;
    const void* src = f32 ? static_cast<const void*>(f.f32.data()) : u32 ? static_cast<const void*>(f.u32.data())
                                                                         : static_cast<const void*>(f.u8.data());
    const std::size_t off = app.add(n, elem * comps, [&](char* d) { if (n) std::memcpy(d, src, n * comps * elem); });
    arrays += fmt::format("<DataArray type=\"{}\" Name=\"{}\"{} format=\"appended\" offset=\"{}\"/>\n",
                          f32 ? "Float32" : u32 ? "UInt32" : "UInt8", f.name,
                          comps > 1 ? fmt::format(" NumberOfComponents=\"{}\"", comps) : std::string(), off);
  };
  for (const VtpField* f : std_fields) add_field(*f);
  for (const VtpField& f : extra) add_field(f);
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
      "<PointData{4}>\n{1}</PointData>\n"
      "<Points>\n<DataArray type=\"Float64\" Name=\"position\" NumberOfComponents=\"3\" format=\"appended\" offset=\"{5}\"/>\n</Points>\n"
      "<Verts>\n<DataArray type=\"UInt32\" Name=\"connectivity\" format=\"appended\" offset=\"{2}\"/>\n"
      "<DataArray type=\"UInt32\" Name=\"offsets\" format=\"appended\" offset=\"{3}\"/>\n</Verts>\n"
      "</Piece>\n</PolyData>\n<AppendedData encoding=\"raw\">\n_",
      n, arrays, o_conn, o_off, scalars_attr, o_pos);
  xml += app.data();
  xml += "\n</AppendedData>\n</VTKFile>\n";
  write_file_atomic(path, xml);
}

} // namespace

void write_vtp(const std::string& path, const ParticleStore& s, const std::vector<float>& pressure,
               const std::vector<VtpField>& extra) {
  const std::size_t n = s.size();
  std::vector<double> xyz(3 * n);
  for (std::size_t i = 0; i < n; ++i) { xyz[3 * i] = s.x[i]; xyz[3 * i + 1] = s.y[i]; xyz[3 * i + 2] = s.z[i]; }
  VtpField vel{"velocity", std::vector<float>(3 * n), {}, {}}, rho{"density", s.rho, {}, {}}, p{"pressure", pressure, {}, {}};
  for (std::size_t i = 0; i < n; ++i) { vel.f32[3 * i] = s.vx[i]; vel.f32[3 * i + 1] = s.vy[i]; vel.f32[3 * i + 2] = s.vz[i]; }
  VtpField type{"type", {}, s.kind, {}}, id{"id", {}, {}, s.id};
  write_poly_points(path, n, xyz, {&vel, &rho, &p, &type, &id}, extra, " Scalars=\"density\" Vectors=\"velocity\"");
}

void write_pvtp(const std::string& path, const std::vector<std::string>& pieces, const std::vector<VtpField>& extra) {
  // The arrays of write_vtp, in its order, then the extra ones (their type from the filled vector).
  std::string arrays = "<PDataArray type=\"Float32\" Name=\"velocity\" NumberOfComponents=\"3\"/>\n"
                       "<PDataArray type=\"Float32\" Name=\"density\"/>\n"
                       "<PDataArray type=\"Float32\" Name=\"pressure\"/>\n"
                       "<PDataArray type=\"UInt8\" Name=\"type\"/>\n"
                       "<PDataArray type=\"UInt32\" Name=\"id\"/>\n";
  for (const VtpField& f : extra)
    arrays += fmt::format("<PDataArray type=\"{}\" Name=\"{}\"/>\n",
                          !f.f32.empty() ? "Float32" : !f.u32.empty() ? "UInt32" : "UInt8", f.name);
  std::string xml = fmt::format("<?xml version=\"1.0\"?>\n"
                                "<VTKFile type=\"PPolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
                                "header_type=\"UInt32\">\n<PPolyData GhostLevel=\"0\">\n"
                                "<PPointData Scalars=\"density\" Vectors=\"velocity\">\n{}</PPointData>\n"
                                "<PPoints>\n<PDataArray type=\"Float64\" Name=\"position\" NumberOfComponents=\"3\"/>\n"
                                "</PPoints>\n",
                                arrays);
  for (const std::string& p : pieces) xml += fmt::format("<Piece Source=\"{}\"/>\n", p);
  xml += "</PPolyData>\n</VTKFile>\n";
  write_file_atomic(path, xml);
}

void write_points_vtp(const std::string& path, const std::vector<double>& xyz, const std::vector<VtpField>& fields) {
  write_poly_points(path, xyz.size() / 3, xyz, {}, fields, "");
}

void PvdSeries::add(double time, const std::string& relative_file, int part) {
  entries_.emplace_back(time, relative_file);
  parts_.push_back(part);
  write();
}

void PvdSeries::write() const {
  std::string xml = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  for (std::size_t k = 0; k < entries_.size(); ++k)
    xml += fmt::format("<DataSet timestep=\"{:.9g}\" part=\"{}\" file=\"{}\"/>\n", entries_[k].first, parts_[k],
                       entries_[k].second);
  xml += "</Collection>\n</VTKFile>\n";
  write_file_atomic(path_, xml);
}

} // namespace froude::io
