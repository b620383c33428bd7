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
#include "froude/boundaries/mdbc_counts.hpp"
#include "froude/boundaries/moments_at_points.hpp"
#include "froude/neighbours/cell_grid.hpp"
#include "froude/particles/particle_store.hpp"
#include "froude/sph/kernel_moments.hpp"
#include "froude/sph/physics_params.hpp"

namespace froude {

// Below this |determinant| of the (dim + 1)-square moment matrix (about 1 with a full support, 0
// with one-sided or collinear neighbours) the ghost's value falls back to Shepard's.
constexpr double kMdbcDetThreshold = 1e-3;
// A ghost whose kernel sum over the fluid (sum W m / rho) is below this is dry: the boundary
// particle takes rho0 (ambient pressure) and, in the continuity and viscous terms, the velocity of
// the fluid around the particle itself (PhysicsParams::mdbc_dry_moves_with_fluid; its wall's where
// no fluid is within its support, or with `own` slip). A full support sums to 1, a ghost on a flat
// free surface to about 0.5. Why the fluid's: such a particle has no water at its face, but water
// round an edge passes within its support, and a particle held at the wall's velocity then reads
// to that water as a converging and diverging flow. By the Fridsma's transom (4.49 m/s, dp 0.019 m)
// the dry column at the transom face put a continuity source of +5 /s on the water 2 dp before the
// edge and -4 to -11 /s at and after it, and the water there carried +2.7 kPa and -4.6 kPa
// where the bottom's pressure was 0.5-0.7 kPa (docs/validation.md).
constexpr double kMdbcWetKernelSum = 0.1;

// A floating body as mDBC sees it: the rotation from body axes (world axes at t = 0, in which the
// body particles' normals are stored) to world axes, and its rigid motion for the acceleration of
// each of its particles in the pressure clone, a + alpha x r + omega x (omega x r) with r from the
// CoG (the Simulation passes the body's mean accelerations over the last step, checkpointed).
struct MdbcBodyFrame {
  double R[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  double cog[3] = {0, 0, 0};
  double accel[3] = {0, 0, 0};   // of the CoG
  double alpha[3] = {0, 0, 0};   // angular acceleration
  double omega[3] = {0, 0, 0};   // angular velocity
  // The acceleration of the body point at world position p.
  void point_acceleration(const double p[3], double out[3]) const;
};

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
