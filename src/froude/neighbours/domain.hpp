#pragma once
// The region the particles live in, as the case gives it: the cell grid is laid over it, and its
// faces say how particles leave it.
#include <cmath>
#include <cstddef>

#include "froude/sph/host_device.hpp"

namespace froude {

// Along a periodic axis [lo, hi): the shift that brings a particle back in. A particle moves far
// less than a period per step, so one shift is enough.
FROUDE_HD double periodic_shift(double x, double lo, double hi) {
  const double len = hi - lo;
  return x < lo ? len : (x >= hi ? -len : 0.0);
}

// At a mirror face (lo where mirror_lo, hi where mirror_hi): a fluid particle that crossed it comes
// back as its own image. True where it did; x is then reflected and the caller reverses the normal
// velocity (Verlet's previous one too), so no particle is lost.
FROUDE_HD bool reflect_at_mirror(double& x, double lo, double hi, bool mirror_lo, bool mirror_hi) {
  const bool below = mirror_lo && x < lo, above = mirror_hi && x > hi;
  if (!below && !above) return false;
  x = below ? 2 * lo - x : 2 * hi - x;
  return true;
}

// Fluid leaving it along a plain axis is excluded; along a periodic axis it re-enters on the other
// side (the period is hi - lo); at a mirror face (a symmetry plane) it is reflected back, and every
// particle near the face interacts with the mirror images of its neighbours.
struct Domain {
  double lo[3] = {0, 0, 0};
  double hi[3] = {1, 1, 1};
  bool periodic[3] = {false, false, false};
  bool mirror_lo[3] = {false, false, false}; // the face at lo is a mirror plane (xmin, ymin, zmin)
  bool mirror_hi[3] = {false, false, false}; // the face at hi is (xmax, ymax, zmax)
  bool any_mirror() const {
    for (int a = 0; a < 3; ++a)
      if (mirror_lo[a] || mirror_hi[a]) return true;
    return false;
  }
  // The mirrored axes (each at its lo face where both faces are mirrors): the whole problem is
  // the domain and its reflections across these, 2^mirror_count() copies.
  int mirror_count() const {
    int k = 0;
    for (int a = 0; a < 3; ++a) k += mirror_lo[a] || mirror_hi[a] ? 1 : 0;
    return k;
  }
  // Image m (1 .. 2^mirror_count() - 1; bit k: reflected across the k-th mirrored axis' plane) of
  // a point x moving at v, in place. False where the image is the point itself (it lies on every
  // plane it is reflected across), which the whole problem holds once.
  template <class V>
  bool mirror_image(std::size_t m, double x[3], V v[3], double on_plane) const {
    bool itself = true;
    std::size_t k = 0;
    for (int a = 0; a < 3; ++a) {
      if (!(mirror_lo[a] || mirror_hi[a])) continue;
      if (m >> k++ & 1u) {
        const double plane = mirror_lo[a] ? lo[a] : hi[a];
        itself = itself && std::fabs(x[a] - plane) < on_plane;
        x[a] = 2 * plane - x[a];
        v[a] = -v[a];
      }
    }
    return !itself;
  }
};

} // namespace froude
