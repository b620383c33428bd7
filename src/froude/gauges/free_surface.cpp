#include "froude/gauges/free_surface.hpp"

#include <cmath>

#include "froude/sph/kernels.hpp"

namespace froude {
namespace {

// Calls f(j, d[3], r2) for every neighbour j (fluid and boundary) of particle i within the
// kernel support, images included; d = r_j - r_i as the image sits.
template <class F>
void for_neighbours(const Simulation& sim, std::size_t i, F&& f) {
  const CellGrid& g = sim.grid();
  const ParticleStore& s = sim.particles();
  const double r2max = sim.params().support() * sim.params().support();
  const int ix = g.coord(0, s.x[i]), iy = g.dim == 3 ? g.coord(1, s.y[i]) : 0, iz = g.coord(2, s.z[i]);
  auto visit = [&](std::size_t b0, std::size_t b1, const CellImage& im) {
    for (std::size_t j = b0; j < b1; ++j) {
      // The particle itself (a periodic image of it lies a period away, beyond the support); its
      // mirror image is a neighbour unless it lies on the plane.
      if ((j == i && !im.mirrored) || im.is_itself(s.x[j], s.y[j], s.z[j])) continue;
      const double d[3] = {im.position(0, s.x[j]) - s.x[i], g.dim == 3 ? im.position(1, s.y[j]) - s.y[i] : 0.0,
                           im.position(2, s.z[j]) - s.z[i]};
      const double r2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
      if (r2 < r2max && r2 > 0) f(j, d, r2);
    }
  };
  for_each_neighbour_row(g, ix, iy, iz, sim.fluid_cells().begin.data(), s.fluid_begin(), visit);
  if (s.boundary_count() > 0) for_each_neighbour_row(g, ix, iy, iz, sim.wall_cells().begin.data(), 0, visit);
}

template <class Kernel>
void detect(const Simulation& sim, const Kernel& kern, const FreeSurfaceOptions& o, FreeSurface& out) {
  const ParticleStore& s = sim.particles();
  const PhysicsParams& prm = sim.params();
  const std::size_t nb = s.boundary_count(), n = s.size();
  const double dim = prm.dim, cos_cone = std::cos(o.cone_half_angle);
  std::size_t count = 0;
#pragma omp parallel for schedule(dynamic, 256) reduction(+ : count)
  for (std::size_t i = nb; i < n; ++i) {
    if (s.kind[i] != std::uint8_t(ParticleKind::fluid)) continue;
    double div = 0, grad[3] = {0, 0, 0};
    for_neighbours(sim, i, [&](std::size_t j, const double* d, double r2) {
      const double vol = (j < nb ? prm.mass_boundary : prm.mass_fluid) / double(s.rho[j]);
      const double fw = double(kern.grad_factor(float(std::sqrt(r2)))); // grad_i W_ij = fw (r_i - r_j)
      div += -fw * r2 * vol;
      for (int k = 0; k < 3; ++k) grad[k] += -fw * d[k] * vol;
    });
    out.divergence[i] = float(div);
    if (div >= o.candidate_fraction * dim) continue;
    const double g = std::sqrt(grad[0] * grad[0] + grad[1] * grad[1] + grad[2] * grad[2]);
    // Outward normal: against the colour gradient (which points into the fluid); a lone particle
    // (no gradient) has no neighbour to block any cone.
    const double nrm[3] = {g > 0 ? -grad[0] / g : 0.0, g > 0 ? -grad[1] / g : 0.0, g > 0 ? -grad[2] / g : 1.0};
    bool blocked = false;
    for_neighbours(sim, i, [&](std::size_t, const double* d, double r2) {
      blocked = blocked || (d[0] * nrm[0] + d[1] * nrm[1] + d[2] * nrm[2]) > cos_cone * std::sqrt(r2);
    });
    if (blocked) continue;
    out.flag[i] = 1;
    out.nx[i] = float(nrm[0]); out.ny[i] = float(nrm[1]); out.nz[i] = float(nrm[2]);
    ++count;
  }
  out.count = count;
}

} // namespace

FreeSurface detect_free_surface(const Simulation& sim, const FreeSurfaceOptions& o) {
  FreeSurface out;
  const std::size_t n = sim.particles().size();
  out.flag.assign(n, 0);
  out.divergence.assign(n, 0.f);
  out.nx.assign(n, 0.f); out.ny.assign(n, 0.f); out.nz.assign(n, 0.f);
  const PhysicsParams& prm = sim.params();
  if (prm.kernel == sph::KernelType::wendland) detect(sim, sph::WendlandKernel::make(prm.dim, prm.h), o, out);
  else detect(sim, sph::CubicSplineKernel::make(prm.dim, prm.h), o, out);
  return out;
}

} // namespace froude
