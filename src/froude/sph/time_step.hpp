#pragma once
// The variable time step (seed eq. 10) from the step's two reductions: the force limit
// sqrt(h / |f|max) and the acoustic/viscous limit h / (c0 + max |h v.r / (r^2 + eta^2)|), times the
// CFL number, and the laminar viscosity's diffusion limit. A fixed dt overrides it.
#include <algorithm>
#include <cmath>
#include <limits>

#include "froude/sph/physics_params.hpp"

namespace froude::sph {

// f2max: the largest |a + g|^2 over the fluid; visc_max: the largest viscous dt term over pairs.
inline double stable_time_step(const PhysicsParams& prm, float f2max, float visc_max) {
  if (prm.fixed_dt > 0) return prm.fixed_dt;
  const double h = prm.h;
  const double fmax = std::sqrt(double(f2max));
  const double dt_f = fmax > 0 ? std::sqrt(h / fmax) : std::numeric_limits<double>::infinity();
  const double dt_cv = h / (double(prm.eos.c0) + double(visc_max));
  double dt = prm.cfl * std::min(dt_f, dt_cv);
  if (prm.viscosity == ViscosityType::laminar && prm.nu > 0) dt = std::min(dt, 0.125 * h * h / double(prm.nu));
  return dt;
}

} // namespace froude::sph
