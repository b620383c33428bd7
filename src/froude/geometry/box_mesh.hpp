#pragma once
// An axis-aligned box as a closed triangle mesh with outward normals (12 triangles): how a box
// body becomes a mesh, and a test shape.
#include <array>
#include <cstdint>

#include "froude/geometry/stl_mesh.hpp"

namespace froude {

inline TriangleMesh box_mesh(std::array<double, 3> lo, std::array<double, 3> hi) {
  TriangleMesh m;
  for (int k = 0; k < 8; ++k) m.vertices.push_back({(k & 1) ? hi[0] : lo[0], (k & 2) ? hi[1] : lo[1], (k & 4) ? hi[2] : lo[2]});
  // Each face as a quad counter-clockwise seen from outside.
  const int q[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : q) {
    m.triangles.push_back({std::uint32_t(f[0]), std::uint32_t(f[1]), std::uint32_t(f[2])});
    m.triangles.push_back({std::uint32_t(f[0]), std::uint32_t(f[2]), std::uint32_t(f[3])});
  }
  return m;
}

// A body box of a case (2-D: the x-z section, given a unit span in y).
inline TriangleMesh body_box_mesh(const double lo[3], const double hi[3], int dim) {
  return box_mesh({lo[0], dim == 2 ? -0.5 : lo[1], lo[2]}, {hi[0], dim == 2 ? 0.5 : hi[1], hi[2]});
}

} // namespace froude
