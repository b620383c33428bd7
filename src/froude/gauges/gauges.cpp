#include "froude/gauges/gauges.hpp"

#include <algorithm>
#include <cmath>


namespace froude {
namespace {

bool copy(const double from[3], double to[3]) {
  for (int a = 0; a < 3; ++a) to[a] = from[a];
  return true;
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
  bool anchor(double p[3]) const override { return copy(at_, p); }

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
  bool anchor(double p[3]) const override { return copy(at_, p); }

private:
  double at_[3];
  int component_;
};

class LevelGauge final : public Gauge {
public:
  LevelGauge(const GaugeSpec& g, double z_min, double z_max, double spacing)
      : Gauge(g.name, "z_m", g.interval), x_(g.point[0]), y_(g.point[1]), z_min_(z_min), z_max_(z_max),
        spacing_(spacing) {}
  double sample(const Simulation& sim) const override { return water_level(sim, x_, y_, z_min_, z_max_, spacing_); }
  double anchor_x() const override { return x_; }
  bool anchor(double p[3]) const override {
    p[0] = x_; p[1] = y_; p[2] = std::nan("");
    return true;
  }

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
      if (!is_level_kind(s.kind[i]))
        v2 = std::max(v2, double(s.vx[i]) * s.vx[i] + double(s.vy[i]) * s.vy[i] + double(s.vz[i]) * s.vz[i]);
    return std::sqrt(v2);
  }
  GaugeScope scope() const override { return GaugeScope::maximum; }
};

} // namespace

std::vector<double> floor_particles_x(const Simulation& sim, double z_floor, double band) {
  const ParticleStore& s = sim.particles();
  std::vector<double> xs;
  for (std::size_t i = s.fluid_begin(); i < s.size(); ++i)
    if (s.z[i] < z_floor + band && !s.is_ghost(i) && !is_level_kind(s.kind[i])) xs.push_back(s.x[i]);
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
