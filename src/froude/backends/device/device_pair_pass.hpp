#pragma once
// The device engine's pair pass (included by device_engine_impl.hpp, once per device system).
#include "froude/backends/device/device_common.hpp"

namespace froude::device::FROUDE_DEVICE_NS {
namespace {

// Read-only view of the particle arrays a pass needs.
struct Particles {
  const float *x, *y, *z; // offsets from the corner of `cell`
  const float *vx, *vy, *vz, *rho;
  const float *nx, *ny, *nz, *d; // wall surfaces (null without)
  const std::uint32_t* cell;      // per particle: the cell it was sorted into
  const float *wvx, *wvy, *wvz;   // mDBC: the walls' velocities in the pair terms (null: their own)
  const std::uint16_t* body;      // per wall: body index + 1, 0 for a fixed wall (null: no bodies)
  const std::uint8_t* kind;       // per particle: its kind (held buffers take no sums)
  // The walls' velocity as the pair terms see it.
  FROUDE_HD float wall_u(const float* own, const float* mdbc, Index b) const { return mdbc ? mdbc[b] : own[b]; }
};

// The pair pass: every particle gathers over the 3 x 3 (x 3) cells around the cell it was sorted
// into, neighbours seen through the CellImage of their row (periodic shift, mirror reflection),
// positions relative to the target's cell corner in float, as the CPU blocks hold them.
template <int Dim, class Kernel>
struct PairPass {
  sph::PairConstants k;
  Kernel kern;
  CellGrid g;
  Index nb;
  Particles p;
  const std::uint32_t* fluid_begin; // ranges offset from nb
  const std::uint32_t* wall_begin;  // ranges offset from 0
  sph::NeighbourModel wall_model;
  bool wall_continuity; // DBC: a wall's density from the fluid's continuity (mDBC sets it from its ghost)
  float margin; // how far a particle may have left its cell since the sort (the skin)
  float *ax, *ay, *az, *drho, *visc;
  std::uint32_t* pairs;
  // Per cell column along x, 1 where the cells hold only a partitioned run's ghosts: their sums
  // are their owners' work (null: none).
  const std::uint8_t* skip_column;

  // A neighbour's position relative to the target's cell corner: `base` (per neighbour cell: the
  // image of that cell's corner, less the target's corner) plus its own offset, reflected where
  // the image is mirrored. False: the image is the particle itself (on a mirror plane).
  FROUDE_HD bool place(Index b, const CellImage& im, const float base[3], const double cb[3], sph::PairParticle& q) const {
    q.x = base[0] + im.sign[0] * p.x[b];
    q.y = Dim == 3 ? base[1] + im.sign[1] * p.y[b] : 0.f;
    q.z = base[2] + im.sign[2] * p.z[b];
    return !im.mirrored || !im.is_itself(cb[0] + p.x[b], Dim == 3 ? cb[1] + p.y[b] : 0.0, cb[2] + p.z[b]);
  }
  FROUDE_HD static bool within(const sph::PairParticle& t, const sph::PairParticle& q, float r2max) {
    const float dx = t.x - q.x, dy = Dim == 3 ? t.y - q.y : 0.f, dz = t.z - q.z;
    const float r2 = dx * dx + dy * dy + dz * dz;
    return r2 < r2max && r2 > 1e-18f;
  }
  FROUDE_HD void complete(Index b, const CellImage& im, sph::PairParticle& q) const {
    const bool wall = b < nb;
    q.vx = im.sign[0] * (wall ? p.wall_u(p.vx, p.wvx, b) : p.vx[b]);
    q.vy = Dim == 3 ? im.sign[1] * (wall ? p.wall_u(p.vy, p.wvy, b) : p.vy[b]) : 0.f;
    q.vz = im.sign[2] * (wall ? p.wall_u(p.vz, p.wvz, b) : p.vz[b]);
    q.rho = p.rho[b];
    q.ir = 1.f / q.rho;
    q.p = k.eos.pressure(q.rho);
    if (p.nx && b < nb) {
      q.nx = im.sign[0] * p.nx[b];
      q.ny = Dim == 3 ? im.sign[1] * p.ny[b] : 0.f;
      q.nz = im.sign[2] * p.nz[b];
      q.d = p.d[b];
    }
  }

  // The image of neighbour cell `cell` seen from the target's corner `o`, and the cell's corner.
  FROUDE_HD void cell_base(const int cell[3], const CellImage& im, const double o[3], float base[3], double cb[3]) const {
    Corners{g}.of_cell(cell, cb);
    for (int ax3 = 0; ax3 < 3; ++ax3) base[ax3] = float(double(im.sign[ax3]) * cb[ax3] + im.shift[ax3] - o[ax3]);
  }

  // Whether any particle of a neighbour cell can lie within the support of the target: the
  // distance from the target to the cell's image box, widened by the margin. In 3-D this skips
  // about half the corner cells and a quarter of the edge cells (29 % of the candidates).
  FROUDE_HD bool in_reach(const sph::PairParticle& t, const float base[3], const CellImage& im) const {
    const float tp[3] = {t.x, t.y, t.z};
    float d2 = 0.f;
    for (int ax3 = 0; ax3 < 3; ++ax3) {
      if (Dim == 2 && ax3 == 1) continue;
      const float far = base[ax3] + im.sign[ax3] * float(g.cell[ax3]);
      const float lo = (base[ax3] < far ? base[ax3] : far) - margin;
      const float hi = (base[ax3] < far ? far : base[ax3]) + margin;
      const float d = tp[ax3] < lo ? lo - tp[ax3] : (tp[ax3] > hi ? tp[ax3] - hi : 0.f);
      d2 += d * d;
    }
    return d2 < k.r2max;
  }

