#include "froude/geometry/surface_samples.hpp"

#include <algorithm>
#include <cmath>

namespace froude {

namespace {

double distance2(const double* a, const double* b) {
  const double d[3] = {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
  return d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
}

// Halves the triangle across its longest edge until no edge is longer than `spacing`, one sample
// at each piece's centroid: a long thin triangle (the hull lofts' are 1 m by 2 cm) gets about
// area / spacing^2 samples, where cutting it into n x n similar pieces (n from its longest edge)
// gave (1 m / spacing)^2, forty times more at dp 0.04 m.
void bisect(const double* a, const double* b, const double* c, double spacing2, const double* normal, double area,
            std::vector<MeshSample>& out) {
  const double ab = distance2(a, b), bc = distance2(b, c), ca = distance2(c, a);
  if (std::max({ab, bc, ca}) <= spacing2) {
    MeshSample q;
    for (std::size_t k = 0; k < 3; ++k) {
      q.p[k] = (a[k] + b[k] + c[k]) / 3;
      q.n[k] = normal[k];
    }
    q.area = area;
    out.push_back(q);
    return;
  }
  // Rotate so that the longest edge is (p, q), r the opposite vertex; split at its midpoint m.
  const double *p = a, *q = b, *r = c;
  if (bc >= ab && bc >= ca) { p = b; q = c; r = a; }
  else if (ca >= ab && ca >= bc) { p = c; q = a; r = b; }
  const double m[3] = {0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1]), 0.5 * (p[2] + q[2])};
  bisect(p, m, r, spacing2, normal, 0.5 * area, out);
  bisect(m, q, r, spacing2, normal, 0.5 * area, out);
}

} // namespace

void add_triangle_samples(const double* a, const double* b, const double* c, double spacing, std::vector<MeshSample>& out) {
  double e1[3], e2[3];
  for (int i = 0; i < 3; ++i) { e1[i] = b[i] - a[i]; e2[i] = c[i] - a[i]; }
  const double cr[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
  const double twice = std::sqrt(cr[0] * cr[0] + cr[1] * cr[1] + cr[2] * cr[2]);
  if (!(twice > 0)) return;
  const double normal[3] = {cr[0] / twice, cr[1] / twice, cr[2] / twice};
  bisect(a, b, c, spacing * spacing, normal, 0.5 * twice, out);
}

std::vector<MeshSample> mesh_samples(const TriangleMesh& m, double spacing) {
  std::vector<MeshSample> out;
  for (const auto& t : m.triangles)
    add_triangle_samples(m.vertices[t[0]].data(), m.vertices[t[1]].data(), m.vertices[t[2]].data(), spacing, out);
  return out;
}

} // namespace froude
