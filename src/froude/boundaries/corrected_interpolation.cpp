#include "froude/boundaries/corrected_interpolation.hpp"

#include <cmath>

#include "froude/neighbours/near_point.hpp"
#include "froude/sph/corrected_solve.hpp"
#include "froude/sph/kernels.hpp"

namespace froude {
namespace {

template <class Kernel>
sph::CorrectedSample interpolate(const Kernel& kern, const ParticleStore& s, const CellGrid& grid,
                                 const CellRanges& cells, const PhysicsParams& prm, const double g[3],
                                 double det_threshold, bool level_particles) {
  sph::CorrectedSums sums(prm.dim);
  const double mass = prm.mass_fluid;
  for_each_near_point(grid, cells.begin.data(), s.boundary_count(), s.x.data(), s.y.data(), s.z.data(), g,
                      prm.support(), [&](std::size_t j, const double* d, double r2, const CellImage& im) {
    // Not open-boundary buffers; refinement levels' particles where asked.
    if (s.kind[j] != std::uint8_t(ParticleKind::fluid) && !(level_particles && is_level_particle(s.kind[j]))) return;
    const double r[3] = {-d[0], -d[1], -d[2]}; // from the point to the particle
    const double dist = std::sqrt(r2);
    const double vol = mass / double(s.rho[j]);
    const double w = double(kern.w(float(dist))) * vol;
    const double fgrad = dist > 0 ? double(kern.grad_factor(float(dist))) * vol : 0.0;
    const double f[sph::kSampleFields] = {im.sign[0] * s.vx[j], im.sign[1] * s.vy[j], im.sign[2] * s.vz[j], s.rho[j]};
    sums.add(r, w, fgrad, f);
  });
  return sums.solve(det_threshold);
}

} // namespace

sph::CorrectedSample corrected_interpolation(const ParticleStore& s, const CellGrid& grid, const CellRanges& fluid_cells,
                                    const PhysicsParams& prm, const double point[3], double det_threshold,
                                    bool level_particles) {
  return sph::with_kernel(prm.kernel, prm.dim, prm.h, [&](const auto& kern) {
    return interpolate(kern, s, grid, fluid_cells, prm, point, det_threshold, level_particles);
  });
}

} // namespace froude
