#pragma once
// The guard's verdict on a fluid particle after a step, written once for every backend: the CPU
// step's loop and the device backend's functor call these.
#include <cmath>
#include <cstdint>

#include "froude/sph/host_device.hpp"
#include "froude/sph/physics_params.hpp"

namespace froude::sph {

// Why a fluid particle is flagged after a step. Any value but keep takes it out of the neighbour
// structure (the sort drops it); non_finite, and density_limits where the case says stop, stop the
// run (ParticleGuard::stops). open_boundary: an outlet took it; handed_off: a ghost, or a particle
// another sub-domain now owns (neither counts as excluded).
enum GuardFlag : std::uint8_t {
  keep = 0, outside_domain = 1, density_limits = 2, non_finite = 3, open_boundary = 4, handed_off = 5
};

template <class P>
FROUDE_HD bool all_finite(P x, P y, P z, float vx, float vy, float vz, float rho) {
  return std::isfinite(x) && std::isfinite(y) && std::isfinite(z) && std::isfinite(vx) && std::isfinite(vy) &&
         std::isfinite(vz) && std::isfinite(rho);
}

struct ParticleGuard {
  double lo[3], hi[3]; // the domain: leaving it along a non-periodic axis excludes a particle
  bool periodic[3];
  bool three;          // a 3-D run (in 2-D y is not checked)
  float rho_min, rho_max;
  bool stop_on_density_limits;

  // A fluid particle at (x, y, z) with density rho; finite: all its values are (all_finite).
  FROUDE_HD GuardFlag flag(double x, double y, double z, float rho, bool finite) const {
    const bool inside = (periodic[0] || (x >= lo[0] && x <= hi[0])) && (periodic[2] || (z >= lo[2] && z <= hi[2])) &&
                        (!three || periodic[1] || (y >= lo[1] && y <= hi[1]));
    const bool rho_ok = rho >= rho_min && rho <= rho_max;
    return !finite ? non_finite : !rho_ok ? density_limits : !inside ? outside_domain : keep;
  }
  FROUDE_HD bool stops(std::uint8_t f) const {
    return f == non_finite || (f == density_limits && stop_on_density_limits);
  }
};

inline ParticleGuard particle_guard(const PhysicsParams& prm, const double lo[3], const double hi[3],
                                    const bool periodic[3]) {
  ParticleGuard g{};
  for (int a = 0; a < 3; ++a) {
    g.lo[a] = lo[a];
    g.hi[a] = hi[a];
    g.periodic[a] = periodic[a];
  }
  g.three = prm.dim == 3;
  g.rho_min = prm.rho_min;
  g.rho_max = prm.rho_max;
  g.stop_on_density_limits = prm.stop_on_density_limits;
  return g;
}

} // namespace froude::sph
