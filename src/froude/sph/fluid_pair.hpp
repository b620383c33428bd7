#pragma once
// One neighbour's whole contribution to one particle, composed once from the pair terms
// (pair_terms.hpp): fluid_pair_terms is called by the CPU loops' SIMD lanes
// (backends/cpu/interactions_impl.hpp), by the device backend's evaluator add_fluid_pair and by
// the body loads (solver/body_loads.cpp). Its form is what GCC 12 still vectorises inside an
// `omp simd` lane loop: always inlined, plain floats and small structs taken by value, the result
// returned by value, the options as template parameters or 0/1 weights, no branch.
// Positions are relative to the target's cell corner, in float.
#include <cmath>

#include "froude/sph/pair_constants.hpp"
#include "froude/sph/pair_terms.hpp"

namespace froude::sph {

// A particle as a pair term sees it: position (relative to a cell corner), velocity, density,
// its reciprocal and pressure; walls also their normal and depth behind the surface.
struct PairParticle {
  float x, y, z, vx, vy, vz, rho, ir, p;
  float nx = 0.f, ny = 0.f, nz = 0.f, d = 0.f;
};

struct PairSums {
  float ax = 0.f, ay = 0.f, az = 0.f, ar = 0.f;
  float visc = 0.f;    // max |h v_ab . r_ab| / (r^2 + eta^2), seed eq. 10
  unsigned pairs = 0;  // neighbours within the support
};

// A pair's geometry: d = target - neighbour, r^2, the kernel's gradient factor (0 outside the
// support: the CPU's lanes evaluate every entry of a block and select).
struct PairGeometry {
  float dx, dy, dz, r2, fw;
};

// What neighbour b adds to fluid target t, as coefficients: the acceleration is
// cp fw d + cv fw d (artificial viscosity) or cp fw d + cv dv (laminar), composed by add_to; the
// pressure and viscous parts apart for the body loads.
struct FluidPairTerms {
  float cp;            // pressure coefficient
  float cv;            // viscous coefficient (with the wall factor and, no-slip, Morris' beta)
  float dvx, dvy, dvz; // the relative velocity the laminar term acts on
  float ar;            // density rate: continuity and density diffusion
  float vdt;           // |h v_ab . r_ab| / (r^2 + eta^2), seed eq. 10
};

// The one composition of the momentum and continuity terms of a fluid target from one neighbour,
// for every pair loop (the CPU's lanes, the device, the body loads). mb: the neighbour's mass;
// WallPair: a pair of a fluid and a wall particle (the walls' viscosity factor); NoSlip: Morris et al.'s beta from the wall's normal and depth (laminar only);
// NormalOnly: the viscous terms see only the wall-normal relative velocity. The density diffusion
// options enter as 0/1 weights, not branches (the CPU loop must stay branch-free).
template <int Dim, bool Laminar, bool WallPair, bool NoSlip, bool NormalOnly>
FROUDE_HD_INLINE FluidPairTerms fluid_pair_terms(const PairConstants& k, float mb, float w_diff, float w_hyd,
                                                 PairGeometry g, PairParticle t, PairParticle b) {
  static_assert(Laminar || !NoSlip, "the Morris no-slip belongs to the laminar viscosity");
  const float vfac = WallPair ? k.wall_visc : 1.f;
  FluidPairTerms f;
  const float dx = g.dx, dy = g.dy, dz = g.dz, r2 = g.r2, fw = g.fw;
  const float dvx = t.vx - b.vx, dvy = Dim == 3 ? t.vy - b.vy : 0.f, dvz = t.vz - b.vz;
  const float vr = dvx * dx + dvy * dy + dvz * dz;
  const PairReciprocals inv = pair_reciprocals(r2, k.eta2, t.rho, b.rho);
  f.vdt = std::fabs(k.h * vr * inv.r2eta);
  float vr_visc = vr;
  f.dvx = dvx; f.dvy = dvy; f.dvz = dvz;
  if constexpr (NormalOnly) {
    const float dvn = dvx * b.nx + dvy * b.ny + dvz * b.nz;
    vr_visc = dvn * (dx * b.nx + dy * b.ny + dz * b.nz);
    f.dvx = dvn * b.nx; f.dvy = dvn * b.ny; f.dvz = dvn * b.nz;
  }
  f.cp = pressure_coefficient(t.p, b.p, t.ir, b.ir, mb);
  if constexpr (Laminar) {
    float beta = 1.f;
    if constexpr (NoSlip) {
      const float da = dx * b.nx + dy * b.ny + dz * b.nz - b.d;
      const float dmin = 0.05f * k.dp; // d_a floor: a particle at (or behind) the surface gets beta = 1.5
      const float ratio = b.d / (da > dmin ? da : dmin);
      beta = 1.f + (ratio < 4.f ? ratio : 4.f);
    }
    f.cv = vfac * beta * laminar_viscosity_coefficient(r2, inv.r2eta, inv.rho_sum, fw, k.nu, mb);
  } else {
    f.cv = vfac * artificial_viscosity_coefficient(vr_visc, inv.r2eta, inv.rho_sum, k.h, k.alpha, k.c0, mb);
  }
  const float gr = k.g[0] * dx + k.g[1] * dy + k.g[2] * dz;
  const float rho_h = w_hyd * hydrostatic_density_difference(gr, k.rho0, k.inv_b, k.inv_gamma);
  f.ar = continuity_term(fw * vr, t.rho, b.ir, mb) +
         w_diff * density_diffusion_term(k.dhc2, t.rho, b.rho, b.ir, rho_h, fw, r2, inv.r2eta, mb);
  return f;
}

// The acceleration of FluidPairTerms f, as the step sums it.
template <bool Laminar>
FROUDE_HD_INLINE void fluid_pair_acceleration(const FluidPairTerms& f, const PairGeometry& g, float& ax, float& ay,
                                              float& az) {
  if constexpr (Laminar) {
    ax = f.cp * g.fw * g.dx + f.cv * f.dvx;
    ay = f.cp * g.fw * g.dy + f.cv * f.dvy;
    az = f.cp * g.fw * g.dz + f.cv * f.dvz;
  } else {
    const float coef = f.cp + f.cv;
    ax = coef * g.fw * g.dx;
    ay = coef * g.fw * g.dy;
    az = coef * g.fw * g.dz;
  }
}

// Which model a neighbour feeds: a fluid neighbour, a wall (the wall mass and viscosity factor,
// density diffusion only with diffusion_with_walls), with the Morris no-slip or the normal-only
// viscosity (see interactions_impl.hpp for the models' reasons).
enum class NeighbourModel { fluid, wall, wall_no_slip, wall_normal_only };

// Momentum, continuity and density diffusion of fluid particle t from neighbour b under model M
// (the device backend's evaluator: one neighbour at a time, nothing summed outside the support;
// the model's template arguments as the CPU loops choose them, the no-slip only with the laminar
// viscosity).
template <int Dim, NeighbourModel M, class Kernel>
FROUDE_HD void add_fluid_pair(const PairConstants& k, const Kernel& kern, const PairParticle& t,
                              const PairParticle& b, PairSums& s) {
  const float dx = t.x - b.x, dy = Dim == 3 ? t.y - b.y : 0.f, dz = t.z - b.z;
  const float r2 = dx * dx + dy * dy + dz * dz;
  if (!(r2 < k.r2max) || !(r2 > 1e-18f)) return;
  const PairGeometry g{dx, dy, dz, r2, kern.grad_factor(std::sqrt(r2))};
  constexpr bool from_wall = M != NeighbourModel::fluid;
  constexpr bool no_slip = M == NeighbourModel::wall_no_slip, normal_only = M == NeighbourModel::wall_normal_only;
  const float mb = from_wall ? k.m_wall : k.m_fluid;
  const float w_diff = k.diffusion != DiffusionType::none && (!from_wall || k.diffusion_with_walls) ? 1.f : 0.f;
  const float w_hyd = k.diffusion == DiffusionType::fourtakas ? 1.f : 0.f;
  float ax, ay, az;
  FluidPairTerms f;
  if (k.laminar) {
    f = fluid_pair_terms<Dim, true, from_wall, no_slip, normal_only>(k, mb, w_diff, w_hyd, g, t, b);
    fluid_pair_acceleration<true>(f, g, ax, ay, az);
  } else {
    f = fluid_pair_terms<Dim, false, from_wall, false, normal_only>(k, mb, w_diff, w_hyd, g, t, b);
    fluid_pair_acceleration<false>(f, g, ax, ay, az);
  }
  s.visc = f.vdt > s.visc ? f.vdt : s.visc;
  s.ax += ax;
  s.ay += ay;
  s.az += az;
  s.ar += f.ar;
  s.pairs += 1;
}

// What fluid neighbour b adds to a wall particle t under DBC: its continuity, and the viscous dt
// term of the pair (the CPU's lanes and the device call it).
struct WallPairTerms {
  float ar, vdt;
};
template <int Dim>
FROUDE_HD_INLINE WallPairTerms wall_pair_terms(const PairConstants& k, PairGeometry g, PairParticle t, PairParticle b) {
  const float vr = (t.vx - b.vx) * g.dx + (Dim == 3 ? (t.vy - b.vy) * g.dy : 0.f) + (t.vz - b.vz) * g.dz;
  return {continuity_term(g.fw * vr, t.rho, b.ir, k.m_fluid), std::fabs(k.h * vr / (g.r2 + k.eta2))};
}

// Continuity of a wall particle t (DBC) from fluid neighbour b.
template <int Dim, class Kernel>
FROUDE_HD void add_wall_pair(const PairConstants& k, const Kernel& kern, const PairParticle& t, const PairParticle& b,
                             PairSums& s) {
  const float dx = t.x - b.x, dy = Dim == 3 ? t.y - b.y : 0.f, dz = t.z - b.z;
  const float r2 = dx * dx + dy * dy + dz * dz;
  if (!(r2 < k.r2max) || !(r2 > 1e-18f)) return;
  const WallPairTerms w = wall_pair_terms<Dim>(k, {dx, dy, dz, r2, kern.grad_factor(std::sqrt(r2))}, t, b);
  s.visc = w.vdt > s.visc ? w.vdt : s.visc;
  s.ar += w.ar;
  s.pairs += 1;
}

} // namespace froude::sph
