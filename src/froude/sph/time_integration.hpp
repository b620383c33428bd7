#pragma once
// The per-particle updates of the two time integrators (seed eqs. 8-9 and Verlet with its
// periodic Euler step), as pure functions of one particle's values: the CPU loops in
// solver/simulation.cpp and the device backend's functors call exactly these.
#include "froude/sph/host_device.hpp"

namespace froude::sph {

// Symplectic predictor: half a step from the start-of-step state (position with the start
// velocity, velocity and density with the rates at t^n).
FROUDE_HD double symplectic_predict_position(double x0, float v0, double dt) { return x0 + 0.5 * dt * double(v0); }
FROUDE_HD float symplectic_predict_value(float q0, float rate, float half_dt) { return q0 + half_dt * rate; }
// Corrector: velocity a full step from the start with the mid-step acceleration, position with
// the mean of the start and end velocities, density by the implicit form of seed eq. 9.
FROUDE_HD float symplectic_correct_velocity(float v0, float accel, float dt) { return v0 + dt * accel; }
FROUDE_HD double symplectic_correct_position(double x0, float v0, float v1, double dt) {
  return x0 + 0.5 * dt * double(v1 + v0);
}
FROUDE_HD float symplectic_correct_density(float rho0, float rho_half, float drho, float dt) {
  const float eps = -drho / rho_half * dt;
  return rho0 * (2.f - eps) / (2.f + eps);
}
// Wall (DBC) densities never fall below the reference: a wall does not pull on the fluid.
FROUDE_HD float wall_density(float rho, float rho_ref) { return rho > rho_ref ? rho : rho_ref; }

// Verlet: x += dt v + dt^2/2 f; v and rho leap from the previous step's value (base) over 2 dt,
// or from the current one over dt on an Euler step (the caller picks base and k).
FROUDE_HD double verlet_position(double x, float v, float f, double dt, float half_dt2) {
  return x + (dt * double(v) + double(half_dt2 * f)); // grouped as the original loop: x += (...)
}
FROUDE_HD float verlet_value(float base, float k, float rate) { return base + k * rate; }

} // namespace froude::sph
