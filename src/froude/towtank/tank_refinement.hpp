#pragma once
// The fine level of a refined towing tank (tank.refinement, docs/towing-tank.md): the box round
// the hull that the run's case gives as its `refinement` key, sized from the hull's extent at its
// start attitude and the tow's margins, and the room the tank needs around it (the coarse level's
// kernel support and the fine level's buffer shell between the box and the inlet, the outlet, the
// floor and the top of the domain).
#include <string>
#include <vector>

#include "froude/towtank/tank_case.hpp"

namespace froude {

// The lengths a refined run of fine spacing dp works with (m).
struct LevelSpacing {
  double fine = 0, coarse = 0; // dp of the fine level (the tow's resolution) and of the tank
  double coarse_support = 0;   // the coarse level's kernel support
  double shell = 0;            // the fine level's buffer shell (level_builder's rule)
  double clearance = 0;        // the least distance from the box's faces to the hull
};
LevelSpacing level_spacing(const TowConfig& c, double dp);

// Every spacing a tow's runs take: its resolutions and, refined, their coarse levels' too.
std::vector<double> tow_spacings(const TowConfig& c);

// How far behind the inlet the bow must be for the box ahead of it (0 without refinement).
double refined_bow_room(const TowConfig& c, const TowHullModel& hull);

struct RefinementBox {
  double min[3] = {0, 0, 0}, max[3] = {0, 0, 0}; // the case's refinement box (may reach across planes)
  double domain_z_lo = 0, domain_z_hi = 0;       // the domain's bottom and top the box needs
  std::vector<std::string> notes;                // where a margin was cut short
};

// The box of a run at fine spacing dp in a tank whose domain spans x_lo..x_hi and y_lo..y_hi, its
// inlet at x = 0 and outlet at x = tank length (a hydrostatic run: none, periodic in x).
RefinementBox refinement_box(const TowConfig& c, const TowHullModel& hull, const TankLayout& tank, const TowRun& run,
                             const HullPlacement& pl, const double domain_lo[3], const double domain_hi[3]);

} // namespace froude
