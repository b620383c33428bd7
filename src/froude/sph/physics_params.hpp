#pragma once
// The physical and numerical constants one step needs, derived once from the case.
#include <cmath>

#include "froude/sph/eos.hpp"
#include "froude/sph/kernels.hpp"

namespace froude {

enum class ViscosityType { artificial, laminar };
enum class DiffusionType { none, molteni_colagrossi, fourtakas };
enum class IntegratorType { symplectic, verlet };
// Which engine advances the step: the CPU loops (SIMD, OpenMP) or the device backend (CUDA on a
// GPU, its OpenMP build elsewhere). The physics are the same functions either way.
enum class BackendKind { cpu, device };
// Boundary particles: plain dynamic boundaries (DBC: density from their own continuity, kept at or
// above rho0) or modified DBC (mDBC, English et al. 2022: density cloned from a ghost node mirrored
// into the fluid, boundaries/mdbc.hpp).
enum class BoundaryModel { dbc, mdbc };
// The boundary velocity the fluid's continuity and viscous terms see with mDBC: the particle's own
// (as DBC), no-slip (2 v_wall - v_ghost) or free slip (the ghost's tangential part, the normal part
// mirrored).
enum class WallSlip { own, no_slip, free_slip };
// How mDBC carries the ghost node's value to its boundary particle: the pressure along the
// hydrostatic (and body-acceleration) balance (DualSPHysics 5.4), or the density along its
// first-order corrected gradient at the ghost (English et al. 2022; the hydrostatic carry where the
// ghost has no gradient, Shepard's fallback).
enum class MdbcClone { hydrostatic, gradient };

struct PhysicsParams {
  int dim = 2;
  double dp = 0.01;
  double h = 0.02;
  sph::KernelType kernel = sph::KernelType::wendland;
  sph::TaitEos eos;
  float gravity[3] = {0.f, 0.f, -9.81f};
  float mass_fluid = 0.f;
  float mass_boundary = 0.f;

  ViscosityType viscosity = ViscosityType::artificial;
  float alpha = 0.01f;            // artificial viscosity coefficient
  float nu = 1e-6f;               // laminar kinematic viscosity (m^2/s)
  float wall_viscosity_factor = 1.f; // scales viscous terms between fluid and walls
  BoundaryModel boundary = BoundaryModel::dbc;
  WallSlip wall_slip = WallSlip::free_slip; // mDBC only
  MdbcClone mdbc_clone = MdbcClone::hydrostatic; // mDBC only
  float mdbc_floor_request = -INFINITY; // mDBC only: physics.mdbc_pressure_floor (Pa); sph::mdbc_floor
  // mDBC only (physics.mdbc_dry_velocity): a boundary particle whose ghost is dry moves with the
  // fluid around the particle itself (true, `fluid`) or with its wall (false, `wall`); boundaries/mdbc.hpp.
  bool mdbc_dry_moves_with_fluid = true;
  float eta2 = 0.f;               // 0.01 h^2
  // Laminar viscosity against walls: extrapolate the wall velocity behind the surface (Morris,
  // Fox and Zhu 1997) instead of using the wall particle's own velocity (plain DBC).
  bool morris_no_slip = true;
  // Viscosity between fluid and walls from the wall-normal relative velocity only (free slip).
  bool wall_viscosity_normal_only = false;

  DiffusionType diffusion = DiffusionType::fourtakas;
  float delta = 0.1f;
  bool diffusion_with_walls = false; // Fourtakas "full": also between fluid and wall particles

  IntegratorType integrator = IntegratorType::symplectic;
  BackendKind backend = BackendKind::cpu;
  int verlet_euler_every = 40;
  double cfl = 0.2;
  double dtmin = 1e-9;
  double fixed_dt = 0;            // > 0 disables the variable step

  float rho_min = 700.f;          // fluid density limits
  float rho_max = 1300.f;
  // Instability guard: stop the run (true) or, as DualSPHysics does, exclude fluid outside the
  // density limits / clamp the step to dtmin (false). Non-finite values always stop the run.
  bool stop_on_density_limits = true;
  bool stop_on_dt_below_min = true;

  double support() const { return 2.0 * h; }
  // Neighbour cell side: the support plus a 4 % skin, so the structure built at the end of a step
  // still finds every pair in the Symplectic corrector (particles move by at most dt/2 |v| there).
  double min_cell_side() const { return support() * 1.04; }
};

} // namespace froude
