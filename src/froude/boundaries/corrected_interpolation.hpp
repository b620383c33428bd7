#pragma once
// Kernel interpolation of fluid quantities at an arbitrary point (a ghost node) with the
// first-order consistency correction of Liu and Liu (2006): the value and gradient solve
//   [sum W V      sum r W V    ] [f    ]   [sum f W V  ]
//   [sum dW V     sum r (x) dW V] [grad f] = [sum f dW V ]
// over the fluid particles j around the point (r = x_j - x, dW = grad W, V = m / rho_j). Where the
// matrix is ill-conditioned (|det| below a threshold: few or one-sided neighbours) it falls back to
// the Shepard (zeroth-order) value with no gradient.
#include <array>

#include "froude/neighbours/cell_grid.hpp"
#include "froude/sph/corrected_solve.hpp"
#include "froude/sph/kernel_moments.hpp"
#include "froude/particles/particle_store.hpp"
#include "froude/sph/physics_params.hpp"

namespace froude {

// The fields interpolated: velocity x, y, z and density.
constexpr int kGhostFields = 4;

struct GhostSample {
  std::array<double, kGhostFields> value{};
  std::array<std::array<double, 3>, kGhostFields> gradient{}; // zero when not first order
  bool first_order = false;
  int neighbours = 0;
  double kernel_sum = 0; // sum W V over the fluid: about 1 where the support is full of fluid
  // The value extrapolated from the ghost node to point p: value + (p - ghost) . gradient.
  double at(int field, const double ghost[3], const double p[3]) const {
    return value[field] + gradient[field][0] * (p[0] - ghost[0]) + gradient[field][1] * (p[1] - ghost[1]) +
           gradient[field][2] * (p[2] - ghost[2]);
  }
};

// Only particles of kind fluid contribute (not walls, not buffers). Returns neighbours = 0 and
// zeros where the point has no fluid within the support.
GhostSample corrected_interpolation(const ParticleStore& s, const CellGrid& grid, const CellRanges& fluid_cells,
                                    const PhysicsParams& prm, const double point[3], double det_threshold);

// One field's first-order corrected value from kernel moments summed elsewhere (sph/corrected_solve.hpp).
using sph::CorrectedValue;
using sph::corrected_density;

} // namespace froude
