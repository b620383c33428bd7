#include "froude/geometry/mesh_solid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace froude {
namespace {

using Vec = std::array<double, 3>;

Vec sub(const double* a, const double* b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// Closest point to p on triangle (a, b, c), by the Voronoi regions of its vertices, edges and face
// (Ericson, Real-Time Collision Detection, 5.1.5).
Vec closest_on_triangle(const double* p, const double* a, const double* b, const double* c) {
  const Vec ab = sub(b, a), ac = sub(c, a), ap = sub(p, a);
  const auto at = [&](double s, double t) {
    return Vec{a[0] + s * ab[0] + t * ac[0], a[1] + s * ab[1] + t * ac[1], a[2] + s * ab[2] + t * ac[2]};
  };
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return at(0, 0);
  const Vec bp = sub(p, b);
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return at(1, 0);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return at(d1 / (d1 - d3), 0);
  const Vec cp = sub(p, c);
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return at(0, 1);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return at(0, d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return at(1 - w, w);
  }
  const double denom = 1 / (va + vb + vc);
  return at(vb * denom, vc * denom);
}

// Twice the signed area of (p, q, x) in the x-y plane, computed from the lexicographically smaller
// of p and q, so that the edge walked the other way gives exactly the negated value.
double edge_function(const double* p, const double* q, double x, double y) {
  const bool swap = q[0] < p[0] || (q[0] == p[0] && q[1] < p[1]);
  const double* s = swap ? q : p;
  const double* e = swap ? p : q;
  const double w = (e[0] - s[0]) * (y - s[1]) - (e[1] - s[1]) * (x - s[0]);
  return swap ? -w : w;
}

// A point on edge p -> q of a counter-clockwise triangle belongs to it when the edge is a top or
// left edge; the neighbour across the edge walks it the other way and so does not take the point.
bool top_left(const double* p, const double* q) {
  const double dx = q[0] - p[0], dy = q[1] - p[1];
  return dy < 0 || (dy == 0 && dx < 0);
}

// The triangle's vertices counter-clockwise seen from +z; false for a vertical triangle.
bool counter_clockwise(const double (&v)[3][3], const double* ring[3]) {
  ring[0] = v[0];
  ring[1] = v[1];
  ring[2] = v[2];
  const double area2 = edge_function(ring[0], ring[1], ring[2][0], ring[2][1]);
  if (area2 < 0) std::swap(ring[1], ring[2]);
  return area2 != 0;
}

// Where the vertical line through (x, y) crosses the counter-clockwise triangle `ring` (z), if it
// does; a line through an edge or vertex crosses exactly one of the triangles sharing it.
bool crossing(const double* const ring[3], double x, double y, double& z) {
  double w[3];
  for (int e = 0; e < 3; ++e) {
    const double* p = ring[(e + 1) % 3];
    const double* q = ring[(e + 2) % 3];
    w[e] = edge_function(p, q, x, y); // weight of vertex e
    if (!(w[e] > 0 || (w[e] == 0 && top_left(p, q)))) return false;
  }
  z = (w[0] * ring[0][2] + w[1] * ring[1][2] + w[2] * ring[2][2]) / (w[0] + w[1] + w[2]);
  return true;
}

} // namespace

MeshSolid::MeshSolid(const TriangleMesh& mesh, const ParticleLattice& lattice, double reach)
    : lattice_(lattice), reach_(reach) {
  tris_.reserve(mesh.triangles.size());
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  for (const auto& t : mesh.triangles) {
    Triangle tr;
    for (int v = 0; v < 3; ++v)
      for (int a = 0; a < 3; ++a) {
        tr.v[v][a] = mesh.vertices[t[v]][a];
        lo[a] = std::min(lo[a], tr.v[v][a]);
        hi[a] = std::max(hi[a], tr.v[v][a]);
      }
    tris_.push_back(tr);
  }
  const double dp = lattice_.dp;
  for (int a = 0; a < 3; ++a) {
    if (lattice_.dim == 2 && a == 1) { lo_[a] = hi_[a] = 0; continue; }
    lo_[a] = long(std::floor((lo[a] - reach_ - lattice_.origin[a]) / dp - lattice_.shift)) - 1;
    hi_[a] = long(std::ceil((hi[a] + reach_ - lattice_.origin[a]) / dp - lattice_.shift)) + 1;
  }
  for (int a = 0; a < 3; ++a) bucket_lo_[a] = lo[a] - reach_;
  // Buckets no smaller than the reach (so one bucket holds every triangle within reach of a point
  // in it), and not more than about 4 million of them.
  bucket_side_ = std::max(reach_, 0.5 * dp);
  const auto count = [&] {
    double n = 1;
    for (int a = 0; a < 3; ++a) n *= std::floor((hi[a] - lo[a] + 2 * reach_) / bucket_side_) + 1;
    return n;
  };
  while (count() > 4e6) bucket_side_ *= 1.5;
  for (int a = 0; a < 3; ++a) nb_[a] = long(std::floor((hi[a] - lo[a] + 2 * reach_) / bucket_side_)) + 1;
  build_columns();
  build_buckets();
}

void MeshSolid::build_columns() {
  const long nx = hi_[0] - lo_[0] + 1, ny = hi_[1] - lo_[1] + 1;
  columns_.assign(std::size_t(nx * ny), {});
  const double dp = lattice_.dp;
  for (const Triangle& t : tris_) {
    const double* ring[3];
    if (!counter_clockwise(t.v, ring)) continue; // vertical: the ray along z never crosses it alone
    const double *a = ring[0], *b = ring[1], *c = ring[2];
    long i0, i1, j0 = 0, j1 = 0;
    const double xlo = std::min({a[0], b[0], c[0]}), xhi = std::max({a[0], b[0], c[0]});
    i0 = std::max(lo_[0], long(std::floor((xlo - lattice_.origin[0]) / dp - lattice_.shift)));
    i1 = std::min(hi_[0], long(std::ceil((xhi - lattice_.origin[0]) / dp - lattice_.shift)));
    if (lattice_.dim == 3) {
      const double ylo = std::min({a[1], b[1], c[1]}), yhi = std::max({a[1], b[1], c[1]});
      j0 = std::max(lo_[1], long(std::floor((ylo - lattice_.origin[1]) / dp - lattice_.shift)));
      j1 = std::min(hi_[1], long(std::ceil((yhi - lattice_.origin[1]) / dp - lattice_.shift)));
    }
    for (long j = j0; j <= j1; ++j) {
      const double y = lattice_.dim == 3 ? lattice_.coord(1, j) : 0.0;
      for (long i = i0; i <= i1; ++i) {
        const double x = lattice_.coord(0, i);
        double z;
        if (crossing(ring, x, y, z)) columns_[std::size_t((i - lo_[0]) + (j - lo_[1]) * nx)].push_back(z);
      }
    }
  }
  for (auto& col : columns_) std::sort(col.begin(), col.end());
}

void MeshSolid::build_buckets() {
  buckets_.assign(std::size_t(nb_[0] * nb_[1] * nb_[2]), {});
  for (std::uint32_t n = 0; n < tris_.size(); ++n) {
    long b0[3], b1[3];
    for (int a = 0; a < 3; ++a) {
      const double lo = std::min({tris_[n].v[0][a], tris_[n].v[1][a], tris_[n].v[2][a]}) - reach_;
      const double hi = std::max({tris_[n].v[0][a], tris_[n].v[1][a], tris_[n].v[2][a]}) + reach_;
      b0[a] = std::clamp(long(std::floor((lo - bucket_lo_[a]) / bucket_side_)), 0L, nb_[a] - 1);
      b1[a] = std::clamp(long(std::floor((hi - bucket_lo_[a]) / bucket_side_)), 0L, nb_[a] - 1);
    }
    for (long k = b0[2]; k <= b1[2]; ++k)
      for (long j = b0[1]; j <= b1[1]; ++j)
        for (long i = b0[0]; i <= b1[0]; ++i) buckets_[std::size_t(i + nb_[0] * (j + nb_[1] * k))].push_back(n);
  }
}

bool MeshSolid::inside(long i, long j, double z) const {
  if (i < lo_[0] || i > hi_[0] || j < lo_[1] || j > hi_[1]) return false;
  const auto& col = columns_[std::size_t((i - lo_[0]) + (j - lo_[1]) * (hi_[0] - lo_[0] + 1))];
  const auto below = std::lower_bound(col.begin(), col.end(), z) - col.begin();
  return below % 2 == 1;
}

bool MeshSolid::contains(const double p[3]) const {
  // The buckets of p's column hold every triangle whose bounding box (grown by the reach) it meets.
  const double y = lattice_.dim == 3 ? p[1] : 0.0, q[2] = {p[0], y};
  long b[2];
  for (int a = 0; a < 2; ++a) {
    const double f = std::floor((q[a] - bucket_lo_[a]) / bucket_side_);
    if (f < 0 || f >= double(nb_[a])) return false;
    b[a] = long(f);
  }
  std::vector<std::uint32_t> near;
  for (long k = 0; k < nb_[2]; ++k) {
    const auto& bucket = buckets_[std::size_t(b[0] + nb_[0] * (b[1] + nb_[1] * k))];
    near.insert(near.end(), bucket.begin(), bucket.end());
  }
  std::sort(near.begin(), near.end());
  near.erase(std::unique(near.begin(), near.end()), near.end());
  std::size_t below = 0;
  for (std::uint32_t n : near) {
    const double* ring[3];
    double z;
    if (counter_clockwise(tris_[n].v, ring) && crossing(ring, p[0], y, z) && z < p[2]) ++below;
  }
  return below % 2 == 1;
}

bool MeshSolid::nearest(const double p[3], NearestPoint& out) const {
  long b[3];
  for (int a = 0; a < 3; ++a) {
    const double f = std::floor((p[a] - bucket_lo_[a]) / bucket_side_);
    if (f < 0 || f >= double(nb_[a])) return false;
    b[a] = long(f);
  }
  double best = std::numeric_limits<double>::max();
  const Triangle* on = nullptr;
  for (std::uint32_t n : buckets_[std::size_t(b[0] + nb_[0] * (b[1] + nb_[1] * b[2]))]) {
    const Vec q = closest_on_triangle(p, tris_[n].v[0], tris_[n].v[1], tris_[n].v[2]);
    const Vec d = sub(p, q.data());
    const double d2 = dot(d, d);
    if (d2 < best) {
      best = d2;
      on = &tris_[n];
      for (int a = 0; a < 3; ++a) out.point[a] = q[a];
    }
  }
  if (!(best <= reach_ * reach_)) return false;
  out.distance = std::sqrt(best);
  const Vec e1 = sub(on->v[1], on->v[0]), e2 = sub(on->v[2], on->v[0]);
  const Vec c{e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
  const double len = std::sqrt(dot(c, c));
  for (int a = 0; a < 3; ++a) out.normal[a] = len > 0 ? c[a] / len : 0.0;
  return true;
}

} // namespace froude
