#pragma once
// A body's boundary particles laid along its surface instead of on the lattice. Layer l lies at
// depth first_depth + l dp along the inward normal. It holds as many particles as the lattice
// has sites in the band one dp thick about that depth (so the particles per area are the
// lattice's, one per dp^2), moved onto the layer and then relaxed over it to a near-even spacing.
//
// Why: on the lattice the outermost particles' depths spread over [0, dp) with where the lattice
// cuts the body, and mDBC's ghost nodes (mirrored across the surface) spread with them. A hull's
// lift then moves by about ±8 N of 70 N as it shifts by a fraction of dp (docs/validation.md,
// "where the lattice cuts the hull"). Here every particle of a layer has the same depth.
#include <cstddef>
#include <vector>

#include "froude/geometry/mesh_particles.hpp"

namespace froude {

// A mirror plane that cuts the body: coordinate `axis` = `at`, the domain on the side `side`
// (+1: coordinates >= at). Particles within dp/4 of it are put on it (each its own image);
// the others keep to the domain side and are relaxed against their neighbours' images.
// (Sites are made in the body's frame, where the planes are moved with it.)
struct MirrorPlane {
  int axis = 1;
  double at = 0;
  int side = 1;
};

struct ConformingStats {
  std::size_t layer_particles = 0; // in the relaxed layers (the rest are deep lattice sites)
  double min_spacing = 0;          // nearest pair in one layer, over dp
  double mean_spacing = 0;         // mean distance to the nearest neighbour in its layer, over dp
  double max_depth_error = 0;      // largest |depth - the layer's depth|, over dp
  std::size_t dropped = 0;         // folded over the middle of a thin part (nearer the other face)
  bool body_frame = false;         // proposed in the body's frame (else by the case's lattice)
};

// The sites are proposed by a lattice of the case's dp laid in the body's own frame (the centroid
// and principal axes of its volume), so that they stand the same way relative to the body however
// it is placed; where a mirror plane is not normal to a body axis, by the case's `lattice`.
// MeshFill::solid keeps the lattice sites deeper than the last layer by at least 3 dp / 4.
std::vector<MeshSite> conforming_sites(const TriangleMesh& mesh, const ParticleLattice& lattice, MeshFill fill,
                                       int layers, double first_depth, const std::vector<MirrorPlane>& mirrors,
                                       MeshFillReport& report, ConformingStats& stats);

} // namespace froude
