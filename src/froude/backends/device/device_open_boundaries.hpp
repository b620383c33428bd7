#pragma once
// The device engine's open boundaries (included by device_engine_impl.hpp, once per device
// system): the fluid fraction at points (the zones' measured levels) and every buffer particle's
// velocity and density from its zone, the fluid at its ghost node gathered with the pair pass's
// neighbour walk (periodic seams and mirror images as there) and set by sph::buffer_state, the
// lines the host's OpenBoundaries::assign_buffers runs.
#include "froude/backends/device/device_pair_pass.hpp"
#include "froude/sph/buffer_zone.hpp"

namespace froude::device::FROUDE_DEVICE_NS {
namespace {

// The fluid fraction sum W V at each point (x, y, z triplets), as sample_point sums it.
template <int Dim, class Kernel>
struct FluidFractionAt {
  PairPass<Dim, Kernel> walk;
  const std::uint8_t* kind;
  const double* points;
  double* out;
  FROUDE_HD void operator()(Index k) const {
    sph::PairParticle t;
    double f = 0;
    walk.for_each_fluid_near(points + 3 * k, t, kind, [&](const sph::PairParticle& q) {
      const float rx = q.x - t.x, ry = Dim == 3 ? q.y - t.y : 0.f, rz = q.z - t.z;
      f += double(walk.kern.w(std::sqrt(rx * rx + ry * ry + rz * rz))) * double(walk.k.m_fluid) / double(q.rho);
    });
    out[k] = f;
  }
};

// Every buffer particle this backend owns (zones by kind - 2).
template <int Dim, class Kernel>
struct AssignBuffer {
  PairPass<Dim, Kernel> walk;
  const sph::BufferZone* zones;
  int zone_count;
  const double* table; // the profiles' (z, speed) pairs
  sph::BufferConstants c;
  const std::uint8_t* kind;
  const std::uint8_t* ghost; // null: none
  float *vx, *vy, *vz, *rho;

  FROUDE_HD sph::CorrectedSample sample_at(const double pt[3], double det_threshold) const {
    sph::CorrectedSums sums(Dim);
    sph::PairParticle t;
    const double mass = walk.k.m_fluid;
    walk.for_each_fluid_near(pt, t, kind, [&](const sph::PairParticle& q) {
      const double r[3] = {double(q.x - t.x), Dim == 3 ? double(q.y - t.y) : 0.0, double(q.z - t.z)};
      const double dist = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
      const double vol = mass / double(q.rho);
      const double w = double(walk.kern.w(float(dist))) * vol;
      const double fgrad = dist > 0 ? double(walk.kern.grad_factor(float(dist))) * vol : 0.0;
      const double f[sph::kSampleFields] = {q.vx, Dim == 3 ? double(q.vy) : 0.0, q.vz, q.rho};
      sums.add(r, w, fgrad, f);
    });
    return sums.solve(det_threshold);
  }

