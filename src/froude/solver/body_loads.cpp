#include "froude/solver/body_loads.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cmath>
#include <limits>
#include <vector>

#include "froude/neighbours/near_point.hpp"
#include "froude/sph/mdbc_terms.hpp"
#include "froude/sph/fluid_pair.hpp"

namespace froude {
namespace {

// Calls visit(k, dx, dy, dz, r2, image) for every fluid particle k within `radius` of point
// (x, y, z); d = point - particle, periodic and mirror images included (CellImage).
template <class Visit>
void for_fluid_near(const Simulation& sim, double x, double y, double z, double radius, Visit&& visit) {
  const ParticleStore& s = sim.particles();
  const double p[3] = {x, y, z};
  for_each_near_point(sim.grid(), sim.fluid_cells().begin.data(), s.fluid_begin(), s.x.data(), s.y.data(), s.z.data(),
                      p, radius, [&](std::size_t k, const double* d, double r2, const CellImage& im) {
    visit(k, d[0], d[1], d[2], r2, im);
  });
}

template <class Kernel>
void split_forces(const Simulation& sim, std::size_t body, const Kernel& kern, BodyLoads& L) {
  const PhysicsParams& prm = sim.params();
  const ParticleStore& s = sim.particles();
  const sph::PairConstants k = sph::make_pair_constants(prm);
  const float ma = prm.mass_boundary;
  const double support = prm.support();
  std::vector<std::size_t> mine;
  for (std::size_t a = 0; a < s.boundary_count(); ++a)
    if (s.body[a] == body + 1 && !s.is_ghost(a)) mine.push_back(a);
  // Per particle in parallel, then summed in particle order: the same sums on any thread count.
  std::vector<std::array<double, 6>> f(mine.size());
  std::vector<std::uint8_t> wet(mine.size(), 0);
  // With mDBC the pair terms saw the slip mode's velocity of the boundary particles, not their own.
  const BoundaryVelocities& bv = sim.boundary_velocities();
  const bool slip = bv.vx.size() == s.boundary_count();
  const bool laminar = prm.viscosity == ViscosityType::laminar;
#pragma omp parallel for schedule(dynamic, 64)
  for (std::size_t i = 0; i < mine.size(); ++i) {
    const std::size_t a = mine[i];
    const float rhoa = s.rho[a];
    sph::PairParticle t{0.f, 0.f, 0.f, slip ? bv.vx[a] : s.vx[a], prm.dim == 3 ? (slip ? bv.vy[a] : s.vy[a]) : 0.f,
                        slip ? bv.vz[a] : s.vz[a], rhoa, 1.f / rhoa, prm.eos.pressure(rhoa)};
    std::array<double, 6> acc{};
    for_fluid_near(sim, s.x[a], s.y[a], s.z[a], support, [&](std::size_t j, double dx, double dy, double dz, double r2, const CellImage& im) {
      wet[i] = 1;
      const float rhob = s.rho[j];
      const sph::PairParticle b{0.f, 0.f, 0.f, im.sign[0] * s.vx[j], prm.dim == 3 ? im.sign[1] * s.vy[j] : 0.f,
                                im.sign[2] * s.vz[j], rhob, 1.f / rhob, prm.eos.pressure(rhob)};
      const sph::PairGeometry g{float(dx), float(dy), float(dz), float(r2), kern.grad_factor(float(std::sqrt(r2)))};
      // The step's own composition of the terms for a fluid neighbour of a wall particle (the
      // walls' viscosity factor); only the momentum is kept, split into its pressure and viscous parts (Dim 3: in 2-D the y
      // components are zeros).
      const sph::FluidPairTerms p =
          laminar ? sph::fluid_pair_terms<3, true, true, false, false>(k, k.m_fluid, 0.f, 0.f, g, t, b)
                  : sph::fluid_pair_terms<3, false, true, false, false>(k, k.m_fluid, 0.f, 0.f, g, t, b);
      const double d[3] = {dx, dy, dz}, dv[3] = {p.dvx, p.dvy, p.dvz};
      for (std::size_t c = 0; c < 3; ++c) {
        acc[c] += p.cp * g.fw * d[c];
        acc[c + 3] += laminar ? p.cv * dv[c] : p.cv * g.fw * d[c];
      }
    });
    f[i] = acc;
  }
  const std::vector<int>& axes = sim.bodies()->spec().bodies[body].mirror_axes;
  double wetted = 0;
  for (std::size_t i = 0; i < mine.size(); ++i) {
    const std::size_t a = mine[i];
    const double l[3] = {s.body_lx[a], s.body_ly[a], s.body_lz[a]};
    const double w = mirror_weight(axes, l);
    wetted += w * wet[i];
    for (std::size_t c = 0; c < 3; ++c) { L.pressure[c] += w * ma * f[i][c]; L.viscous[c] += w * ma * f[i][c + 3]; }
  }
  L.wetted_particles = std::size_t(std::lround(wetted * double(std::size_t(1) << axes.size())));
  if (prm.dim == 2) L.pressure[1] = L.viscous[1] = 0;
}

// The wetted footprint (FootprintSum) of the body's surface samples in its current pose: area,
// extent along the body's x axis and the pressure integral -sum p n dA over the wetted samples.
template <class Kernel>
void wetted_footprint(const Simulation& sim, std::size_t body, const Kernel& kern, const PointFilter& owns, BodyLoads& L) {
  const FloatingBodies& fb = *sim.bodies();
  const auto& samples = fb.spec().bodies[body].surface;
  if (samples.empty()) return;
  const bodies::BodyState st = fb.state(body);
  const PhysicsParams& prm = sim.params();
  const ParticleStore& s = sim.particles();
  std::vector<double> pressure(samples.size(), 0);
  std::vector<std::uint8_t> wet(samples.size(), 0);
#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const SurfaceSample& q = samples[i];
    double p[3];
    for (int k = 0; k < 3; ++k) p[k] = st.x[k] + st.R[k][0] * q.l[0] + st.R[k][1] * q.l[1] + st.R[k][2] * q.l[2];
    if (owns && !owns(p)) continue;
    FootprintSum sum;
    for_fluid_near(sim, p[0], p[1], p[2], prm.support(), [&](std::size_t k, double dx, double dy, double dz, double r2, const CellImage&) {
      const float d[3] = {float(dx), float(dy), float(dz)};
      const float rho = s.rho[k];
      sum.add(double(kern.w(float(std::sqrt(r2)))) * prm.mass_fluid / rho,
              sph::carried_pressure(prm.eos.pressure(rho), rho, prm.gravity, d));
    });
    wet[i] = sum.wet() ? 1 : 0;
    pressure[i] = wet[i] ? sum.pressure() : 0.0;
  }
  double lo = std::numeric_limits<double>::max(), hi = -lo;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (!wet[i]) continue;
    const SurfaceSample& q = samples[i];
    L.wetted_area += q.area;
    lo = std::min(lo, q.l[0]);
    hi = std::max(hi, q.l[0]);
    for (int k = 0; k < 3; ++k)
      L.surface_force[k] -= pressure[i] * q.area * (st.R[k][0] * q.n[0] + st.R[k][1] * q.n[1] + st.R[k][2] * q.n[2]);
  }
  L.wetted_min = lo;
  L.wetted_max = hi;
  if (hi >= lo) L.wetted_length = hi - lo;
}

template <class Kernel>
void body_loads_with(const Simulation& sim, std::size_t body, const Kernel& kern, const PointFilter& owns, BodyLoads& L) {
  split_forces(sim, body, kern, L);
  if (sim.params().dim == 3) wetted_footprint(sim, body, kern, owns, L);
}

} // namespace

BodyLoads body_loads(const Simulation& sim, std::size_t body, const PointFilter& owns) {
  BodyLoads L;
  if (!sim.bodies() || body >= sim.bodies()->size()) return L;
  const PhysicsParams& prm = sim.params();
  sph::with_kernel(prm.kernel, prm.dim, prm.h, [&](const auto& kern) { body_loads_with(sim, body, kern, owns, L); });
  // A body cut by mirror planes: the whole body's loads (its samples and particles are one side's).
  const std::vector<int>& axes = sim.bodies()->spec().bodies[body].mirror_axes;
  complete_by_symmetry(L.pressure, nullptr, axes);
  complete_by_symmetry(L.viscous, nullptr, axes);
  complete_by_symmetry(L.surface_force, nullptr, axes);
  for (std::size_t k = 0; k < axes.size(); ++k) L.wetted_area *= 2;
  return L;
}

} // namespace froude
