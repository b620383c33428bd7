#include "froude/boundaries/fluid_sampling.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "froude/neighbours/near_point.hpp"
#include "froude/sph/kernels.hpp"

namespace froude {
namespace {

// Calls f(b, r, image) for every fluid particle b (or its periodic or mirror image) within the
// kernel support of point p: not open-boundary buffers; a refinement level's buffer and passive
// particles count (the fluid they stand for: a level gauge's line on a level runs through them).
template <class F>
void for_fluid_near(const FluidField& field, const double p[3], F&& f) {
  const ParticleStore& s = field.particles;
  for_each_near_point(field.grid, field.cells.begin.data(), s.boundary_count(), s.x.data(), s.y.data(), s.z.data(), p,
                      field.params.support(), [&](std::size_t b, const double*, double r2, const CellImage& im) {
    if (s.kind[b] == std::uint8_t(ParticleKind::fluid) || is_level_particle(s.kind[b])) f(b, std::sqrt(r2), im);
  });
}

} // namespace

PointSample sample_point(const FluidField& field, const double p[3]) {
  PointSample out;
  const PhysicsParams& prm = field.params;
  const ParticleStore& s = field.particles;
  double wp = 0, wv[3] = {0, 0, 0};
  sph::with_kernel(prm.kernel, prm.dim, prm.h, [&](const auto& kern) {
    for_fluid_near(field, p, [&](std::size_t b, double r, const CellImage& im) {
      const double wvol = double(kern.w(float(r))) * prm.mass_fluid / s.rho[b];
      out.fraction += wvol;
      wp += wvol * prm.eos.pressure(s.rho[b]);
      wv[0] += wvol * im.sign[0] * s.vx[b]; wv[1] += wvol * im.sign[1] * s.vy[b]; wv[2] += wvol * im.sign[2] * s.vz[b];
    });
  });
  // Below a fluid fraction of 0.1 the point is dry: pressure 0 rather than a lone particle's value.
  if (out.fraction >= 0.1) {
    out.pressure = wp / out.fraction;
    for (int a = 0; a < 3; ++a) out.velocity[a] = wv[a] / out.fraction;
  }
  return out;
}

int LevelLine::points() const { return std::max(1, int(std::ceil((z_max - z_min) / spacing))) + 1; }
double LevelLine::z(int i) const { return std::min(z_min + i * spacing, z_max); }

double LevelLine::level(const double* fractions) const {
  bool wet_seen = false;
  double prev_f = 0, prev_z = z_min;
  for (int i = 0; i < points(); ++i) {
    const double f = fractions[i], zi = z(i);
    if (f >= 0.5) {
      wet_seen = true;
    } else if (wet_seen) {
      // Linear interpolation of the 0.5 crossing between the last wet and this dry sample.
      return prev_z + (prev_f - 0.5) / (prev_f - f) * (zi - prev_z);
    }
    prev_f = f;
    prev_z = zi;
  }
  return wet_seen ? z_max : z_min;
}

double water_level(const FluidField& field, double x, double y, double z_min, double z_max, double spacing) {
  const LevelLine line{z_min, z_max, spacing};
  std::vector<double> f(std::size_t(line.points()));
  for (int i = 0; i < line.points(); ++i) {
    const double p[3] = {x, y, line.z(i)};
    f[std::size_t(i)] = sample_point(field, p).fraction;
  }
  return line.level(f.data());
}

} // namespace froude
