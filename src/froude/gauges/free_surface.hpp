#pragma once
// Free-surface particles: a fluid particle is at the free surface when its kernel
// support is not filled with matter on one side. Two tests, after Marrone et al. (2010, CMAME
// 199, "Fast free-surface detection and level-set function definition in SPH solvers"):
//   1. the divergence of position, div r_i = sum_j (r_j - r_i) . grad_i W_ij V_j over fluid and
//      boundary neighbours (V_j = m_j / rho_j), is dim where the support is full; a particle with
//      div r >= candidate_fraction x dim is interior (the cheap filter);
//   2. for the others, the outward normal n_i = -grad C_i / |grad C_i| (C = sum_j W_ij V_j, the
//      colour function) and a scan cone about it (half-angle cone_half_angle, as long as the kernel
//      support): the particle is at the free surface when no neighbour, fluid or boundary, lies
//      inside the cone.
// Walls and floating bodies count as matter, so fluid against a wall is not "surface"; mirror and
// periodic images count as neighbours. Open-boundary buffer particles count as matter too but
// are never flagged themselves.
#include <cstdint>
#include <vector>

#include "froude/solver/simulation.hpp"

namespace froude {

struct FreeSurfaceOptions {
  double candidate_fraction = 0.85;  // of dim: div r below this goes to the cone test
  double cone_half_angle = 0.7853981633974483; // rad (45 deg)
};

struct FreeSurface {
  std::vector<std::uint8_t> flag;     // per particle of the store: 1 = fluid at the free surface
  std::vector<float> divergence;      // div r (boundary particles: 0)
  std::vector<float> nx, ny, nz;      // outward unit normal where flagged, else 0
  std::size_t count = 0;
};

FreeSurface detect_free_surface(const Simulation& sim, const FreeSurfaceOptions& o = {});

} // namespace froude