  // Calls add(q) for every particle of the range set (`begin`, offset `base`) within the support
  // of target t (in the cell ic with corner o), as the target's cell sees it; with `kind`, only
  // the particles of kind fluid (not open boundaries' buffers).
  template <class Add>
  FROUDE_HD void for_each_pair(const int ic[3], const double o[3], const sph::PairParticle& t,
                               const std::uint32_t* begin, Index base, Add&& add,
                               const std::uint8_t* kind = nullptr) const {
    for_each_neighbour_cell(g, ic[0], ic[1], ic[2], begin, base,
                            [&](Index b0, Index b1, const CellImage& im, const int cell[3]) {
      float corner[3];
      double cb[3];
      cell_base(cell, im, o, corner, cb);
      if (!in_reach(t, corner, im)) return;
      for (Index b = b0; b < b1; ++b) {
        if (kind && kind[b] != std::uint8_t(ParticleKind::fluid)) continue;
        sph::PairParticle q;
        if (!place(b, im, corner, cb, q) || !within(t, q, k.r2max)) continue;
        complete(b, im, q);
        add(q);
      }
    });
  }

  // Calls add(q) for every fluid-range particle (with `kind`, of kind fluid only) within the support
  // of point pt (inside the domain), images included: q and t, the point, relative to the corner of
  // pt's cell.
  template <class Add>
  FROUDE_HD void for_each_fluid_near(const double pt[3], sph::PairParticle& t, const std::uint8_t* kind,
                                     Add&& add) const {
    const std::uint32_t c = g.cell_of(pt[0], pt[1], pt[2]);
    const int rest = int(c / std::uint32_t(g.n[0]));
    const int ic[3] = {int(c % std::uint32_t(g.n[0])), rest % g.n[1], rest / g.n[1]};
    double o[3];
    Corners{g}.of_cell(ic, o);
    t.x = float(pt[0] - o[0]);
    t.y = Dim == 3 ? float(pt[1] - o[1]) : 0.f;
    t.z = float(pt[2] - o[2]);
    for_each_pair(ic, o, t, fluid_begin, nb, add, kind);
  }

  template <sph::NeighbourModel M>
  FROUDE_HD void walls(const int ic[3], const double o[3], const sph::PairParticle& t, sph::PairSums& s) const {
    for_each_pair(ic, o, t, wall_begin, 0, [&](const sph::PairParticle& q) { sph::add_fluid_pair<Dim, M>(k, kern, t, q, s); });
  }

  FROUDE_HD void operator()(Index a) const {
    const std::uint32_t c = p.cell[a];
    // A partitioned run's ghost columns are their owners' work; buffers (open boundaries',
    // refinement levels') are held at given values, their sums would be thrown away.
    if ((skip_column && skip_column[c % std::uint32_t(g.n[0])]) || (a >= nb && is_buffer(p.kind[a]))) {
      ax[a] = ay[a] = az[a] = drho[a] = visc[a] = 0.f;
      pairs[a] = 0;
      return;
    }
    const int rest = int(c / std::uint32_t(g.n[0]));
    const int ic[3] = {int(c % std::uint32_t(g.n[0])), rest % g.n[1], rest / g.n[1]};
    double o[3];
    Corners{g}.of_cell(ic, o);
    sph::PairParticle t;
    t.x = p.x[a];
    t.y = Dim == 3 ? p.y[a] : 0.f;
    t.z = p.z[a];
    const bool fluid_target = a >= nb;
    t.vx = fluid_target ? p.vx[a] : p.wall_u(p.vx, p.wvx, a);
    t.vy = Dim == 3 ? (fluid_target ? p.vy[a] : p.wall_u(p.vy, p.wvy, a)) : 0.f;
    t.vz = fluid_target ? p.vz[a] : p.wall_u(p.vz, p.wvz, a);
    t.rho = p.rho[a];
    t.ir = 1.f / t.rho;
    t.p = k.eos.pressure(t.rho);
    sph::PairSums s, pull;
    // A floating body's particle: the fluid's pressure and viscous pull on it, the mirror of what
    // it exerts on the fluid (seed eq. 11).
    const bool body_target = !fluid_target && p.body && p.body[a] != 0;
    // Fluid neighbours: the full momentum and continuity for a fluid target, DBC continuity for
    // a wall target.
    if (fluid_target || wall_continuity || body_target)
      for_each_pair(ic, o, t, fluid_begin, nb, [&](const sph::PairParticle& q) {
        if (fluid_target) {
          sph::add_fluid_pair<Dim, sph::NeighbourModel::fluid>(k, kern, t, q, s);
          return;
        }
        if (wall_continuity) sph::add_wall_pair<Dim>(k, kern, t, q, s);
        if (body_target) sph::add_fluid_pair<Dim, sph::NeighbourModel::fluid>(k, kern, t, q, pull);
      });
    // Wall neighbours under the pass's wall model, chosen once per target rather than per pair.
    if (fluid_target && nb > 0) {
      using sph::NeighbourModel;
      switch (wall_model) {
        case NeighbourModel::wall_normal_only: walls<NeighbourModel::wall_normal_only>(ic, o, t, s); break;
        case NeighbourModel::wall_no_slip: walls<NeighbourModel::wall_no_slip>(ic, o, t, s); break;
        default: walls<NeighbourModel::wall>(ic, o, t, s); break;
      }
    }
    ax[a] = fluid_target ? s.ax : body_target ? pull.ax : 0.f;
    ay[a] = fluid_target ? s.ay : body_target ? pull.ay : 0.f;
    az[a] = fluid_target ? s.az : body_target ? pull.az : 0.f;
    drho[a] = s.ar;
    visc[a] = s.visc;
    pairs[a] = s.pairs;
  }
};


} // namespace
} // namespace froude::device::FROUDE_DEVICE_NS
