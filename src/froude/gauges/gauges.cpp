#include "froude/gauges/gauges.hpp"

#include <algorithm>
#include <cmath>

#include "froude/sph/kernels.hpp"

namespace froude {
namespace {

// Calls f(b, r, image) for every fluid particle b (or its periodic or mirror image) within the
// kernel support of point p.
template <class F>
void for_fluid_near(const FluidField& field, const double p[3], F&& f) {
  const CellGrid& g = field.grid;
  const ParticleStore& s = field.particles;
  const std::size_t nb = s.boundary_count();
  const double r2max = field.params.support() * field.params.support();
  const int ix = g.coord(0, p[0]), iy = g.dim == 3 ? g.coord(1, p[1]) : 0, iz = g.coord(2, p[2]);
  for_each_neighbour_row(g, ix, iy, iz, field.cells.begin.data(), nb,
                         [&](std::size_t b0, std::size_t b1, const CellImage& im) {
    for (std::size_t b = b0; b < b1; ++b) {
      if (s.kind[b] != std::uint8_t(ParticleKind::fluid)) continue; // not open-boundary buffers
      if (im.is_itself(s.x[b], s.y[b], s.z[b])) continue;
      const double dx = p[0] - im.position(0, s.x[b]), dy = g.dim == 3 ? p[1] - im.position(1, s.y[b]) : 0.0;
      const double dz = p[2] - im.position(2, s.z[b]);
      const double r2 = dx * dx + dy * dy + dz * dz;
      if (r2 < r2max) f(b, std::sqrt(r2), im);
    }
  });
}

float kernel_w(const PhysicsParams& prm, float r) {
  if (prm.kernel == sph::KernelType::wendland) return sph::WendlandKernel::make(prm.dim, prm.h).w(r);
  return sph::CubicSplineKernel::make(prm.dim, prm.h).w(r);
}

class PressureGauge final : public Gauge {
public:
  PressureGauge(const GaugeSpec& g, double dp)
      : Gauge(g.name, "p_Pa", g.interval) {
    const double off = g.offset >= 0 ? g.offset : dp;
    for (int a = 0; a < 3; ++a) at_[a] = g.point[a] + off * g.normal[a];
  }
  double sample(const Simulation& sim) const override { return sample_point(sim, at_).pressure; }
  double anchor_x() const override { return at_[0]; }

private:
  double at_[3];
};

// One component of the kernel-interpolated (Shepard) fluid velocity at a point; 0 where dry.
class VelocityGauge final : public Gauge {
public:
  explicit VelocityGauge(const GaugeSpec& g)
      : Gauge(g.name, std::string("u") + "xyz"[g.component] + "_mps", g.interval), component_(g.component) {
    for (int a = 0; a < 3; ++a) at_[a] = g.point[a];
  }
  double sample(const Simulation& sim) const override {
    const PointSample s = sample_point(sim, at_);
    return s.fraction > 0.1 ? s.velocity[component_] : 0.0;
  }
  double anchor_x() const override { return at_[0]; }

private:
  double at_[3];
  int component_;
};

class LevelGauge final : public Gauge {
public:
  LevelGauge(const GaugeSpec& g, double z_min, double z_max, double spacing)
      : Gauge(g.name, "z_m", g.interval), x_(g.point[0]), y_(g.point[1]), z_min_(z_min), z_max_(z_max),
        spacing_(spacing) {}
  double sample(const Simulation& sim) const override {
    return water_level(sim, x_, y_, z_min_, z_max_, spacing_);
  }
  double anchor_x() const override { return x_; }

private:
  double x_, y_, z_min_, z_max_, spacing_;
};

class FrontGauge final : public Gauge {
public:
  FrontGauge(const GaugeSpec& g, double x_origin, double z_floor, double band, double gap)
      : Gauge(g.name, "x_m", g.interval), x_origin_(x_origin), z_floor_(z_floor), band_(band), gap_(gap) {}
  double sample(const Simulation& sim) const override {
    return surge_front(sim, z_floor_, band_, gap_) - x_origin_;
  }
  GaugeScope scope() const override { return GaugeScope::gathered; }
  std::vector<double> contribution(const Simulation& sim) const override {
    return floor_particles_x(sim, z_floor_, band_);
  }
  double combine(std::vector<double> xs) const override { return surge_front(std::move(xs), gap_) - x_origin_; }

private:
  double x_origin_, z_floor_, band_, gap_;
};

class MaxVelocityGauge final : public Gauge {
public:
  explicit MaxVelocityGauge(const GaugeSpec& g) : Gauge(g.name, "v_mps", g.interval) {}
  double sample(const Simulation& sim) const override {
    const ParticleStore& s = sim.particles();
    double v2 = 0;
    for (std::size_t i = s.fluid_begin(); i < s.size(); ++i)
      v2 = std::max(v2, double(s.vx[i]) * s.vx[i] + double(s.vy[i]) * s.vy[i] + double(s.vz[i]) * s.vz[i]);
    return std::sqrt(v2);
  }
  GaugeScope scope() const override { return GaugeScope::maximum; }
};

} // namespace

PointSample sample_point(const FluidField& field, const double p[3]) {
  PointSample out;
  const PhysicsParams& prm = field.params;
  const ParticleStore& s = field.particles;
  double wp = 0, wv[3] = {0, 0, 0};
  for_fluid_near(field, p, [&](std::size_t b, double r, const CellImage& im) {
    const double wvol = double(kernel_w(prm, float(r))) * prm.mass_fluid / s.rho[b];
    out.fraction += wvol;
    wp += wvol * prm.eos.pressure(s.rho[b]);
    wv[0] += wvol * im.sign[0] * s.vx[b]; wv[1] += wvol * im.sign[1] * s.vy[b]; wv[2] += wvol * im.sign[2] * s.vz[b];
  });
  // Below a fluid fraction of 0.1 the point is dry: pressure 0 rather than a lone particle's value.
  if (out.fraction >= 0.1) {
    out.pressure = wp / out.fraction;
    for (int a = 0; a < 3; ++a) out.velocity[a] = wv[a] / out.fraction;
  }
  return out;
}

double water_level(const FluidField& field, double x, double y, double z_min, double z_max, double spacing) {
  const int n = std::max(1, int(std::ceil((z_max - z_min) / spacing)));
  bool wet_seen = false;
  double prev_f = 0, prev_z = z_min;
  for (int i = 0; i <= n; ++i) {
    const double z = std::min(z_min + i * spacing, z_max);
    const double p[3] = {x, y, z};
    const double f = sample_point(field, p).fraction;
    if (f >= 0.5) {
      wet_seen = true;
    } else if (wet_seen) {
      // Linear interpolation of the 0.5 crossing between the last wet and this dry sample.
      return prev_z + (prev_f - 0.5) / (prev_f - f) * (z - prev_z);
    }
    prev_f = f;
    prev_z = z;
  }
  return wet_seen ? z_max : z_min;
}

std::vector<double> floor_particles_x(const Simulation& sim, double z_floor, double band) {
  const ParticleStore& s = sim.particles();
  std::vector<double> xs;
  for (std::size_t i = s.fluid_begin(); i < s.size(); ++i)
    if (s.z[i] < z_floor + band && !s.is_ghost(i)) xs.push_back(s.x[i]);
  return xs;
}

double surge_front(const Simulation& sim, double z_floor, double band, double max_gap) {
  return surge_front(floor_particles_x(sim, z_floor, band), max_gap);
}

double surge_front(std::vector<double> xs, double max_gap) {
  if (xs.empty()) return 0;
  std::sort(xs.begin(), xs.end());
  double front = xs.front();
  for (double x : xs) {
    if (x - front > max_gap) break;
    front = x;
  }
  return front;
}

std::vector<std::unique_ptr<Gauge>> make_gauges(const std::vector<GaugeSpec>& specs, const GaugeFrame& f) {
  std::vector<std::unique_ptr<Gauge>> out;
  for (const auto& g : specs) {
    switch (g.kind) {
    case GaugeKind::pressure:
      out.push_back(std::make_unique<PressureGauge>(g, f.dp));
      break;
    case GaugeKind::level: {
      const double z0 = g.z_min_set ? g.z_min : f.fluid_z_floor;
      const double z1 = g.z_max_set ? g.z_max : f.domain_top;
      const double sp = g.spacing > 0 ? g.spacing : 0.5 * f.dp;
      out.push_back(std::make_unique<LevelGauge>(g, z0, z1, sp));
      break;
    }
    case GaugeKind::front:
      out.push_back(std::make_unique<FrontGauge>(g, g.x_origin_set ? g.x_origin : f.fluid_x_min, f.fluid_z_floor,
                                                 0.5 * f.fluid_height, 3.0 * f.dp));
      break;
    case GaugeKind::max_velocity:
      out.push_back(std::make_unique<MaxVelocityGauge>(g));
      break;
    case GaugeKind::velocity:
      out.push_back(std::make_unique<VelocityGauge>(g));
      break;
    }
  }
  return out;
}

} // namespace froude
