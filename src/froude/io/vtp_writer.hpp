#pragma once
// ParaView PolyData (.vtp) snapshots with the data appended raw after the XML header, and the
// .pvd collection that lists them by time. Files are written atomically.
#include <cstdint>
#include <string>
#include <vector>

#include "froude/particles/particle_store.hpp"

namespace froude::io {

// A named per-point array (one of the vectors filled: n entries, or 3 n for a vector).
struct VtpField {
  std::string name;
  std::vector<float> f32;
  std::vector<std::uint8_t> u8;
  std::vector<std::uint32_t> u32;
};

// Writes position, velocity, density, pressure, type and id of every particle, and `extra`.
void write_vtp(const std::string& path, const ParticleStore& s, const std::vector<float>& pressure,
               const std::vector<VtpField>& extra = {});
// The parallel file (.pvtp) of a snapshot written in pieces (one write_vtp per rank, each with
// the same `extra` fields, given here by name and type), relative to the .pvtp's folder.
void write_pvtp(const std::string& path, const std::vector<std::string>& pieces, const std::vector<VtpField>& extra);
// Writes points (x, y, z per point) with the given per-point arrays only.
void write_points_vtp(const std::string& path, const std::vector<double>& xyz, const std::vector<VtpField>& fields);

class PvdSeries {
public:
  using Entries = std::vector<std::pair<double, std::string>>;
  // `entries`: snapshots already listed (a resumed run); the .pvd is rewritten at the next add().
  // `parts`: theirs (empty: all 0).
  explicit PvdSeries(std::string path, Entries entries = {}, std::vector<int> parts = {})
      : path_(std::move(path)), entries_(std::move(entries)), parts_(std::move(parts)) {
    parts_.resize(entries_.size(), 0);
  }
  // Records a snapshot file (relative to the .pvd) and rewrites the .pvd. Several parts at one
  // time (a refined run's levels) are shown together by ParaView as one multiblock data set.
  void add(double time, const std::string& relative_file, int part = 0);
  // Rewrites the .pvd with the entries it holds.
  void write() const;
  const Entries& entries() const { return entries_; }
  const std::vector<int>& parts() const { return parts_; }

private:
  std::string path_;
  Entries entries_;
  std::vector<int> parts_; // per entry
};

} // namespace froude::io
