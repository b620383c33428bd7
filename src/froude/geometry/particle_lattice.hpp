#pragma once
// The one particle lattice of a case: site (i, j, k) sits at origin + (index + shift) dp, with
// shift = 1/2 for the centred lattice and 0 for the nodes lattice; in 2-D only j = 0 (y = 0).
// Boxes and meshes are both turned into particles on it, so they share sites exactly.
#include <cmath>
#include <cstdint>

namespace froude {

struct ParticleLattice {
  double origin[3] = {0, 0, 0};
  double dp = 0.01;
  double shift = 0.5;
  int dim = 3;

  double coord(int axis, long i) const { return origin[axis] + (double(i) + shift) * dp; }
  // Indices whose coordinate lies in [lo, hi] (tolerance 1e-6 dp). Nodes lattice: both ends
  // included, DualSPHysics' convention (sites on faces belong to the box). Centred lattice: [lo, hi),
  // so a face that falls on a site (a size that is not a multiple of dp) does not gain a layer, and
  // two boxes sharing a face never both fill it.
  void index_range(int axis, double lo, double hi, long& i0, long& i1) const {
    const double e = 1e-6;
    i0 = long(std::ceil((lo - origin[axis]) / dp - shift - e));
    i1 = long(std::floor((hi - origin[axis]) / dp - shift + (shift == 0 ? e : -e)));
  }
};

// One key per lattice index triple (or cell of side dp): 21 bits per axis, indices in
// [-2^20, 2^20) (the generator refuses a geometry whose indices do not fit).
inline std::uint64_t lattice_key(long i, long j, long k) {
  const auto u = [](long v) { return std::uint64_t(v + (1L << 20)) & ((1ULL << 21) - 1); };
  return u(i) | (u(j) << 21) | (u(k) << 42);
}

} // namespace froude
