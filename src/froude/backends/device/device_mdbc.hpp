#pragma once
// The device engine's mDBC (included by device_engine_impl.hpp, once per device system): every
// boundary particle's ghost node, the fluid's kernel moments there gathered over the cells around
// it (the pair pass's neighbour walk: periodic seams and mirror images as there), and the
// particle's density and pair-term velocity from them by sph::mdbc_from_ghost, the function the
// CPU's correction (boundaries/mdbc.cpp) calls. Dry particles take the fluid's velocity around
// themselves, from the same moments summed at the particle.
#include "froude/backends/device/device_pair_pass.hpp"
#include "froude/sph/mdbc_terms.hpp"

namespace froude::device::FROUDE_DEVICE_NS {
namespace {

template <int Dim, class Kernel>
struct MdbcFromGhost {
  PairPass<Dim, Kernel> walk; // its neighbour walk over the fluid's cells and its particle view
  sph::MdbcSettings set;
  const float *nx, *ny, *nz, *d;          // the walls' interface vectors (body axes for body particles)
  const std::uint16_t* body;              // null: no bodies
  const std::uint8_t* ghost;              // a partitioned run's wall ghosts: their owners set them (null: none)
  const MdbcBodyFrame* frames;
  bool dry_moves;                         // mdbc_dry_moves_with_fluid and a slip other than own
  float *rho, *wvx, *wvy, *wvz;           // out: per wall
  std::uint8_t* outcome;                  // out: sph::MdbcOutcome per wall

  // The fluid's kernel moments at point pt (inside the domain), r = x_j - pt (sph/kernel_moments.hpp).
  FROUDE_HD sph::KernelMoments moments_at(const double pt[3]) const {
    sph::PairParticle t;
    sph::KernelMoments m;
    const float mass = walk.k.m_fluid, rho0 = set.eos.rho0;
    walk.for_each_fluid_near(pt, t, nullptr, [&](const sph::PairParticle& q) {
      const float rx = q.x - t.x, ry = Dim == 3 ? q.y - t.y : 0.f, rz = q.z - t.z;
      const float dist = std::sqrt(rx * rx + ry * ry + rz * rz), vol = mass * q.ir;
      const float w = walk.kern.w(dist) * vol, f = walk.kern.grad_factor(dist) * vol, dr = q.rho - rho0;
      const float r[3] = {rx, ry, rz}, v[3] = {q.vx, q.vy, q.vz};
      m.w += w;
      m.rho_w += dr * w;
      for (int a = 0; a < 3; ++a) {
        m.wr[a] += r[a] * w;
        m.fr[a] += r[a] * f;
        m.rho_fr[a] += dr * f * r[a];
        m.v_w[a] += v[a] * w;
      }
      m.frr[0] += f * rx * rx; m.frr[1] += f * rx * ry; m.frr[2] += f * rx * rz;
      m.frr[3] += f * ry * ry; m.frr[4] += f * ry * rz; m.frr[5] += f * rz * rz;
      ++m.count;
    });
    return m;
  }

  // Outcome of a wall another sub-domain owns: untouched and uncounted here (its owner sets it).
  static constexpr std::uint8_t not_here = 0xff;

  FROUDE_HD void operator()(Index i) const {
    if (ghost && ghost[i]) {
      outcome[i] = not_here;
      return;
    }
    const Particles& p = walk.p;
    double o[3];
    Corners{walk.g}.of(p.cell[i], o);
    const double rb[3] = {o[0] + p.x[i], Dim == 3 ? o[1] + p.y[i] : 0.0, o[2] + p.z[i]};
    // The vector to the interface, rotated with the particle's body.
    const float sl[3] = {nx[i] * d[i], ny[i] * d[i], nz[i] * d[i]};
    float sv[3] = {sl[0], sl[1], sl[2]};
    double acc[3] = {0, 0, 0};
    const int b = body ? int(body[i]) - 1 : -1;
    if (b >= 0) {
      const MdbcBodyFrame& f = frames[b];
      for (int a = 0; a < 3; ++a) sv[a] = float(f.R[a][0] * sl[0] + f.R[a][1] * sl[1] + f.R[a][2] * sl[2]);
      f.point_acceleration(rb, acc);
    }
    if (Dim != 3) sv[1] = 0.f;
    const float vw[3] = {p.vx[i], Dim == 3 ? p.vy[i] : 0.f, p.vz[i]};
    float vb[3];
    sph::MdbcOutcome out;
    // A particle with no interface (deep inside a solid) has no ghost: dry.
    if (!(sv[0] * sv[0] + sv[1] * sv[1] + sv[2] * sv[2] > 0.f)) {
      out = sph::mdbc_from_ghost(set, nullptr, sv, 0, vw, acc, rho[i], vb);
    } else {
      double gp[3];
      sph::mdbc_ghost(rb, sv, gp);
      const std::uint8_t flip = point_into_domain(walk.g, gp);
      const sph::KernelMoments m = moments_at(gp);
      out = sph::mdbc_from_ghost(set, &m, sv, flip, vw, acc, rho[i], vb);
    }
    if (out == sph::mdbc_dry && dry_moves) { // the fluid's velocity around the particle itself
      const sph::KernelMoments m = moments_at(rb);
      if (m.w > 0.f) {
        vb[0] = m.v_w[0] / m.w; vb[1] = Dim == 3 ? m.v_w[1] / m.w : 0.f; vb[2] = m.v_w[2] / m.w;
        out = sph::mdbc_dry_in_fluid;
      }
    }
    wvx[i] = vb[0]; wvy[i] = vb[1]; wvz[i] = vb[2];
    outcome[i] = out;
  }
};

struct OutcomeIs {
  std::uint8_t v;
  FROUDE_HD bool operator()(std::uint8_t o) const { return o == v; }
};

} // namespace
} // namespace froude::device::FROUDE_DEVICE_NS
