#pragma once
// The towing tank's shape for the device check (bench/device_check.cpp): the stages a tow runs on
// the device, without the parts this program cannot build (the multibody library, the mesh
// geometry, mDBC and open boundaries live above the engine). A Fridsma-sized tank (hull 1.143 x
// 0.2286 m, 0.06 m draft, 4.5 m/s) as the tow builds it: the half tank behind mirror planes at the
// centre plane and the side wall, a floor moving with the current, 3 floor layers, the hull's
// particles in 4 layers inside its surface, held at its attitude (the tow's hold), h/dp = 2, DBC,
// Fourtakas; the current runs through a periodic x (the inlet and outlet's stages need the host's
// zone set-up, above the engine).
// Each step: both pair passes, the body loads summed per (cell, body) and the body particles moved
// (the tow's per-step body stages), the walls re-sorted; with `host_copy`, also two host copies
// and hand-backs a step, as a partitioned run's halos cost them (the open boundaries ran through
// the host copy this way until they became device stages).
#include <cmath>
#include <vector>

#include "froude/backends/backend.hpp"
#include "froude/neighbours/cell_grid.hpp"
#include "froude/particles/particle_store.hpp"
#include "froude/particles/rigid_motion.hpp"
#include "froude/sph/time_step.hpp"

namespace froude::check {

struct TowShape {
  PhysicsParams prm;
  CellGrid grid;
  ParticleStore store;
  RigidPose hull;           // held
  BodyLoadFrame frame;
};

// The tank at about `target_particles` particles.
inline TowShape make_tow(double target_particles) {
  const double Lh = 1.143, B = 0.2286, T = 0.06, V = 4.5;
  const double Lt = 2.5 * Lh, Wh = 2.5 * B, d = 3 * T, air = 0.3 * Lh, x0 = 0.5 * Lh;
  const int floor_layers = 3, hull_layers = 4;
  // Fluid, floor and hull shell (its wetted part and the part above, 4 layers) against dp.
  const double shell = 2 * Lh * (0.5 * B) + 2 * (T + 0.05) * (Lh + 0.5 * B);
  auto count = [&](double s) {
    return Lt * Wh * d / (s * s * s) + (floor_layers * Lt * Wh + hull_layers * shell) / (s * s);
  };
  double dlo = 1e-4, dhi = 0.2;
  for (int it = 0; it < 60; ++it) {
    const double mid = std::sqrt(dlo * dhi);
    (count(mid) > target_particles ? dlo : dhi) = mid;
  }
  const double dp = dhi;
  TowShape c;
  PhysicsParams& p = c.prm;
  p.dim = 3;
  p.dp = dp;
  p.h = 2.0 * dp;
  p.eos = sph::TaitEos::make(1000.0, 10.0 * std::max(V, std::sqrt(9.81 * d)));
  p.mass_fluid = p.mass_boundary = float(1000.0 * dp * dp * dp);
  p.eta2 = float(0.01 * p.h * p.h);
  p.alpha = 0.01f;
  p.diffusion = DiffusionType::fourtakas;
  p.morris_no_slip = false;
  // The hull: a box x in [x0, x0 + Lh], y in [0, B/2] (the centre plane y = 0 is a mirror), from
  // the keel T below the surface to 0.05 m above it; its particles within 4 dp inside its faces.
  const double hb[2][3] = {{x0, 0.0, d - T}, {x0 + Lh, 0.5 * B, d + 0.05}};
  auto in_hull = [&](double x, double y, double z) {
    return x > hb[0][0] && x < hb[1][0] && y < hb[1][1] && z > hb[0][2] && z < hb[1][2];
  };
  auto depth_in_hull = [&](double x, double y, double z) { // to the nearest face other than y = 0
    return std::min({x - hb[0][0], hb[1][0] - x, hb[1][1] - y, z - hb[0][2], hb[1][2] - z});
  };
  const double cog[3] = {x0 + 0.5 * Lh, 0.0, d - 0.5 * T};
  std::vector<ParticleRecord> walls, fluid;
  std::vector<int> body;
  const int nx = int(std::round(Lt / dp)), ny = int(std::round(Wh / dp)), nz = int(std::round((d + air) / dp));
  for (int k = -floor_layers; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        ParticleRecord r;
        r.x = (i + 0.5) * dp; r.y = (j + 0.5) * dp; r.z = (k + 0.5) * dp;
        r.rho = p.eos.rho0;
        if (k < 0) { // the floor, moving with the current
          r.kind = ParticleKind::fixed_wall;
          r.vx = float(V);
          walls.push_back(r);
          body.push_back(0);
        } else if (in_hull(r.x, r.y, r.z)) {
          if (depth_in_hull(r.x, r.y, r.z) > hull_layers * dp) continue;
          r.kind = ParticleKind::fixed_wall;
          walls.push_back(r);
          body.push_back(1);
        } else if (r.z < d) {
          r.rho = float(p.eos.density(1000.0 * 9.81 * (d - r.z)));
          r.vx = float(V);
          fluid.push_back(r);
        }
      }
  c.store = ParticleStore(walls, fluid);
  ParticleStore& s = c.store;
  s.body.assign(s.boundary_count(), 0);
  s.body_lx.assign(s.boundary_count(), 0);
  s.body_ly.assign(s.boundary_count(), 0);
  s.body_lz.assign(s.boundary_count(), 0);
  for (std::size_t i = 0; i < s.boundary_count(); ++i) {
    if (body[i] == 0) continue;
    s.body[i] = 1;
    s.body_lx[i] = s.x[i] - cog[0]; s.body_ly[i] = s.y[i] - cog[1]; s.body_lz[i] = s.z[i] - cog[2];
  }
  for (int a = 0; a < 3; ++a) { c.hull.x[a] = cog[a]; c.frame.ref[a] = cog[a]; }
  c.frame.particle_mass = p.mass_boundary;
  c.frame.mirror_axes = 1u << 1;
  const double lo[3] = {0, 0, -(floor_layers + 1) * dp}, hi[3] = {Lt, Wh, d + air};
  const bool periodic[3] = {true, false, false}, mirror[3] = {false, true, false};
  c.grid = CellGrid::make(3, lo, hi, p.min_cell_side(), periodic, mirror, mirror);
  return c;
}

// One Symplectic step of the tow on a backend's stages, in Simulation::step's order (the body
// advanced by the multibody library there; held here, as in the tow's hold). Returns the hull's
// drag of the corrector's pass (the half hull's, N).
inline double tow_step(Backend& e, const TowShape& c, bool host_copy) {
  const PhysicsParams& prm = c.prm;
  const std::vector<RigidPose> pose{c.hull};
  const std::vector<BodyLoadFrame> frame{c.frame};
  const PassStats st = e.pair_pass(nullptr);
  const double dt = std::max(prm.dtmin, sph::stable_time_step(prm, e.max_force_squared(), st.max_visc_dt));
  e.save_start();
  (void)e.body_cell_loads(frame);
  e.move_bodies(pose);
  e.update(UpdateStage::symplectic_predict, dt);
  const double skin = prm.min_cell_side() - prm.support();
  if (2.0 * 0.5 * dt * double(std::max(e.max_fluid_speed(), e.max_body_speed())) > skin) {
    e.sort_walls();
    e.keep_all();
    e.sort_fluid(true);
  }
  e.pair_pass(nullptr);
  double drag = 0;
  for (const BodyCellLoad& l : e.body_cell_loads(frame)) drag += l.f[0];
  e.move_bodies(pose);
  e.update(UpdateStage::symplectic_correct, dt);
  e.wrap_periodic();
  e.reflect_at_mirrors();
  if (host_copy) { // the open boundaries' conversions and new particles after the step
    (void)e.host_arrays();
    e.take_host(fluid_appended);
  }
  e.flag_particles(nullptr);
  e.sort_walls();
  e.sort_fluid(false);
  if (host_copy) { // and their buffers' values after the sort
    (void)e.host_arrays();
    e.take_host(fluid_values);
  }
  return drag;
}

} // namespace froude::check
