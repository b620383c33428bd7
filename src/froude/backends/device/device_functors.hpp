#pragma once
// The device engine's per-particle functors besides the pair pass (included by
// device_engine_impl.hpp, once per device system): the dt and skin reductions, the periodic wrap,
// the mirror reflection, the guard, the sort keys and the conversions between host positions and
// cell offsets.
#include "froude/backends/device/device_common.hpp"

namespace froude::device::FROUDE_DEVICE_NS {
namespace {

// |a + g|^2 of a fluid particle, for the force limit of the time step.
// A partitioned run's ghosts (ghost non-null) count for neither: their owners' values do.
struct ForceSquared {
  const float *ax, *ay, *az;
  float gx, gy, gz;
  const std::uint8_t* ghost;
  FROUDE_HD float operator()(Index i) const {
    if (ghost && ghost[i]) return 0.f;
    const float fx = ax[i] + gx, fy = ay[i] + gy, fz = az[i] + gz;
    return fx * fx + fy * fy + fz * fz;
  }
};
struct SpeedSquared {
  const float *vx, *vy, *vz;
  const std::uint8_t* ghost;
  FROUDE_HD float operator()(Index i) const {
    return ghost && ghost[i] ? 0.f : vx[i] * vx[i] + vy[i] * vy[i] + vz[i] * vz[i];
  }
};

// Periodic axes: one shift brings a particle back (it moves far less than a period per step).
// A wrapped particle takes the cell it lands in at once, so its offsets stay of cell size (a
// period's shift stored in a float offset would cost the precision the offsets are for).
struct WrapPeriodic {
  float *x, *y, *z;
  std::uint32_t* cell;
  Corners corners;
  bool periodic[3];
  double lo[3], hi[3];
  FROUDE_HD void operator()(Index i) const {
    double o[3];
    corners.of(cell[i], o);
    double p[3] = {o[0] + x[i], o[1] + y[i], o[2] + z[i]};
    bool moved = false;
    for (int a = 0; a < 3; ++a) {
      if (!periodic[a]) continue;
      const double shift = periodic_shift(p[a], lo[a], hi[a]);
      moved = moved || shift != 0.0;
      p[a] += shift;
    }
    if (!moved) return;
    const std::uint32_t c = corners.g.cell_of(p[0], p[1], p[2]);
    corners.of(c, o);
    cell[i] = c;
    x[i] = float(p[0] - o[0]); y[i] = float(p[1] - o[1]); z[i] = float(p[2] - o[2]);
  }
};

// A mirror face: fluid that crossed it comes back as its own image (Verlet's previous velocity too).
struct ReflectAtMirror {
  float* q;
  float *v, *v0;
  const std::uint32_t* cell;
  Corners corners;
  int axis;
  bool mlo, mhi;
  double lo, hi;
  FROUDE_HD void operator()(Index i) const {
    double o[3];
    corners.of(cell[i], o);
    double x = o[axis] + q[i];
    if (!reflect_at_mirror(x, lo, hi, mlo, mhi)) return;
    q[i] = float(x - o[axis]);
    v[i] = -v[i];
    if (v0) v0[i] = -v0[i];
  }
};

// The guard: a flag per fluid particle; returns 1 where it must stop the run.
struct FlagParticle {
  const float *x, *y, *z;
  const std::uint32_t* cell;
  Corners corners;
  const float *vx, *vy, *vz, *rho;
  std::uint8_t* flag;               // indexed from nb
  const std::uint8_t* zone_remove;  // indexed from nb: an open boundary removes it (null: none)
  const std::uint8_t* kind;         // a level's leaving particles go too
  Index nb;
  sph::ParticleGuard guard;
  const std::uint8_t* ghost; // a partitioned run's ghosts: flagged, never a reason to stop (null: none)
  FROUDE_HD int operator()(Index i) const {
    const bool copy = ghost && ghost[i];
    if (i < nb) return std::isfinite(rho[i]) || copy ? 0 : 1;
    if (dropped_at_sort(zone_remove, i - nb, kind[i])) {
      flag[i - nb] = open_boundary;
      return 0;
    }
    double o[3];
    corners.of(cell[i], o);
    const bool finite = sph::all_finite(x[i], y[i], z[i], vx[i], vy[i], vz[i], rho[i]);
    const std::uint8_t f = guard.flag(o[0] + x[i], o[1] + y[i], o[2] + z[i], rho[i], finite);
    flag[i - nb] = f;
    return guard.stops(f) && !copy ? 1 : 0;
  }
};

// The sort key of a fluid particle: the cell its position lies in now, or one past the last cell
// when flagged (so the sorted range ends with the particles to drop).
struct CellKey {
  Corners corners;
  const float *x, *y, *z;
  const std::uint32_t* cell;
  const std::uint8_t* flag; // null: none flagged
  Index nb;
  std::uint32_t past_end;
  FROUDE_HD std::uint32_t operator()(Index k) const {
    const Index i = nb + k;
    if (flag && flag[k] != keep) return past_end;
    double o[3];
    corners.of(cell[i], o);
    return corners.g.cell_of(o[0] + x[i], o[1] + y[i], o[2] + z[i]);
  }
};
// Dropped at the sort but not lost: an open boundary removed it, or another sub-domain took it.
struct IsNotLost {
  FROUDE_HD bool operator()(std::uint8_t f) const { return f == open_boundary || f == handed_off; }
};

struct WriteKey {
  CellKey key;
  std::uint32_t* out;
  FROUDE_HD void operator()(Index k) const { out[k] = key(k); }
};

// After the sort: offsets moved from the old cell's corner (cell[i], gathered with the particle)
// to the new cell's (key[k]), and the start-of-step offsets too when they were carried.
struct Rebase {
  Corners corners;
  float *x, *y, *z, *x0, *y0, *z0; // x0 null: not carried
  std::uint32_t* cell;
  const std::uint32_t* key;
  Index nb;
  FROUDE_HD void operator()(Index k) const {
    const Index i = nb + k;
    double a[3], b[3];
    corners.of(cell[i], a);
    corners.of(key[k], b);
    const double d[3] = {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
    x[i] = float(x[i] + d[0]); y[i] = float(y[i] + d[1]); z[i] = float(z[i] + d[2]);
    if (x0) { x0[i] = float(x0[i] + d[0]); y0[i] = float(y0[i] + d[1]); z0[i] = float(z0[i] + d[2]); }
    cell[i] = key[k];
  }
};

// Host positions (double) to cell and offset, and back. keep_cell: offsets from the cell the
// particle holds (its place in the neighbour structure), else from the cell it lies in, taken.
struct ToOffsets {
  Corners corners;
  const double *x, *y, *z;
  float *ox, *oy, *oz;
  std::uint32_t* cell;
  bool keep_cell;
  FROUDE_HD void operator()(Index i) const {
    const std::uint32_t c = keep_cell ? cell[i] : corners.g.cell_of(x[i], y[i], z[i]);
    double o[3];
    corners.of(c, o);
    cell[i] = c;
    ox[i] = float(x[i] - o[0]); oy[i] = float(y[i] - o[1]); oz[i] = float(z[i] - o[2]);
  }
};
struct ToPositions {
  Corners corners;
  const float *ox, *oy, *oz;
  const std::uint32_t* cell;
  double *x, *y, *z;
  FROUDE_HD void operator()(Index i) const {
    double o[3];
    corners.of(cell[i], o);
    x[i] = o[0] + ox[i]; y[i] = o[1] + oy[i]; z[i] = o[2] + oz[i];
  }
};


} // namespace
} // namespace froude::device::FROUDE_DEVICE_NS
