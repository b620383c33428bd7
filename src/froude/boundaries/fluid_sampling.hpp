#pragma once
// The fluid sampled at points that are not particles: kernel-interpolated fraction, pressure and
// velocity, and the water level on a vertical line. The open boundaries measure their levels with
// it in the middle of a step; the gauges, tests and tools read a Simulation through it.
#include "froude/neighbours/cell_grid.hpp"
#include "froude/particles/particle_store.hpp"
#include "froude/sph/physics_params.hpp"

namespace froude {

// The fluid particles and the neighbour structure they are sorted into: what point sampling needs.
struct FluidField {
  const ParticleStore& particles;
  const CellGrid& grid;
  const CellRanges& cells;
  const PhysicsParams& params;
};

// Kernel-interpolated fluid quantities at a point. Only particles of kind fluid count (not
// open-boundary buffers; a refinement level's buffer and passive particles do); periodic and
// mirror images do.
struct PointSample {
  double fraction = 0;    // sum_b W V_b over fluid particles
  double pressure = 0;    // Shepard-normalised pressure (Pa), 0 where dry
  double velocity[3] = {0, 0, 0};
};
PointSample sample_point(const FluidField& f, const double p[3]);

// Highest z on the vertical line (x, y) where the fluid fraction reaches 0.5, following the water
// column up from z_min (splashes separated from it by a dry gap are ignored); z_min where dry.
double water_level(const FluidField& f, double x, double y, double z_min, double z_max, double spacing);

// The points water_level samples, z_min, z_min + spacing, ... up to z_max (at least two), and the
// level from the fluid fractions sampled there (on whichever backend sampled them).
struct LevelLine {
  double z_min, z_max, spacing;
  int points() const;
  double z(int i) const;
  double level(const double* fractions) const;
};

} // namespace froude
