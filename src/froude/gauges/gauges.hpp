#pragma once
// Gauges: quantities sampled from the particles at their own interval, each written to
// gauges/NAME.csv as time_s plus one value column (SI units).
#include <memory>
#include <string>
#include <vector>

#include "froude/boundaries/fluid_sampling.hpp"
#include "froude/gauges/gauge_spec.hpp"
#include "froude/solver/simulation.hpp"

namespace froude {

// How a partitioned run makes one sample of a gauge from its ranks' parts: `point`, the rank whose
// slab holds anchor_x() samples (its ghosts give it every neighbour); `maximum`, the largest of
// every rank's sample; `gathered`, every rank's contribution() combined by combine().
enum class GaugeScope { point, maximum, gathered };

class Gauge {
public:
  Gauge(std::string name, std::string column, double interval)
      : name_(std::move(name)), column_(std::move(column)), interval_(interval) {}
  virtual ~Gauge() = default;
  virtual double sample(const Simulation& sim) const = 0;
  virtual GaugeScope scope() const { return GaugeScope::point; }
  virtual double anchor_x() const { return 0; }
  virtual std::vector<double> contribution(const Simulation&) const { return {}; }
  virtual double combine(std::vector<double>) const { return 0; }
  // Where a point-scope gauge reads, for a refined run, which reads it on the finest level there
  // (levels/refined_gauges.hpp): a level gauge gives its line's x and y and z NaN (its surface
  // places it); false where it has no point.
  virtual bool anchor(double p[3]) const { (void)p; return false; }
  const std::string& name() const { return name_; }
  const std::string& column() const { return column_; }
  double interval() const { return interval_; }

private:
  std::string name_, column_;
  double interval_;
};

std::vector<std::unique_ptr<Gauge>> make_gauges(const std::vector<GaugeSpec>& specs, const GaugeFrame& f);

// The fluid of a Simulation for point sampling (boundaries/fluid_sampling.hpp).
inline FluidField fluid_field(const Simulation& sim) {
  return {sim.particles(), sim.grid(), sim.fluid_cells(), sim.params()};
}
inline PointSample sample_point(const Simulation& sim, const double p[3]) { return sample_point(fluid_field(sim), p); }
inline double water_level(const Simulation& sim, double x, double y, double z_min, double z_max, double spacing) {
  return water_level(fluid_field(sim), x, y, z_min, z_max, spacing);
}

// Largest x of fluid particles (not a refinement level's buffer or passive ones) connected to the water body along the floor (z below z_floor +
// band, gaps of at most max_gap), starting from the lowest x.
double surge_front(const Simulation& sim, double z_floor, double band, double max_gap);
// The same from the x of the particles near the floor (any order; repeats change nothing).
double surge_front(std::vector<double> xs, double max_gap);
std::vector<double> floor_particles_x(const Simulation& sim, double z_floor, double band);

} // namespace froude
