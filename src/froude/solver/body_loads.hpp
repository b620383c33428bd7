#pragma once
// The fluid load on a floating body split the way a resistance report needs it: the pressure
// part and the viscous part of the force (the same pair terms the step uses, evaluated over the
// body's particles and their fluid neighbours), and the wetted footprint: the body's surface
// samples (SurfaceSample, built from its mesh or box) on which the fluid carries pressure, with
// the pressure integral over them, -sum p n dA, beside the particle force as a check.
// Computed on demand at output times, never inside the step, so the step's speed is unchanged.
#include <cstddef>
#include <functional>
#include <limits>

#include "froude/solver/simulation.hpp"

namespace froude {

struct BodyLoads {
  double pressure[3] = {0, 0, 0}; // N (2-D: per metre of span), world axes
  double viscous[3] = {0, 0, 0};
  double surface_force[3] = {0, 0, 0}; // N: -sum p n dA over the wetted samples (3-D; 0 in 2-D), world axes
  std::size_t wetted_particles = 0; // body particles with fluid within their support
  double wetted_area = 0;           // m^2: area of the wetted surface samples (3-D; 0 in 2-D)
  double wetted_length = 0;         // m: extent of the wetted samples along the body's initial x axis
  // That extent's ends (body axes; min > max when nothing is wet): what ranks combine.
  double wetted_min = std::numeric_limits<double>::max(), wetted_max = -std::numeric_limits<double>::max();
};

// The wetted footprint: a surface point is wetted where the fluid carries pressure onto it, read
// from the fluid around it, not from how close the nearest particle is (a boundary cushion keeps
// the fluid 1-2 dp off a DBC hull at speed, yet it presses on the hull through it). Its pressure
// is the Shepard mean of each neighbour's pressure carried to the point (sph::carried_pressure:
// p_j + rho_j g . (r - r_j), exact in still water), and the point is wetted where that is above
// zero and the fluid fills at least kFootprintFraction of its kernel support (the support's
// filled fraction, sum W V: 0.5 for fluid in contact with a flat surface, 0.31 with the first row
// one dp off, 0.07 at two dp, 0.003 at three, Wendland h = 2 dp). The tow's surface analysis and
// the loads use this one criterion.
constexpr double kFootprintFraction = 0.05;
struct FootprintSum {
  double fraction = 0, weighted_pressure = 0;
  void add(double w_volume, double carried) {
    fraction += w_volume;
    weighted_pressure += w_volume * carried;
  }
  double pressure() const { return fraction > 0 ? weighted_pressure / fraction : 0.0; }
  bool wet() const { return fraction >= kFootprintFraction && pressure() > 0; }
};

// `owns` (a partitioned run's sub-domain): the surface points this rank samples; its ghosts never
// count. The ranks' loads then add up to the body's (run/across_ranks.hpp).
using PointFilter = std::function<bool(const double p[3])>;
BodyLoads body_loads(const Simulation& sim, std::size_t body, const PointFilter& owns = {});

} // namespace froude
