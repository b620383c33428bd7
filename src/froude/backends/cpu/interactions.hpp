#pragma once
// The CPU driver of the pair terms: one gather-form pass per particle over the cells around it,
// OpenMP over particles. Fluid particles take momentum, continuity and density diffusion from
// fluid and wall neighbours; wall particles (DBC) take continuity from fluid neighbours only, and
// the particles of floating bodies also the momentum equation's fluid terms (their acceleration
// from the fluid, summed into the body's force).
#include <cstddef>
#include <cstdint>

#include "froude/neighbours/cell_grid.hpp"
#include "froude/particles/particle_store.hpp"
#include "froude/sph/physics_params.hpp"

namespace froude::cpu {

// Wall normals and depths behind the surface, per wall particle (for the Morris no-slip).
struct WallSurfaceView {
  const float* nx = nullptr;
  const float* ny = nullptr;
  const float* nz = nullptr;
  const float* dist = nullptr;
};

struct InteractionInput {
  ParticleView p;
  std::size_t n_boundary;
  std::size_t n;
  const CellRanges* fluid_cells;   // ranges are offsets from n_boundary
  const CellRanges* wall_cells;    // ranges are offsets from 0
  const CellGrid* grid;
  WallSurfaceView walls;           // set when PhysicsParams::morris_no_slip (laminar viscosity)
  const std::uint16_t* body = nullptr; // per wall particle: floating body + 1, 0 = fixed; null: none
  // Per cell column along x (a partitioned run's sub-domain): 1 where the cells hold only ghosts,
  // which need no sums here (their owner forms them). Null: every cell.
  const std::uint8_t* skip_column = nullptr;
  // mDBC (PhysicsParams::boundary): the boundary particles' velocities as the fluid's continuity and
  // viscous terms see them (the slip mode's, per wall particle; null: their own), and no
  // continuity of their own (their densities come from the ghost nodes).
  const float* wall_vx = nullptr;
  const float* wall_vy = nullptr;
  const float* wall_vz = nullptr;
};

struct InteractionOutput {
  float* ax;
  float* ay;
  float* az;
  float* drho;
};

struct InteractionStats {
  float max_visc_dt = 0.f;         // max_ab |h v_ab . r_ab| / (r^2 + eta^2)   (seed eq. 10)
  std::uint64_t pairs = 0;          // neighbour interactions evaluated (within the support)
  std::uint64_t lanes = 0;          // SIMD lanes evaluated: candidates from the cell blocks, padding included
};

// Instruction sets with their own compiled copy of the loops, chosen at run time.
enum class Isa { generic, avx2, avx512 };
Isa detect_isa();
const char* isa_name(Isa isa);

InteractionStats compute_interactions(Isa isa, const PhysicsParams& prm, const InteractionInput& in,
                                      const InteractionOutput& out);

} // namespace froude::cpu
