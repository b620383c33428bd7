#include "froude/boundaries/corrected_interpolation.hpp"

#include <cmath>

#include "froude/neighbours/near_point.hpp"
#include "froude/sph/corrected_solve.hpp"
#include "froude/sph/kernels.hpp"

namespace froude {
namespace {

template <class Kernel>
GhostSample interpolate(const Kernel& kern, const ParticleStore& s, const CellGrid& grid, const CellRanges& cells,
                        const PhysicsParams& prm, const double g[3], double det_threshold) {
  const int dim = prm.dim;
  const int axes[3] = {0, dim == 3 ? 1 : 2, 2}; // the dim axes in use
  const int n = dim + 1;
  double a[4][4] = {}, b[kGhostFields][4] = {};
  double shepard[kGhostFields] = {}, wsum = 0;
  GhostSample out;
  const double mass = prm.mass_fluid;
  for_each_near_point(grid, cells.begin.data(), s.boundary_count(), s.x.data(), s.y.data(), s.z.data(), g,
                      prm.support(), [&](std::size_t j, const double* d, double r2, const CellImage& im) {
    if (s.kind[j] != std::uint8_t(ParticleKind::fluid)) return; // not open-boundary buffers
    const double r[3] = {-d[0], -d[1], -d[2]}; // from the point to the particle
    const double dist = std::sqrt(r2);
    const double vol = mass / double(s.rho[j]);
    const double w = double(kern.w(float(dist))) * vol;
    const double fgrad = dist > 0 ? double(kern.grad_factor(float(dist))) * vol : 0.0;
    const double f[kGhostFields] = {im.sign[0] * s.vx[j], im.sign[1] * s.vy[j], im.sign[2] * s.vz[j], s.rho[j]};
    a[0][0] += w;
    for (int p = 0; p < dim; ++p) {
      const double rp = r[axes[p]];
      a[0][1 + p] += rp * w;
      a[1 + p][0] += fgrad * rp;
      for (int q = 0; q < dim; ++q) a[1 + p][1 + q] += r[axes[q]] * fgrad * rp;
    }
    for (int q = 0; q < kGhostFields; ++q) {
      b[q][0] += f[q] * w;
      for (int p = 0; p < dim; ++p) b[q][1 + p] += f[q] * fgrad * r[axes[p]];
      shepard[q] += f[q] * w;
    }
    wsum += w;
    ++out.neighbours;
  });
  if (out.neighbours == 0) return out;
  out.kernel_sum = wsum;
  const double det = out.neighbours > dim ? sph::solve_small<4, kGhostFields>(a, b, n) : 0.0;
  out.first_order = std::fabs(det) >= det_threshold;
  for (int q = 0; q < kGhostFields; ++q) {
    if (out.first_order) {
      out.value[q] = b[q][0];
      for (int p = 0; p < dim; ++p) out.gradient[q][axes[p]] = b[q][1 + p];
    } else {
      out.value[q] = shepard[q] / wsum;
    }
  }
  return out;
}

} // namespace

GhostSample corrected_interpolation(const ParticleStore& s, const CellGrid& grid, const CellRanges& fluid_cells,
                                    const PhysicsParams& prm, const double point[3], double det_threshold) {
  return sph::with_kernel(prm.kernel, prm.dim, prm.h, [&](const auto& kern) {
    return interpolate(kern, s, grid, fluid_cells, prm, point, det_threshold);
  });
}

} // namespace froude
