#pragma once
// A closed triangle mesh seen from the particle lattice: which sites lie inside it and how far a
// site is from its surface. Built once per mesh and lattice; queries are cheap.
// - Inside: one ray along +z per lattice column (i, j), its crossings with the surface sorted once;
//   a site is inside when an odd number of crossings lie below it. Points on a shared edge or
//   vertex of the projection are given to exactly one triangle (the rasteriser's top-left rule),
//   so lattice-aligned meshes (a box whose faces fall on sites) are classified exactly.
// - Distance: exact point-triangle distance, only against the triangles in the few buckets near
//   the site (distances are only ever needed within a few dp of the surface).
#include <array>
#include <cstdint>
#include <vector>

#include "froude/geometry/particle_lattice.hpp"
#include "froude/geometry/stl_mesh.hpp"

namespace froude {

struct NearestPoint {
  double distance = 0;
  double point[3] = {0, 0, 0};  // closest point on the surface
  double normal[3] = {0, 0, 0}; // outward unit normal of the triangle it lies on
};

class MeshSolid {
public:
  // `reach`: the largest distance that nearest() will be asked about (m).
  MeshSolid(const TriangleMesh& mesh, const ParticleLattice& lattice, double reach);

  const ParticleLattice& lattice() const { return lattice_; }
  // Lattice index box of the sites that can be inside or within `reach` of the mesh.
  const long* index_lo() const { return lo_; }
  const long* index_hi() const { return hi_; }

  bool inside(long i, long j, double z) const;
  // Any point (not only a lattice site): inside when an odd number of the surface's crossings of
  // the vertical line through it lie below it (the same rule as a column's, found from the buckets).
  bool contains(const double p[3]) const;
  // Nearest surface point when closer than `reach`; false otherwise.
  bool nearest(const double p[3], NearestPoint& out) const;

private:
  struct Triangle { double v[3][3]; };
  void build_columns();
  void build_buckets();

  ParticleLattice lattice_;
  double reach_;
  std::vector<Triangle> tris_;
  long lo_[3], hi_[3];
  // Column (i, j): crossings z, sorted; index (i - lo) + (j - lo) * nx.
  std::vector<std::vector<double>> columns_;
  // Buckets of side >= reach over the mesh's bounding box grown by reach.
  double bucket_lo_[3], bucket_side_;
  long nb_[3];
  std::vector<std::vector<std::uint32_t>> buckets_;
};

} // namespace froude
