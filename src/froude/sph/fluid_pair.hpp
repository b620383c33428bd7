#pragma once
// One neighbour's whole contribution to one particle, composed from the pair terms
// (pair_terms.hpp): the scalar evaluator of the device backend, the same sums the CPU loops form
// lane by lane (backends/cpu/interactions_impl.hpp, written there in vector form with the options
// as template parameters). Positions are relative to the target's cell corner, in float.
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

// Which model a neighbour feeds: a fluid neighbour, a wall (the wall mass and viscosity factor,
// density diffusion only with diffusion_with_walls), with the Morris no-slip or the normal-only
// viscosity (see interactions_impl.hpp for the models' reasons).
enum class NeighbourModel { fluid, wall, wall_no_slip, wall_normal_only };

// Momentum, continuity and density diffusion of fluid particle t from neighbour b.
template <int Dim, class Kernel>
FROUDE_HD void add_fluid_pair(const PairConstants& k, const Kernel& kern, const PairParticle& t,
                              const PairParticle& b, NeighbourModel model, PairSums& s) {
  const float dx = t.x - b.x, dy = Dim == 3 ? t.y - b.y : 0.f, dz = t.z - b.z;
  const float r2 = dx * dx + dy * dy + dz * dz;
  if (!(r2 < k.r2max) || !(r2 > 1e-18f)) return;
  const bool from_wall = model != NeighbourModel::fluid;
  const float mb = from_wall ? k.m_wall : k.m_fluid;
  const float vfac = from_wall ? k.wall_visc : 1.f;
  const float fw = kern.grad_factor(std::sqrt(r2));
  const float dvx = t.vx - b.vx, dvy = Dim == 3 ? t.vy - b.vy : 0.f, dvz = t.vz - b.vz;
  const float vr = dvx * dx + dvy * dy + dvz * dz;
  const PairReciprocals inv = pair_reciprocals(r2, k.eta2, t.rho, b.rho);
  const float vdt = std::fabs(k.h * vr * inv.r2eta);
  s.visc = vdt > s.visc ? vdt : s.visc;
  float vr_visc = vr, dvx_v = dvx, dvy_v = dvy, dvz_v = dvz;
  if (model == NeighbourModel::wall_normal_only) {
    const float dvn = dvx * b.nx + dvy * b.ny + dvz * b.nz;
    vr_visc = dvn * (dx * b.nx + dy * b.ny + dz * b.nz);
    dvx_v = dvn * b.nx; dvy_v = dvn * b.ny; dvz_v = dvn * b.nz;
  }
  const float coef_p = pressure_coefficient(t.p, b.p, t.ir, b.ir, mb);
  if (k.laminar) {
    float beta = 1.f;
    if (model == NeighbourModel::wall_no_slip) {
      const float da = dx * b.nx + dy * b.ny + dz * b.nz - b.d;
      const float dmin = 0.05f * k.dp;
      const float ratio = b.d / (da > dmin ? da : dmin);
      beta = 1.f + (ratio < 4.f ? ratio : 4.f);
    }
    const float lc = vfac * beta * laminar_viscosity_coefficient(r2, inv.r2eta, inv.rho_sum, fw, k.nu, mb);
    s.ax += coef_p * fw * dx + lc * dvx_v;
    s.ay += coef_p * fw * dy + lc * dvy_v;
    s.az += coef_p * fw * dz + lc * dvz_v;
  } else {
    const float coef =
        coef_p + vfac * artificial_viscosity_coefficient(vr_visc, inv.r2eta, inv.rho_sum, k.h, k.alpha, k.c0, mb);
    s.ax += coef * fw * dx;
    s.ay += coef * fw * dy;
    s.az += coef * fw * dz;
  }
  const bool diffuse = k.diffusion != DiffusionType::none && (!from_wall || k.diffusion_with_walls);
  float ar = continuity_term(fw * vr, t.rho, b.ir, mb);
  if (diffuse) {
    const float gr = k.g[0] * dx + k.g[1] * dy + k.g[2] * dz;
    const float rho_h = k.diffusion == DiffusionType::fourtakas
                            ? hydrostatic_density_difference(gr, k.rho0, k.inv_b, k.inv_gamma) : 0.f;
    ar += density_diffusion_term(k.dhc2, t.rho, b.rho, b.ir, rho_h, fw, r2, inv.r2eta, mb);
  }
  s.ar += ar;
  s.pairs += 1;
}

// Continuity of a wall particle t (DBC) from fluid neighbour b.
template <int Dim, class Kernel>
FROUDE_HD void add_wall_pair(const PairConstants& k, const Kernel& kern, const PairParticle& t, const PairParticle& b,
                             PairSums& s) {
  const float dx = t.x - b.x, dy = Dim == 3 ? t.y - b.y : 0.f, dz = t.z - b.z;
  const float r2 = dx * dx + dy * dy + dz * dz;
  if (!(r2 < k.r2max) || !(r2 > 1e-18f)) return;
  const float fw = kern.grad_factor(std::sqrt(r2));
  const float vr = (t.vx - b.vx) * dx + (Dim == 3 ? (t.vy - b.vy) * dy : 0.f) + (t.vz - b.vz) * dz;
  const float vdt = std::fabs(k.h * vr / (r2 + k.eta2));
  s.visc = vdt > s.visc ? vdt : s.visc;
  s.ar += continuity_term(fw * vr, t.rho, b.ir, k.m_fluid);
  s.pairs += 1;
}

} // namespace froude::sph
