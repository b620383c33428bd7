#pragma once
// Gauges: quantities sampled from the particles at their own interval, each written to
// gauges/NAME.csv as time_s plus one value column (SI units).
#include <memory>
#include <string>
#include <vector>

#include "froude/setup/case_builder.hpp"
#include "froude/setup/case_config.hpp"
#include "froude/solver/simulation.hpp"

namespace froude {

class Gauge {
public:
  Gauge(std::string name, std::string column, double interval)
      : name_(std::move(name)), column_(std::move(column)), interval_(interval) {}
  virtual ~Gauge() = default;
  virtual double sample(const Simulation& sim) const = 0;
  const std::string& name() const { return name_; }
  const std::string& column() const { return column_; }
  double interval() const { return interval_; }

private:
  std::string name_, column_;
  double interval_;
};

std::vector<std::unique_ptr<Gauge>> make_gauges(const CaseConfig& c, const BuiltCase& b);

// Kernel-interpolated fluid quantities at a point (also used by tests and tools).
struct PointSample {
  double fraction = 0;    // sum_b W V_b over fluid particles
  double pressure = 0;    // Shepard-normalised pressure (Pa), 0 where dry
  double velocity[3] = {0, 0, 0};
};
PointSample sample_point(const Simulation& sim, const double p[3]);

// Highest z on the vertical line (x, y) where the fluid fraction reaches 0.5, following the water
// column up from z_min (splashes separated from it by a dry gap are ignored); z_min where dry.
double water_level(const Simulation& sim, double x, double y, double z_min, double z_max, double spacing);

// Largest x of fluid particles connected to the water body along the floor (z below z_floor +
// band, gaps of at most max_gap), starting from the lowest x.
double surge_front(const Simulation& sim, double z_floor, double band, double max_gap);

} // namespace froude