  FROUDE_HD void operator()(Index i) const {
    if (!is_buffer(kind[i]) || (ghost && ghost[i])) return; // a ghost's values come from its owner
    if (kind[i] - 2 >= zone_count) return;                   // a refinement level's: set by its coupling
    const Particles& p = walk.p;
    const sph::BufferZone& z = zones[kind[i] - 2];
    double o[3];
    Corners{walk.g}.of(p.cell[i], o);
    const double pos[3] = {o[0] + p.x[i], Dim == 3 ? o[1] + p.y[i] : 0.0, o[2] + p.z[i]};
    const double d = sph::signed_distance(z, pos);
    sph::CorrectedSample g;
    double gn[3] = {pos[0], pos[1], pos[2]};
    if (sph::needs_ghost(z, d)) {
      sph::ghost_node(z, pos, d, gn);
      g = sample_at(gn, z.det_threshold);
    }
    sph::buffer_state(z, c, table, pos, d, g, gn, vx[i], vy[i], vz[i], rho[i]);
  }
};

// Every fluid-range particle this backend owns after the particles moved (sph::zone_step): its
// kind converted or released, removals flagged, and its step (action | zone << 3) kept for the
// particles the releases create.
struct ZoneUpdate {
  Corners corners;
  const sph::BufferZone* zones;
  int nzones;
  double level_tolerance;
  const float *x, *y, *z;
  const std::uint32_t* cell;
  std::uint8_t* kind;
  const std::uint8_t* ghost; // null: none
  std::uint8_t* remove;      // indexed from nb
  std::uint16_t* step;       // indexed from nb
  Index nb;
  FROUDE_HD void operator()(Index i) const {
    const Index k = i - nb;
    step[k] = 0;
    remove[k] = 0;
    if (ghost && ghost[i]) return; // its owner converts, creates and removes
    double o[3];
    corners.of(cell[i], o);
    const double p[3] = {o[0] + x[i], o[1] + y[i], o[2] + z[i]};
    const sph::ZoneStep st = sph::zone_step(zones, nzones, kind[i], p, level_tolerance);
    if (st.action == sph::zone_removes) remove[k] = 1;
    else if (st.action == sph::zone_converts) kind[i] = std::uint8_t(2 + st.zone);
    else if (st.action != sph::zone_keeps) kind[i] = std::uint8_t(ParticleKind::fluid);
    step[k] = std::uint16_t(st.action | (st.zone >= 0 ? st.zone << 3 : 0));
  }
};
struct StepIs {
  std::uint8_t action;
  FROUDE_HD bool operator()(std::uint16_t s) const { return (s & 7u) == action; }
};
struct StepIsRelease {
  FROUDE_HD bool operator()(std::uint16_t s) const {
    return (s & 7u) == sph::zone_releases || (s & 7u) == sph::zone_releases_and_creates;
  }
};

// A created particle's key: its parent's sorted cell (from the cell ranges, as the host's update
// reads it) and id.
struct CreationKey {
  const std::uint32_t* id;
  Index nb;
  FROUDE_HD std::uint64_t operator()(thrust::tuple<Index, std::uint32_t> parent_and_cell) const {
    const Index k = thrust::get<0>(parent_and_cell);
    return std::uint64_t(thrust::get<1>(parent_and_cell) - 1u) << 32 | id[nb + k];
  }
};

// The particle a release creates, in slot first + j: its parent's velocity and density, a buffer
// thickness behind it, the parent's zone's kind, id next_id + its index in key order.
struct CreateParticle {
  Corners corners;
  const sph::BufferZone* zones;
  const Index* parent;          // per created particle, from nb
  const std::uint16_t* step;    // indexed from nb
  const std::uint64_t* index;   // per created particle
  std::uint64_t next_id;
  Index nb, first;
  float *x, *y, *z, *vx, *vy, *vz, *rho;
  std::uint32_t *id, *cell;
  std::uint8_t* kind;
  FROUDE_HD void operator()(Index j) const {
    const Index i = nb + parent[j], s = first + j;
    const int zone = int(step[parent[j]] >> 3);
    double o[3];
    corners.of(cell[i], o);
    const double p[3] = {o[0] + x[i], o[1] + y[i], o[2] + z[i]};
    double q[3];
    sph::created_position(zones[zone], p, q);
    const std::uint32_t c = corners.g.cell_of(q[0], q[1], q[2]);
    corners.of(c, o);
    cell[s] = c;
    x[s] = float(q[0] - o[0]); y[s] = float(q[1] - o[1]); z[s] = float(q[2] - o[2]);
    vx[s] = vx[i]; vy[s] = vy[i]; vz[s] = vz[i]; rho[s] = rho[i];
    id[s] = std::uint32_t(next_id + index[j]);
    kind[s] = std::uint8_t(2 + zone);
  }
};

} // namespace
} // namespace froude::device::FROUDE_DEVICE_NS
