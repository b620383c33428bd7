#pragma once
// ParaView PolyData (.vtp) snapshots with the data appended raw after the XML header, and the
// .pvd collection that lists them by time. Files are written atomically.
#include <string>
#include <vector>

#include "froude/particles/particle_store.hpp"

namespace froude::io {

// Writes position, velocity, density, pressure, type and id of every particle.
void write_vtp(const std::string& path, const ParticleStore& s, const std::vector<float>& pressure);

class PvdSeries {
public:
  explicit PvdSeries(std::string path) : path_(std::move(path)) {}
  // Records a snapshot file (relative to the .pvd) and rewrites the .pvd.
  void add(double time, const std::string& relative_file);

private:
  std::string path_;
  std::vector<std::pair<double, std::string>> entries_;
};

} // namespace froude::io
