#pragma once
// Kernel interpolation of fluid quantities at an arbitrary point (a ghost node) with the
// first-order consistency correction of Liu and Liu (2006), on the host's particle store: the
// sums and the solve are sph/corrected_sample.hpp's, which the device's buffer stage adds too.
#include <array>
#include <vector>

#include "froude/neighbours/cell_grid.hpp"
#include "froude/sph/corrected_sample.hpp"
#include "froude/sph/corrected_solve.hpp"
#include "froude/sph/kernel_moments.hpp"
#include "froude/particles/particle_store.hpp"
#include "froude/sph/physics_params.hpp"

namespace froude {

// Only particles of kind fluid contribute (not walls, not buffers), and with level_particles a
// refinement level's buffer and passive particles too (levels/: the other level's whole
// neighbourhood). Returns neighbours = 0 and zeros where the point has no fluid within the support.
sph::CorrectedSample corrected_interpolation(const ParticleStore& s, const CellGrid& grid, const CellRanges& fluid_cells,
                                             const PhysicsParams& prm, const double point[3], double det_threshold,
                                             bool level_particles = false);

// The same at many points at once (out[i] at points[i], each the one-point call's to the last
// bit): the points are taken cell by cell, and the particles around a cell are gathered once for
// all of its points, so that a refinement level's buffers (thousands a step) or an open
// boundary's ghost nodes cost little more than their neighbours' sums. Threads share the cells.
std::vector<sph::CorrectedSample> corrected_interpolation(const ParticleStore& s, const CellGrid& grid,
                                                          const CellRanges& fluid_cells, const PhysicsParams& prm,
                                                          const std::vector<std::array<double, 3>>& points,
                                                          double det_threshold, bool level_particles = false);

// One field's first-order corrected value from kernel moments summed elsewhere (sph/corrected_solve.hpp).
using sph::CorrectedValue;
using sph::corrected_density;

} // namespace froude
