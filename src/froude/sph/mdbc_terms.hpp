#pragma once
// The per-particle formulas of modified dynamic boundaries (mDBC; English, Dominguez, Vacondio,
// Crespo, Stansby, Lind, Chiapponi and Gomez-Gesteira 2022, Comp. Part. Mech. 9, 1-15): a boundary
// particle takes its density and velocity from a ghost node, its mirror image across the boundary
// interface, where the fluid's values are interpolated (boundaries/mdbc.hpp does the sums).
// Small pure FROUDE_HD functions, for the CPU loops and the device alike.
#include <cmath>

#include "froude/sph/eos.hpp"
#include "froude/sph/host_device.hpp"
#include "froude/sph/physics_params.hpp"

namespace froude::sph {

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

} // namespace froude::sph
