#pragma once
// Modified dynamic boundaries (mDBC; English et al. 2022, Comp. Part. Mech. 9, 1-15), the sums: for
// every boundary particle, its ghost node (its mirror image across the boundary interface, from the
// particle's stored normal and distance: the exact geometry, not its neighbourhood) samples the
// fluid with the first-order corrected interpolation of Liu and Liu (2006), and the particle takes
// the ghost's pressure cloned along the normal with the hydrostatic and wall-acceleration term
// (sph/mdbc_terms.hpp) and, for the pair terms, the slip mode's velocity. Run before every force
// pass; the boundary densities then carry no history of their own (a resume recomputes them).
#include <cstdint>
#include <vector>

#include "froude/backends/backend.hpp"
#include "froude/backends/cpu/interactions.hpp"
#include "froude/boundaries/moments_at_points.hpp"
#include "froude/neighbours/cell_grid.hpp"
#include "froude/particles/particle_store.hpp"
#include "froude/sph/kernel_moments.hpp"
#include "froude/sph/mdbc_terms.hpp"
#include "froude/sph/physics_params.hpp"

namespace froude {

// The thresholds (sph::kMdbcDetThreshold, sph::kMdbcWetKernelSum), the body frames
// (MdbcBodyFrame) and what each particle takes from its ghost (sph::mdbc_from_ghost) are in
// sph/mdbc_terms.hpp, which the device engine shares.
using sph::kMdbcDetThreshold;
using sph::kMdbcWetKernelSum;

// The correction and the buffers it reuses from step to step (ghost positions, the moments at
// them and at the dry particles).
class MdbcBoundaries {
public:
  // Sets the density of every boundary particle [0, boundary_count) that is not a ghost of a
  // partitioned run, and fills `out` (resized to boundary_count). `bodies`: one frame per floating
  // body (ParticleStore::body - 1), empty without bodies. The store must carry the walls' surfaces.
  // The sums run on the CPU backend's loops for `isa`.
  MdbcCounts apply(cpu::Isa isa, const PhysicsParams& prm, ParticleStore& s, const CellGrid& grid,
                   const CellRanges& fluid_cells, const std::vector<MdbcBodyFrame>& bodies, BoundaryVelocities& out);
  // Bytes held in the buffers (for the solver's memory per particle).
  double bytes() const;

private:
  std::vector<double> gx_, gy_, gz_;       // per boundary particle: its ghost node (inside the domain)
  std::vector<float> sx_, sy_, sz_;        // the vector to the interface (world axes)
  std::vector<std::uint8_t> no_ghost_, flip_; // no interface known; velocity components to reverse (mirror)
  MomentsAtPoints ghosts_; // the fluid's moments at the ghosts
  // The dry particles (their positions, and the fluid's moments there).
  std::vector<std::uint8_t> dry_;
  std::vector<std::uint32_t> dry_index_;
  std::vector<double> dry_x_, dry_y_, dry_z_;
  MomentsAtPoints at_dry_;
  std::uint64_t move_dry_with_fluid(cpu::Isa isa, const PhysicsParams& prm, ParticleStore& s, const CellGrid& grid,
                                    const CellRanges& fluid_cells, BoundaryVelocities& out);
};

} // namespace froude
