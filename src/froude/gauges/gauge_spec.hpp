#pragma once
// What a case asks a gauge to measure (read by setup/case_reader), and the case-derived values
// the gauges fall back on when a key is not given.
#include <string>

namespace froude {

enum class GaugeKind { pressure, level, front, max_velocity, velocity };

struct GaugeSpec {
  std::string name;
  GaugeKind kind = GaugeKind::pressure;
  double point[3] = {0, 0, 0};  // pressure, velocity: sample point; level: x (and y) of the vertical line
  double normal[3] = {0, 0, 0}; // pressure: unit normal into the fluid when the point is on a wall
  double offset = -1;           // pressure: distance along normal (m); < 0 means dp
  double z_min = 0, z_max = 0;  // level: extent of the line (derived when not given)
  bool z_min_set = false, z_max_set = false;
  double spacing = -1;          // level: sample spacing (m); < 0 means dp / 2
  double x_origin = 0;          // front: reported x is measured from here
  bool x_origin_set = false;
  int component = 0;            // velocity: 0, 1, 2 for x, y, z
  double interval = 0;          // sampling interval (s); 0 = every step
};

// The case's scale and fluid extent, for the gauges' defaults (level line, front origin).
struct GaugeFrame {
  double dp = 0;
  double fluid_x_min = 0, fluid_z_floor = 0, fluid_height = 0;
  double domain_top = 0; // the domain's top (level lines end there by default)
};

} // namespace froude
