#include "froude/gauges/free_surface.hpp"

#include <cmath>

#include "froude/neighbours/near_point.hpp"
#include "froude/sph/kernels.hpp"

namespace froude {
namespace {

// Calls f(j, d[3], r2) for every neighbour j (fluid and boundary) of particle i within the
// kernel support, images included; d = r_j - r_i as the image sits.
template <class F>
void for_neighbours(const Simulation& sim, std::size_t i, F&& f) {
  const ParticleStore& s = sim.particles();
  const double p[3] = {s.x[i], s.y[i], s.z[i]};
  auto visit = [&](std::size_t j, const double* dp, double r2, const CellImage& im) {
    // The particle itself (a periodic image of it lies a period away, beyond the support); its
    // mirror image is a neighbour unless it lies on the plane (the query skips that one).
    if ((j == i && !im.mirrored) || !(r2 > 0)) return;
    const double d[3] = {-dp[0], -dp[1], -dp[2]};
    f(j, d, r2);
  };
  const double radius = sim.params().support();
  for_each_near_point(sim.grid(), sim.fluid_cells().begin.data(), s.fluid_begin(), s.x.data(), s.y.data(), s.z.data(),
                      p, radius, visit);
  if (s.boundary_count() > 0)
    for_each_near_point(sim.grid(), sim.wall_cells().begin.data(), 0, s.x.data(), s.y.data(), s.z.data(), p, radius,
                        visit);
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
  sph::with_kernel(prm.kernel, prm.dim, prm.h, [&](const auto& kern) { detect(sim, kern, o, out); });
  return out;
}

} // namespace froude
