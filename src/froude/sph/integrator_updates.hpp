#pragma once
// The integrators' per-particle updates as functors over one particle index, written once for
// every backend: the CPU loops call wall(i) and fluid(i) over their two ranges, the device
// backend calls operator() over every particle. P is the position type: absolute double
// positions on the CPU, float offsets from the cell corner on the device (x0 the same way).
#include <cstddef>

#include "froude/sph/host_device.hpp"
#include "froude/sph/physics_params.hpp"
#include "froude/sph/time_integration.hpp"

namespace froude::sph {

// The arrays the integrators change, and the start-of-step (Symplectic) or previous-step (Verlet)
// state; walls first, [0, nb), then fluid.
template <class P>
struct IntegratorArrays {
  P *x, *y, *z;
  float *vx, *vy, *vz, *rho;
  P *x0, *y0, *z0;
  float *vx0, *vy0, *vz0, *rho0;
  const float *ax, *ay, *az, *drho;
};

// What every update needs besides the arrays. DBC walls integrate their continuity; mDBC's take
// their density from the ghost nodes at each pass and are left alone here.
struct UpdateConstants {
  std::size_t nb;
  double dt;
  float gx, gy, gz, rho_ref;
  bool dbc_walls, two_d;
};

// The constants of one step of dt for a run with these physics and nb walls: one builder for both
// backends (the device is never handed an mDBC case, so its walls are DBC's by the same rule).
inline UpdateConstants update_constants(const PhysicsParams& prm, std::size_t nb, double dt) {
  return {nb, dt, prm.gravity[0], prm.gravity[1], prm.gravity[2], prm.eos.rho0, prm.boundary == BoundaryModel::dbc,
          prm.dim == 2};
}

// Symplectic predictor (seed eq. 8-9): half a step from the start-of-step state.
template <class P>
struct SymplecticPredict {
  IntegratorArrays<P> s;
  UpdateConstants c;
  FROUDE_HD void wall(std::size_t i) const {
    if (c.dbc_walls) s.rho[i] = wall_density(symplectic_predict_value(s.rho0[i], s.drho[i], half_dt()), c.rho_ref);
  }
  FROUDE_HD void fluid(std::size_t i) const {
    const float hdt = half_dt();
    s.rho[i] = symplectic_predict_value(s.rho0[i], s.drho[i], hdt);
    s.x[i] = P(symplectic_predict_position(s.x0[i], s.vx0[i], c.dt));
    s.y[i] = P(symplectic_predict_position(s.y0[i], s.vy0[i], c.dt));
    s.z[i] = P(symplectic_predict_position(s.z0[i], s.vz0[i], c.dt));
    s.vx[i] = symplectic_predict_value(s.vx0[i], s.ax[i] + c.gx, hdt);
    s.vy[i] = symplectic_predict_value(s.vy0[i], s.ay[i] + c.gy, hdt);
    s.vz[i] = symplectic_predict_value(s.vz0[i], s.az[i] + c.gz, hdt);
  }
  FROUDE_HD void operator()(std::size_t i) const { i < c.nb ? wall(i) : fluid(i); }
  FROUDE_HD float half_dt() const { return float(0.5 * c.dt); }
};

// Symplectic corrector: a full step from the start-of-step state with the mid-step rates.
template <class P>
struct SymplecticCorrect {
  IntegratorArrays<P> s;
  UpdateConstants c;
  FROUDE_HD void wall(std::size_t i) const {
    if (c.dbc_walls)
      s.rho[i] = wall_density(symplectic_correct_density(s.rho0[i], s.rho[i], s.drho[i], float(c.dt)), c.rho_ref);
  }
  FROUDE_HD void fluid(std::size_t i) const {
    const float fdt = float(c.dt);
    s.rho[i] = symplectic_correct_density(s.rho0[i], s.rho[i], s.drho[i], fdt);
    const float vx = symplectic_correct_velocity(s.vx0[i], s.ax[i] + c.gx, fdt);
    const float vy = symplectic_correct_velocity(s.vy0[i], s.ay[i] + c.gy, fdt);
    const float vz = symplectic_correct_velocity(s.vz0[i], s.az[i] + c.gz, fdt);
    s.x[i] = P(symplectic_correct_position(s.x0[i], s.vx0[i], vx, c.dt));
    s.y[i] = c.two_d ? P(0) : P(symplectic_correct_position(s.y0[i], s.vy0[i], vy, c.dt));
    s.z[i] = P(symplectic_correct_position(s.z0[i], s.vz0[i], vz, c.dt));
    s.vx[i] = vx;
    s.vy[i] = vy;
    s.vz[i] = vz;
  }
  FROUDE_HD void operator()(std::size_t i) const { i < c.nb ? wall(i) : fluid(i); }
};

// Verlet: a leap over 2 dt from the previous step, or every verlet_euler_every steps an Euler
// step over dt from the current one (it decouples the leapfrog's two solutions).
template <class P>
struct VerletUpdate {
  IntegratorArrays<P> s;
  UpdateConstants c;
  bool euler;
  FROUDE_HD void wall(std::size_t i) const {
    if (!c.dbc_walls) return;
    const float base = euler ? s.rho[i] : s.rho0[i];
    const float rnew = wall_density(verlet_value(base, leap(), s.drho[i]), c.rho_ref);
    s.rho0[i] = s.rho[i];
    s.rho[i] = rnew;
  }
  FROUDE_HD void fluid(std::size_t i) const {
    const float hdt2 = float(0.5 * c.dt * c.dt), k = leap();
    const float fx = s.ax[i] + c.gx, fy = s.ay[i] + c.gy, fz = s.az[i] + c.gz;
    s.x[i] = P(verlet_position(s.x[i], s.vx[i], fx, c.dt, hdt2));
    s.y[i] = c.two_d ? P(0) : P(verlet_position(s.y[i], s.vy[i], fy, c.dt, hdt2));
    s.z[i] = P(verlet_position(s.z[i], s.vz[i], fz, c.dt, hdt2));
    const float vx = verlet_value(euler ? s.vx[i] : s.vx0[i], k, fx);
    const float vy = verlet_value(euler ? s.vy[i] : s.vy0[i], k, fy);
    const float vz = verlet_value(euler ? s.vz[i] : s.vz0[i], k, fz);
    const float r = verlet_value(euler ? s.rho[i] : s.rho0[i], k, s.drho[i]);
    s.vx0[i] = s.vx[i]; s.vy0[i] = s.vy[i]; s.vz0[i] = s.vz[i]; s.rho0[i] = s.rho[i];
    s.vx[i] = vx; s.vy[i] = vy; s.vz[i] = vz; s.rho[i] = r;
  }
  FROUDE_HD void operator()(std::size_t i) const { i < c.nb ? wall(i) : fluid(i); }
  FROUDE_HD float leap() const { return euler ? float(c.dt) : float(2.0 * c.dt); }
};

} // namespace froude::sph
