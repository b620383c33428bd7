#include "froude/solver/body_loads.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cmath>
#include <limits>
#include <vector>

#include "froude/sph/pair_terms.hpp"

namespace froude {
namespace {

// Calls visit(k, dx, dy, dz, r2, image) for every fluid particle k within `radius` of point
// (x, y, z); d = point - particle, periodic and mirror images included (CellImage).
template <class Visit>
void for_fluid_near(const Simulation& sim, double x, double y, double z, double radius, Visit&& visit) {
  const CellGrid& g = sim.grid();
  const ParticleStore& s = sim.particles();
  const double r2max = radius * radius;
  const int ix = g.coord(0, x), iy = g.dim == 3 ? g.coord(1, y) : 0, iz = g.coord(2, z);
  for_each_neighbour_row(g, ix, iy, iz, sim.fluid_cells().begin.data(), s.fluid_begin(),
                         [&](std::size_t first, std::size_t last, const CellImage& im) {
                           for (std::size_t k = first; k < last; ++k) {
                             if (im.is_itself(s.x[k], s.y[k], s.z[k])) continue;
                             const double dx = x - im.position(0, s.x[k]);
                             const double dy = g.dim == 3 ? y - im.position(1, s.y[k]) : 0.0;
                             const double dz = z - im.position(2, s.z[k]);
                             const double r2 = dx * dx + dy * dy + dz * dz;
                             if (r2 <= r2max) visit(k, dx, dy, dz, r2, im);
                           }
                         });
}

// Whether any fluid particle lies within `radius` of the point (stops at the first one found).
bool fluid_within(const Simulation& sim, const double p[3], double radius) {
  const CellGrid& g = sim.grid();
  const ParticleStore& s = sim.particles();
  const double r2max = radius * radius;
  const int ix = g.coord(0, p[0]), iy = g.dim == 3 ? g.coord(1, p[1]) : 0, iz = g.coord(2, p[2]);
  bool found = false;
  for_each_neighbour_row(g, ix, iy, iz, sim.fluid_cells().begin.data(), s.fluid_begin(),
                         [&](std::size_t first, std::size_t last, const CellImage& im) {
                           for (std::size_t k = first; k < last && !found; ++k) {
                             if (im.is_itself(s.x[k], s.y[k], s.z[k])) continue;
                             const double dx = p[0] - im.position(0, s.x[k]);
                             const double dy = g.dim == 3 ? p[1] - im.position(1, s.y[k]) : 0.0;
                             const double dz = p[2] - im.position(2, s.z[k]);
                             found = dx * dx + dy * dy + dz * dz <= r2max;
                           }
                         });
  return found;
}

template <class Kernel>
void split_forces(const Simulation& sim, std::size_t body, const Kernel& kern, BodyLoads& L) {
  const PhysicsParams& prm = sim.params();
  const ParticleStore& s = sim.particles();
  const float h = float(prm.h), eta2 = prm.eta2, mb = prm.mass_fluid, ma = prm.mass_boundary;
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
#pragma omp parallel for schedule(dynamic, 64)
  for (std::size_t i = 0; i < mine.size(); ++i) {
    const std::size_t a = mine[i];
    const float rhoa = s.rho[a], ira = 1.f / rhoa, pa = prm.eos.pressure(rhoa);
    const float vxa = slip ? bv.vx[a] : s.vx[a], vya = slip ? bv.vy[a] : s.vy[a], vza = slip ? bv.vz[a] : s.vz[a];
    std::array<double, 6> acc{};
    for_fluid_near(sim, s.x[a], s.y[a], s.z[a], support, [&](std::size_t k, double dx, double dy, double dz, double r2, const CellImage& im) {
      wet[i] = 1;
      const float rhob = s.rho[k], irb = 1.f / rhob;
      const float fw = kern.grad_factor(float(std::sqrt(r2)));
      const float dvx = vxa - im.sign[0] * s.vx[k];
      const float dvy = prm.dim == 3 ? vya - im.sign[1] * s.vy[k] : 0.f;
      const float dvz = vza - im.sign[2] * s.vz[k];
      const float vr = float(dvx * dx + dvy * dy + dvz * dz);
      const sph::PairReciprocals inv = sph::pair_reciprocals(float(r2), eta2, rhoa, rhob);
      const float cp = sph::pressure_coefficient(pa, prm.eos.pressure(rhob), ira, irb, mb);
      const double d[3] = {dx, dy, dz}, dv[3] = {dvx, dvy, dvz};
      if (prm.viscosity == ViscosityType::laminar) {
        const float lc = sph::laminar_viscosity_coefficient(float(r2), inv.r2eta, inv.rho_sum, fw, prm.nu, mb);
        for (std::size_t c = 0; c < 3; ++c) { acc[c] += cp * fw * d[c]; acc[c + 3] += lc * dv[c]; }
      } else {
        const float cv = sph::artificial_viscosity_coefficient(vr, inv.r2eta, inv.rho_sum, h, prm.alpha,
                                                               float(prm.eos.c0), mb);
        for (std::size_t c = 0; c < 3; ++c) { acc[c] += cp * fw * d[c]; acc[c + 3] += cv * fw * d[c]; }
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

// Wetted area and length from the body's surface samples in its current pose.
void wetted_surface(const Simulation& sim, std::size_t body, const PointFilter& owns, BodyLoads& L) {
  const FloatingBodies& fb = *sim.bodies();
  const auto& samples = fb.spec().bodies[body].surface;
  if (samples.empty()) return;
  const bodies::BodyState st = fb.state(body);
  const double radius = wet_radius_over_dp(sim.params().boundary) * sim.params().dp;
  std::vector<std::uint8_t> wet(samples.size(), 0);
#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const SurfaceSample& q = samples[i];
    double p[3];
    for (int k = 0; k < 3; ++k) p[k] = st.x[k] + st.R[k][0] * q.l[0] + st.R[k][1] * q.l[1] + st.R[k][2] * q.l[2];
    wet[i] = (!owns || owns(p)) && fluid_within(sim, p, radius) ? 1 : 0;
  }
  double lo = std::numeric_limits<double>::max(), hi = -lo;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (!wet[i]) continue;
    L.wetted_area += samples[i].area;
    lo = std::min(lo, samples[i].l[0]);
    hi = std::max(hi, samples[i].l[0]);
  }
  L.wetted_min = lo;
  L.wetted_max = hi;
  if (hi >= lo) L.wetted_length = hi - lo;
}

} // namespace

BodyLoads body_loads(const Simulation& sim, std::size_t body, const PointFilter& owns) {
  BodyLoads L;
  if (!sim.bodies() || body >= sim.bodies()->size()) return L;
  const PhysicsParams& prm = sim.params();
  if (prm.kernel == sph::KernelType::wendland) split_forces(sim, body, sph::WendlandKernel::make(prm.dim, prm.h), L);
  else split_forces(sim, body, sph::CubicSplineKernel::make(prm.dim, prm.h), L);
  if (prm.dim == 3) wetted_surface(sim, body, owns, L);
  // A body cut by mirror planes: the whole body's loads (its samples and particles are one side's).
  const std::vector<int>& axes = sim.bodies()->spec().bodies[body].mirror_axes;
  complete_by_symmetry(L.pressure, nullptr, axes);
  complete_by_symmetry(L.viscous, nullptr, axes);
  for (std::size_t k = 0; k < axes.size(); ++k) L.wetted_area *= 2;
  return L;
}

} // namespace froude
