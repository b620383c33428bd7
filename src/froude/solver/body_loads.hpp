#pragma once
// The fluid load on a floating body split the way a resistance report needs it: the pressure
// part and the viscous part of the force (the same pair terms the step uses, evaluated over the
// body's particles and their fluid neighbours), and the wetted surface: the body's surface
// samples (SurfaceSample, built from its mesh or box) with a fluid particle within wet_radius.
// Computed on demand at output times, never inside the step, so the step's speed is unchanged.
#include <cstddef>
#include <functional>
#include <limits>

#include "froude/solver/simulation.hpp"

namespace froude {

struct BodyLoads {
  double pressure[3] = {0, 0, 0}; // N (2-D: per metre of span), world axes
  double viscous[3] = {0, 0, 0};
  std::size_t wetted_particles = 0; // body particles with fluid within their support
  double wetted_area = 0;           // m^2: area of the wetted surface samples (3-D; 0 in 2-D)
  double wetted_length = 0;         // m: extent of the wetted samples along the body's initial x axis
  // That extent's ends (body axes; min > max when nothing is wet): what ranks combine.
  double wetted_min = std::numeric_limits<double>::max(), wetted_max = -std::numeric_limits<double>::max();
};

// Fluid within this distance of a surface sample wets it. DBC keeps the fluid about one dp off the
// body particles, which lie one dp or more inside the surface, so the first fluid row stands 1 to
// 1.25 dp off the surface: at 1.0 dp most of a floating hull's bottom reads dry. Calibrated on the
// demo hull at rest against its mesh wetted surface (docs/validation.md): 1.25 dp gives -5 % at
// dp = 0.02 m and +8 % at 0.04 m; 1.5 dp gave +10 % and +26 %.
constexpr double kWetRadiusOverDp = 1.25;
// With mDBC the fluid stands dp/2 off the surface (its particles fill the lattice up to the
// interface): under a wetted patch every sample, dp/2 apart, has a fluid particle within
// sqrt(2) dp/2 = 0.71 dp; 1.0 dp leaves room for disorder but reads a layer a whole dp off dry.
constexpr double kWetRadiusOverDpMdbc = 1.0;
inline double wet_radius_over_dp(BoundaryModel b) {
  return b == BoundaryModel::mdbc ? kWetRadiusOverDpMdbc : kWetRadiusOverDp;
}

// `owns` (a partitioned run's sub-domain): the surface points this rank samples; its ghosts never
// count. The ranks' loads then add up to the body's (run/across_ranks.hpp).
using PointFilter = std::function<bool(const double p[3])>;
BodyLoads body_loads(const Simulation& sim, std::size_t body, const PointFilter& owns = {});

} // namespace froude
