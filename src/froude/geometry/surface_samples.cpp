#include "froude/geometry/surface_samples.hpp"

#include <algorithm>
#include <cmath>

namespace froude {

void add_triangle_samples(const double* a, const double* b, const double* c, double spacing, std::vector<MeshSample>& out) {
  double e1[3], e2[3], len = 0;
  for (int i = 0; i < 3; ++i) { e1[i] = b[i] - a[i]; e2[i] = c[i] - a[i]; }
  for (int i = 0; i < 3; ++i) len = std::max(len, std::fabs(e1[i]) + std::fabs(e2[i]));
  const double cr[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
  const double twice = std::sqrt(cr[0] * cr[0] + cr[1] * cr[1] + cr[2] * cr[2]);
  if (!(twice > 0)) return;
  const int n = std::max(1, int(std::ceil(len / spacing)));
  const double sub = 0.5 * twice / (double(n) * n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; i + j < n; ++j)
      for (int up = 0; up < (i + j + 1 < n ? 2 : 1); ++up) {
        // Barycentric centroid of the sub-triangle (i, j) pointing up or down.
        const double u = up == 0 ? (i + 1.0 / 3) / n : (i + 2.0 / 3) / n;
        const double v = up == 0 ? (j + 1.0 / 3) / n : (j + 2.0 / 3) / n;
        MeshSample q;
        for (int k = 0; k < 3; ++k) {
          q.p[std::size_t(k)] = a[k] + u * e1[k] + v * e2[k];
          q.n[std::size_t(k)] = cr[k] / twice;
        }
        q.area = sub;
        out.push_back(q);
      }
}

std::vector<MeshSample> mesh_samples(const TriangleMesh& m, double spacing) {
  std::vector<MeshSample> out;
  for (const auto& t : m.triangles)
    add_triangle_samples(m.vertices[t[0]].data(), m.vertices[t[1]].data(), m.vertices[t[2]].data(), spacing, out);
  return out;
}

} // namespace froude
