#include "froude/geometry/mesh_symmetry.hpp"

#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace froude {
namespace {

std::int64_t key(const long c[3]) {
  return (std::int64_t(c[0]) * 73856093) ^ (std::int64_t(c[1]) * 19349663) ^ (std::int64_t(c[2]) * 83492791);
}

} // namespace

bool mirror_symmetric(const TriangleMesh& mesh, int axis, double at, double tol) {
  // Vertices hashed in cells of tol: a reflection is looked for in its cell and the 26 around it.
  std::unordered_multimap<std::int64_t, std::size_t> cells;
  cells.reserve(mesh.vertices.size());
  auto cell_of = [&](const double* p, long c[3]) {
    for (int a = 0; a < 3; ++a) c[a] = long(std::floor(p[a] / tol));
  };
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    long c[3];
    cell_of(mesh.vertices[i].data(), c);
    cells.emplace(key(c), i);
  }
  for (const auto& v : mesh.vertices) {
    double r[3] = {v[0], v[1], v[2]};
    r[axis] = 2 * at - r[axis];
    long c[3];
    cell_of(r, c);
    bool found = false;
    for (int dx = -1; dx <= 1 && !found; ++dx)
      for (int dy = -1; dy <= 1 && !found; ++dy)
        for (int dz = -1; dz <= 1 && !found; ++dz) {
          const long n[3] = {c[0] + dx, c[1] + dy, c[2] + dz};
          const auto range = cells.equal_range(key(n));
          for (auto it = range.first; it != range.second && !found; ++it) {
            const auto& w = mesh.vertices[it->second];
            found = std::fabs(w[0] - r[0]) <= tol && std::fabs(w[1] - r[1]) <= tol && std::fabs(w[2] - r[2]) <= tol;
          }
        }
    if (!found) return false;
  }
  return true;
}

} // namespace froude
