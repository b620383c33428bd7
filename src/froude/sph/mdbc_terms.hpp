#pragma once
// The per-particle formulas of modified dynamic boundaries (mDBC; English, Dominguez, Vacondio,
// Crespo, Stansby, Lind, Chiapponi and Gomez-Gesteira 2022, Comp. Part. Mech. 9, 1-15): a boundary
// particle takes its density and velocity from a ghost node, its mirror image across the boundary
// interface, where the fluid's values are interpolated (boundaries/mdbc.hpp does the sums).
// Small pure FROUDE_HD functions, for the CPU loops and the device alike.
#include <cmath>
#include <cstdint>

#include "froude/sph/corrected_solve.hpp"
#include "froude/sph/eos.hpp"
#include "froude/sph/host_device.hpp"
#include "froude/sph/kernel_moments.hpp"
#include "froude/sph/physics_params.hpp"

namespace froude {

// What mDBC's correction found at the ghost nodes of one pass.
struct MdbcCounts {
  std::uint64_t first_order = 0; // ghosts with the corrected value
  std::uint64_t shepard = 0;     // ghosts with a near-singular matrix: Shepard's value
  std::uint64_t dry = 0;         // ghosts outside the fluid (or particles with no interface)
  std::uint64_t dry_in_fluid = 0; // of those, particles moving with the fluid around them
};

// A floating body as mDBC sees it: the rotation from body axes (world axes at t = 0, in which the
// body particles' normals are stored) to world axes, and its rigid motion for the acceleration of
// each of its particles in the pressure clone, a + alpha x r + omega x (omega x r) with r from the
// CoG (the Simulation passes the body's mean accelerations over the last step, checkpointed).
struct MdbcBodyFrame {
  double R[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  double cog[3] = {0, 0, 0};
  double accel[3] = {0, 0, 0};   // of the CoG
  double alpha[3] = {0, 0, 0};   // angular acceleration
  double omega[3] = {0, 0, 0};   // angular velocity
  // The acceleration of the body point at world position p.
  FROUDE_HD void point_acceleration(const double p[3], double out[3]) const {
    const double r[3] = {p[0] - cog[0], p[1] - cog[1], p[2] - cog[2]};
    const double ar[3] = {alpha[1] * r[2] - alpha[2] * r[1], alpha[2] * r[0] - alpha[0] * r[2],
                          alpha[0] * r[1] - alpha[1] * r[0]};
    const double wr[3] = {omega[1] * r[2] - omega[2] * r[1], omega[2] * r[0] - omega[0] * r[2],
                          omega[0] * r[1] - omega[1] * r[0]};
    const double wwr[3] = {omega[1] * wr[2] - omega[2] * wr[1], omega[2] * wr[0] - omega[0] * wr[2],
                           omega[0] * wr[1] - omega[1] * wr[0]};
    for (int a = 0; a < 3; ++a) out[a] = accel[a] + ar[a] + wwr[a];
  }
};

} // namespace froude

namespace froude::sph {

// Below this |determinant| of the (dim + 1)-square moment matrix (about 1 with a full support, 0
// with one-sided or collinear neighbours) the ghost's value falls back to Shepard's.
constexpr double kMdbcDetThreshold = 1e-3;
// A ghost whose kernel sum over the fluid (sum W m / rho) is below this is dry: the boundary
// particle takes rho0 (ambient pressure) and, in the continuity and viscous terms, the velocity of
// the fluid around the particle itself (PhysicsParams::mdbc_dry_moves_with_fluid; its wall's where
// no fluid is within its support, or with `own` slip). A full support sums to 1, a ghost on a flat
// free surface to about 0.5. Why the fluid's: such a particle has no water at its face, but water
// round an edge passes within its support, and a particle held at the wall's velocity then reads
// to that water as a converging and diverging flow. By the Fridsma's transom (4.49 m/s, dp 0.019 m)
// the dry column at the transom face put a continuity source of +5 /s on the water 2 dp before the
// edge and -4 to -11 /s at and after it, and the water there carried +2.7 kPa and -4.6 kPa
// where the bottom's pressure was 0.5-0.7 kPa (docs/validation.md).
constexpr float kMdbcWetKernelSum = 0.1f;

// The ghost node r_g = r_b + 2 s, s the vector from the particle to its nearest interface point.
FROUDE_HD void mdbc_ghost(const double rb[3], const float s[3], double g[3]) {
  for (int a = 0; a < 3; ++a) g[a] = rb[a] + 2.0 * double(s[a]);
}

// The most tension a boundary may hold (Pa, negative): water parts from a surface (a transom, a
// chine ventilates) once its pressure falls about one atmosphere below ambient, and the Tait law
// turns singular at -B; the floor is the nearer of -101325 Pa and -B/2. Without one, a hull
// leaving the water would pull the fluid after it without limit (tensile collapse).
FROUDE_HD float mdbc_pressure_floor(const TaitEos& e) {
  const float atm = 101325.f, half_b = 0.5f * e.b;
  return -(atm < half_b ? atm : half_b);
}

// The floor a run uses: the case's physics.mdbc_pressure_floor where it is nearer ambient than
// the one above (PhysicsParams::mdbc_floor_request; -infinity when the case names none).
FROUDE_HD float mdbc_floor(const TaitEos& e, float request) {
  const float f = mdbc_pressure_floor(e);
  return request > f ? request : f;
}

// The boundary density by pressure cloning: p_b = p_g + rho_g (g - a) . (r_b - r_g), the normal
// momentum balance at a wall moving with acceleration a (hydrostatic at a wall at rest), floored
// (mdbc_floor), as a density through the equation of state. No clamp at rho0: a boundary
// below ambient pressure pulls on the fluid (suction at a chine or a transom).
// The pressure carried from a point of density rho (pressure p) to a point d away along the
// momentum balance of fluid at rest in the frame moving with acceleration a: p + rho (g - a) . d.
// mDBC's clone and the hull's surface pressure (solver/body_loads.hpp) both use it.
FROUDE_HD float carried_pressure(float p, float rho, const float g_minus_a[3], const float d[3]) {
  return p + rho * (g_minus_a[0] * d[0] + g_minus_a[1] * d[1] + g_minus_a[2] * d[2]);
}

FROUDE_HD float mdbc_boundary_density(const TaitEos& e, float floor, float rho_g, const float g_minus_a[3],
                                      const float rb_minus_rg[3]) {
  float p = carried_pressure(e.pressure(rho_g), rho_g, g_minus_a, rb_minus_rg);
  p = p > floor ? p : floor;
  return float(e.density(double(p)));
}

// A boundary density extrapolated some other way (the gradient clone), with the same floor.
FROUDE_HD float mdbc_floored_density(const TaitEos& e, float floor, float rho_b) {
  return e.pressure(rho_b) > floor ? rho_b : float(e.density(double(floor)));
}

// The boundary velocity the fluid's continuity and viscous terms see (v_g: the fluid's velocity at
// the ghost, v_w: the wall's own, n: unit normal into the fluid). Along the normal it is always the
// wall's own: mirroring the normal part too (2 v_w - v_g) doubles the normal relative velocity in
// the continuity equation, and fluid leaving a hull (spray, the transom) then fell into tension so
// fast that the Fridsma hull at 4.5 m/s, dp 0.04 m took fluid loads of +-4 times its weight
// and dived (measured; docs/validation.md). Along the surface: no slip mirrors the ghost's
// tangential velocity about the wall's (the tangential velocity is the wall's at the interface),
// free slip copies it (no shear: the artificial viscosity's normal stress at a sliding wall is
// gone); `own` is the particle's own velocity (DBC's, DualSPHysics' original mDBC).
FROUDE_HD void mdbc_boundary_velocity(WallSlip mode, const float vg[3], const float vw[3], const float n[3], float out[3]) {
  if (mode == WallSlip::own) {
    for (int a = 0; a < 3; ++a) out[a] = vw[a];
    return;
  }
  const float un = (vg[0] - vw[0]) * n[0] + (vg[1] - vw[1]) * n[1] + (vg[2] - vw[2]) * n[2];
  const float k = mode == WallSlip::no_slip ? -1.f : 1.f; // the tangential part of v_g - v_w, mirrored or kept
  for (int a = 0; a < 3; ++a) out[a] = vw[a] + k * (vg[a] - vw[a] - un * n[a]);
}

// One boundary particle from its ghost node's moments (null: no ghost, or not summed), what mDBC
// does per particle on either backend. The settings a pass shares:
struct MdbcSettings {
  int dim;
  TaitEos eos;
  float floor;       // mdbc_floor
  float gravity[3];
  MdbcClone clone;
  WallSlip slip;
};
inline MdbcSettings mdbc_settings(const PhysicsParams& prm) {
  return {prm.dim, prm.eos, mdbc_floor(prm.eos, prm.mdbc_floor_request),
          {prm.gravity[0], prm.gravity[1], prm.gravity[2]}, prm.mdbc_clone, prm.wall_slip};
}
// What a particle's ghost gave it.
enum MdbcOutcome : std::uint8_t { mdbc_first_order = 1, mdbc_shepard = 2, mdbc_dry = 3, mdbc_dry_in_fluid = 4 };

// sv: the particle's vector to the interface (world axes); flip: bit a set where the ghost was
// reflected into the domain across a mirror plane normal to axis a (its velocity component there
// reversed); vw: the particle's own (its wall's) velocity; acc: the wall's acceleration at the
// particle (zero for a fixed wall). Sets the density and the pair-term velocity.
FROUDE_HD MdbcOutcome mdbc_from_ghost(const MdbcSettings& c, const KernelMoments* m, const float sv[3],
                                      std::uint8_t flip, const float vw[3], const double acc[3], float& rho_b,
                                      float vb[3]) {
  const float rho_ref = c.eos.rho0;
  if (!m || m->w < kMdbcWetKernelSum) { // dry: ambient pressure, the wall's velocity
    rho_b = rho_ref;
    for (int a = 0; a < 3; ++a) vb[a] = vw[a];
    return mdbc_dry;
  }
  // First order wherever the determinant allows: near a free surface Shepard's value is biased
  // upwards (it averages the deeper fluid in), and with Shepard below a kernel sum of 0.6 the
  // Fridsma hull floated 15 mm high in still water at dp 0.04 m against 10 mm (measured).
  const CorrectedValue rho = corrected_density(*m, c.dim, kMdbcDetThreshold);
  float g_minus_a[3];
  for (int a = 0; a < 3; ++a) g_minus_a[a] = c.gravity[a] - float(acc[a]);
  const float rb_minus_rg[3] = {-2.f * sv[0], -2.f * sv[1], -2.f * sv[2]};
  if (c.clone == MdbcClone::gradient && rho.first_order) {
    double rb = double(rho_ref) + rho.value;
    for (int a = 0; a < 3; ++a) rb += rho.gradient[a] * double(rb_minus_rg[a]);
    rho_b = mdbc_floored_density(c.eos, c.floor, float(rb));
  } else {
    rho_b = mdbc_boundary_density(c.eos, c.floor, float(double(rho_ref) + rho.value), g_minus_a, rb_minus_rg);
  }
  float vg[3];
  for (int a = 0; a < 3; ++a) vg[a] = m->v_w[a] / m->w * ((flip >> a) & 1 ? -1.f : 1.f);
  if (c.dim != 3) vg[1] = 0.f;
  const float inv = 1.f / std::sqrt(sv[0] * sv[0] + sv[1] * sv[1] + sv[2] * sv[2]);
  const float n[3] = {sv[0] * inv, sv[1] * inv, sv[2] * inv};
  mdbc_boundary_velocity(c.slip, vg, vw, n, vb);
  return rho.first_order ? mdbc_first_order : mdbc_shepard;
}

} // namespace froude::sph
