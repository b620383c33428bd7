#pragma once
// The device engine's functors for floating bodies and open boundaries' buffers (included by
// device_engine_impl.hpp, once per device system): body particles moved with their body's pose,
// their fluid loads per (cell, body), their speed, and the buffers held at their zone's values.
// The formulas are rigid_motion.hpp's, which the CPU backend calls too.
#include <thrust/count.h>
#include <thrust/functional.h>
#include <thrust/reduce.h>
#include <thrust/transform.h>

#include <algorithm>
#include <vector>

#include "froude/backends/device/device_common.hpp"
#include "froude/particles/rigid_motion.hpp"

namespace froude::device::FROUDE_DEVICE_NS {
namespace {

// Every body particle at its body's pose: the offset from the corner of the cell it was sorted
// into (the pair pass places it from that cell; sort_walls rebins it), and its velocity.
struct MoveBody {
  Corners corners;
  const RigidPose* pose;
  const std::uint16_t* body;
  const double *lx, *ly, *lz;
  const std::uint32_t* cell;
  float *x, *y, *z, *vx, *vy, *vz;
  bool two_d;
  FROUDE_HD void operator()(Index i) const {
    if (body[i] == 0) return;
    const double l[3] = {lx[i], ly[i], lz[i]};
    double p[3], o[3];
    float v[3];
    rigid_point(pose[body[i] - 1u], l, two_d, p, v);
    corners.of(cell[i], o);
    x[i] = float(p[0] - o[0]); y[i] = float(p[1] - o[1]); z[i] = float(p[2] - o[2]);
    vx[i] = v[0]; vy[i] = v[1]; vz[i] = v[2];
  }
};

// A body particle's sort key for its load sum: (cell, body).
struct BodyLoadKey {
  const std::uint16_t* body;
  const std::uint32_t* cell;
  std::uint32_t bodies;
  FROUDE_HD std::uint64_t operator()(Index i) const {
    return std::uint64_t(cell[i]) * bodies + std::uint64_t(body[i] - 1u);
  }
};
// A body particle this backend owns (a partitioned run's ghosts are their owners' to sum).
struct IsBodyParticle {
  const std::uint16_t* body;
  const std::uint8_t* ghost; // null: none
  FROUDE_HD bool operator()(Index i) const { return body[i] != 0 && !(ghost && ghost[i]); }
};

// Six sums: force, then moment.
struct Load6 {
  double v[6];
};
struct AddLoad6 {
  FROUDE_HD Load6 operator()(const Load6& a, const Load6& b) const {
    Load6 s;
    for (int k = 0; k < 6; ++k) s.v[k] = a.v[k] + b.v[k];
    return s;
  }
};
struct BodyParticleLoad {
  Corners corners;
  const BodyLoadFrame* frame;
  const std::uint8_t* ghost; // null: none
  const std::uint16_t* body;
  const double *lx, *ly, *lz;
  const float *x, *y, *z, *ax, *ay, *az;
  const std::uint32_t* cell;
  FROUDE_HD Load6 operator()(Index i) const {
    double o[3];
    corners.of(cell[i], o);
    const double l[3] = {lx[i], ly[i], lz[i]}, p[3] = {o[0] + x[i], o[1] + y[i], o[2] + z[i]};
    Load6 w{{0, 0, 0, 0, 0, 0}};
    add_particle_load(frame[body[i] - 1u], l, p, ax[i], ay[i], az[i], w.v, w.v + 3);
    return w;
  }
};

// The fluid loads on the body particles per (cell, body): the particles ordered by that key
// (stable: store order within it, as the CPU adds them), their loads reduced per key; only the
// sums come to the host. `view` holds the device arrays (its frame pointer is set here).
inline std::vector<BodyCellLoad> body_load_sums(BodyParticleLoad view, Index nb, std::uint32_t bodies,
                                                const std::vector<BodyLoadFrame>& frames) {
  const dvec<BodyLoadFrame> frame(frames.begin(), frames.end());
  view.frame = raw(frame);
  dvec<Index> idx(nb);
  const auto first = thrust::counting_iterator<Index>(0);
  idx.resize(Index(thrust::copy_if(thrust::device, first, first + long(nb), idx.begin(), IsBodyParticle{view.body, view.ghost}) -
                   idx.begin()));
  dvec<std::uint64_t> keys(idx.size()), unique(idx.size());
  thrust::transform(thrust::device, idx.begin(), idx.end(), keys.begin(), BodyLoadKey{view.body, view.cell, bodies});
  thrust::stable_sort_by_key(thrust::device, keys.begin(), keys.end(), idx.begin());
  dvec<Load6> loads(idx.size()), sums(idx.size());
  thrust::transform(thrust::device, idx.begin(), idx.end(), loads.begin(), view);
  const auto end = thrust::reduce_by_key(thrust::device, keys.begin(), keys.end(), loads.begin(), unique.begin(),
                                         sums.begin(), thrust::equal_to<std::uint64_t>(), AddLoad6{});
  const Index m = Index(end.first - unique.begin());
  std::vector<std::uint64_t> hk(m);
  std::vector<Load6> hs(m);
  thrust::copy(unique.begin(), unique.begin() + long(m), hk.begin());
  thrust::copy(sums.begin(), sums.begin() + long(m), hs.begin());
  std::vector<BodyCellLoad> out(m);
  for (Index j = 0; j < m; ++j) {
    out[j].cell = std::uint32_t(hk[j] / bodies);
    out[j].body = std::uint32_t(hk[j] % bodies);
    for (int a = 0; a < 3; ++a) { out[j].f[a] = hs[j].v[a]; out[j].m[a] = hs[j].v[3 + a]; }
  }
  return out;
}

struct BodySpeedSquared {
  const std::uint16_t* body;
  const float *vx, *vy, *vz;
  FROUDE_HD float operator()(Index i) const {
    return body[i] != 0 ? vx[i] * vx[i] + vy[i] * vy[i] + vz[i] * vz[i] : 0.f;
  }
};

// Open boundaries' buffer particles: no net acceleration, no density change.
struct HoldBuffer {
  const std::uint8_t* kind;
  float *ax, *ay, *az, *drho;
  float gx, gy, gz;
  FROUDE_HD void operator()(Index i) const {
    if (!is_buffer(kind[i])) return;
    ax[i] = -gx; ay[i] = -gy; az[i] = -gz; drho[i] = 0.f;
  }
};

} // namespace
} // namespace froude::device::FROUDE_DEVICE_NS
