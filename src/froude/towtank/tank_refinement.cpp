#include "froude/towtank/tank_refinement.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "froude/io/input_error.hpp"

namespace froude {

LevelSpacing level_spacing(const TowConfig& c, double dp) {
  LevelSpacing s;
  const double hr = tow_h_over_dp(c);
  s.fine = dp;
  s.coarse = c.tank.refinement.ratio * dp;
  s.coarse_support = 2 * hr * s.coarse; // Wendland and the cubic spline: 2h
  // level_builder's shell: the fine support and one fine dp, in whole coarse dp.
  s.shell = std::ceil((2 * hr * dp + dp) / s.coarse - 1e-9) * s.coarse;
  // The body's depth level_builder asks (coarse support and dp) and one coarse dp for its motion.
  s.clearance = s.coarse_support + 2 * s.coarse;
  return s;
}

std::vector<double> tow_spacings(const TowConfig& c) {
  std::vector<double> v = c.resolutions;
  if (c.tank.refinement.on)
    for (double dp : c.resolutions) v.push_back(c.tank.refinement.ratio * dp);
  return v;
}

double refined_bow_room(const TowConfig& c, const TowHullModel& hull) {
  if (!c.tank.refinement.on) return 0;
  const LevelSpacing s = level_spacing(c, *std::max_element(c.resolutions.begin(), c.resolutions.end()));
  // The box's upstream face a shell and a coarse dp clear of the inlet's buffer (x < 0).
  return s.shell + s.coarse + std::max(c.tank.refinement.ahead_loa * hull.loa, s.clearance);
}

RefinementBox refinement_box(const TowConfig& c, const TowHullModel& hull, const TankLayout& tank, const TowRun& run,
                             const HullPlacement& pl, const double domain_lo[3], const double domain_hi[3]) {
  const TowRefinement& f = c.tank.refinement;
  const LevelSpacing s = level_spacing(c, run.dp);
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (const auto& v : hull.mesh.vertices) {
    double w[3];
    pl.to_world(v.data(), w);
    for (int a = 0; a < 3; ++a) { lo[a] = std::min(lo[a], w[a]); hi[a] = std::max(hi[a], w[a]); }
  }
  RefinementBox b;
  const double at_least = s.clearance;
  b.min[0] = lo[0] - std::max(f.ahead_loa * hull.loa, at_least);
  b.max[0] = hi[0] + std::max(f.behind_loa * hull.loa, at_least);
  const double side = std::max(f.outboard_beams * hull.max_beam, at_least);
  b.min[1] = lo[1] - side;
  b.max[1] = hi[1] + side;
  b.min[2] = lo[2] - std::max(f.below_drafts * hull.hydro.draft, at_least);
  b.max[2] = hi[2] + std::max(f.above_loa * hull.loa, at_least);
  const double room = s.shell + s.coarse_support + s.coarse; // between a face and the domain's
  if (run.kind == TowRunKind::resistance) {
    // Clear of the inlet's and the outlet's buffers by a shell and a coarse dp.
    const double x_min = s.shell + s.coarse, x_max = tank.length - s.shell - s.coarse;
    if (b.min[0] < x_min)
      throw InputError(fmt::format("{}: key 'tank.refinement': the fine box ahead of the bow reaches {:.4g} m past the "
                                   "inlet's clearance; give tank.bow_to_inlet at least {:.4g} m",
                                   c.file, x_min - b.min[0], refined_bow_room(c, hull)));
    if (b.max[0] > x_max) {
      b.notes.push_back(fmt::format("the fine box ends {:.4g} m behind the transom, not {:.4g} m (the outlet's clearance)",
                                    x_max - hi[0], b.max[0] - hi[0]));
      b.max[0] = x_max;
    }
  }
  // Across y: through a mirror face it reaches; to both faces where it would come within the
  // room of either (a half tank's side wall, or the whole tank's periodic seam). The hydrostatic
  // tank's periodic x the same way.
  const auto span = [&](int a) {
    const double wide = 1e3 * (domain_hi[a] - domain_lo[a]);
    b.min[a] = domain_lo[a] - wide;
    b.max[a] = domain_hi[a] + wide;
  };
  if (c.tank.symmetry) {
    b.min[1] = domain_lo[1] - 1e3 * (domain_hi[1] - domain_lo[1]);
    if (b.max[1] > domain_hi[1] - room) span(1);
  } else if (b.min[1] < domain_lo[1] + room || b.max[1] > domain_hi[1] - room) {
    span(1);
  }
  if (run.kind == TowRunKind::hydrostatic && (b.min[0] < domain_lo[0] + room || b.max[0] > domain_hi[0] - room)) span(0);
  // Down through the floor where the water under the box would be thinner than the room (the fine
  // level then has its own floor), the domain below it grown to hold the shell and support.
  if (b.min[2] < room) b.min[2] = domain_lo[2] - s.coarse;
  b.domain_z_lo = std::min(domain_lo[2], b.min[2] - room);
  b.domain_z_hi = std::max(domain_hi[2], b.max[2] + room);
  return b;
}

} // namespace froude
