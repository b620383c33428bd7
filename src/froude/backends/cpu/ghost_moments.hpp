#pragma once
// The CPU driver of the ghost nodes' kernel moments (sph/kernel_moments.hpp), the sums mDBC solves
// at every boundary particle's ghost node. Laid out as the pair pass is: the ghosts sorted by the
// cell they fall in, each cell's fluid neighbourhood copied once into a block, every ghost of the
// cell summing over it with the same branch-free SIMD lanes. Fluid and open-boundary buffer
// particles count (a buffer is fluid whose values are imposed: the floor under an inlet reads it).
#include <cstddef>

#include "froude/backends/cpu/interactions.hpp"
#include "froude/sph/kernel_moments.hpp"

namespace froude::cpu {

struct GhostInput {
  ParticleView p;                  // the particles (fluid in [n_boundary, n))
  std::size_t n_boundary = 0;
  const CellRanges* fluid_cells = nullptr; // offsets from n_boundary
  const CellGrid* grid = nullptr;
  // The ghost nodes in cell order (the cells' ranges in `ghost_cells`), inside the domain.
  const double* gx = nullptr;
  const double* gy = nullptr;
  const double* gz = nullptr;
  const CellRanges* ghost_cells = nullptr;
};

// Fills out[k] for every ghost k in the ranges of ghost_cells.
void compute_ghost_moments(Isa isa, const PhysicsParams& prm, const GhostInput& in, sph::KernelMoments* out);

} // namespace froude::cpu
