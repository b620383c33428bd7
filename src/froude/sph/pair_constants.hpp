#pragma once
// The constants every pair term reads, formed once per pass from the case's parameters: a plain
// struct that both the CPU loops and the device backend's functors take by value.
#include "froude/sph/eos.hpp"
#include "froude/sph/physics_params.hpp"

namespace froude::sph {

struct PairConstants {
  float r2max, eta2, h, c0, alpha, nu, wall_visc, dhc2, rho0, inv_b, inv_gamma, dp;
  float m_fluid, m_wall;
  float g[3];
  TaitEos eos;
  bool laminar;
  bool morris;           // laminar + extrapolated wall velocity (wall surface data present)
  bool normal_viscosity; // fluid-wall viscosity from the wall-normal relative velocity only
  DiffusionType diffusion;
  bool diffusion_with_walls;
};

inline PairConstants make_pair_constants(const PhysicsParams& prm) {
  PairConstants k{};
  const float h = float(prm.h);
  k.r2max = 4.f * h * h;
  k.eta2 = prm.eta2;
  k.h = h;
  k.c0 = prm.eos.c0;
  k.alpha = prm.alpha;
  k.nu = prm.nu;
  k.wall_visc = prm.wall_viscosity_factor;
  k.dhc2 = 2.f * prm.delta * h * prm.eos.c0;
  k.rho0 = prm.eos.rho0;
  k.inv_b = 1.f / prm.eos.b;
  k.inv_gamma = 1.f / prm.eos.gamma;
  k.m_fluid = prm.mass_fluid;
  k.m_wall = prm.mass_boundary;
  k.eos = prm.eos;
  for (int a = 0; a < 3; ++a) k.g[a] = prm.gravity[a];
  k.laminar = prm.viscosity == ViscosityType::laminar;
  k.morris = k.laminar && prm.morris_no_slip;
  k.normal_viscosity = prm.wall_viscosity_normal_only;
  k.dp = float(prm.dp);
  k.diffusion = prm.diffusion;
  k.diffusion_with_walls = prm.diffusion_with_walls;
  return k;
}

} // namespace froude::sph
