#include "froude/towtank/tow_equilibrium.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "froude/io/atomic_file.hpp"

namespace froude {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = M_PI / 180;

struct Tolerance {
  double lift, moment;
};
Tolerance tolerance(const TowConfig& c, const TowHullModel& hull) {
  const double w = c.hull.mass * gravity_of(c);
  return {kEquilibriumLift * w, kEquilibriumMoment * w * hull.loa};
}

// A point's residuals in units of their tolerances (1: at the tolerance).
double scaled_residual(const Tolerance& tol, const EquilibriumPoint& q) {
  return std::hypot(q.lift_residual / tol.lift, q.moment_residual / tol.moment);
}

// The CoG's height of a placement (world z).
double cog_height(const TowConfig& c, const TowHullModel& hull, const TankLayout& tank, const TowRun& r) {
  return place_hull(c, hull, tank, r).cog[2];
}

} // namespace

EquilibriumPoint equilibrium_point(const TowConfig& c, const TowHullModel& hull, const TankLayout& tank,
                                   const ResistanceResult& r) {
  EquilibriumPoint p;
  p.heave = r.run.heave;
  p.trim = r.run.trim;
  const double w = c.hull.mass * gravity_of(c);
  const HullPlacement pl = place_hull(c, hull, tank, r.run);
  p.lift_residual = r.lift.mean - w;
  // The weight at the CoG about the towing point: (r_cog - r_tp) x (0, 0, -W), y component.
  p.moment_residual = r.pitch_moment_towing_point.mean + (pl.cog[0] - pl.towing_point[0]) * w;
  const Tolerance tol = tolerance(c, hull);
  p.converged = std::fabs(p.lift_residual) <= tol.lift && std::fabs(p.moment_residual) <= tol.moment;
  return p;
}

std::array<double, 2> next_attitude(const TowConfig& c, const TowHullModel& hull, const TankLayout& tank,
                                    const TowRun& base, const std::vector<EquilibriumPoint>& h) {
  if (h.empty()) {
    // Savitsky's running attitude (or the static float): the placement of an unheld run.
    TowRun still = base; // held at the static float: the CoG's height heave is measured from
    still.held = true;
    still.trim = hull.hydro.trim;
    still.heave = 0;
    const double z0 = cog_height(c, hull, tank, still);
    TowRun start = base;
    start.held = false;
    const HullPlacement pl = place_hull(c, hull, tank, start);
    return {pl.cog[2] - z0, pl.trim};
  }
  // The heave probe goes the way the lift asks (up with lift to spare).
  const double dh = (h[0].lift_residual >= 0 ? 1 : -1) * kProbeHeaveDp * base.dp, dt = kProbeTrimDeg * kDeg;
  if (h.size() == 1) return {h[0].heave + dh, h[0].trim};
  if (h.size() == 2) return {h[0].heave, h[0].trim + dt};
  // The finite-difference Jacobian of the first three points, then Broyden's update along the path.
  double J[2][2] = {{(h[1].lift_residual - h[0].lift_residual) / (h[1].heave - h[0].heave),
                     (h[2].lift_residual - h[0].lift_residual) / (h[2].trim - h[0].trim)},
                    {(h[1].moment_residual - h[0].moment_residual) / (h[1].heave - h[0].heave),
                     (h[2].moment_residual - h[0].moment_residual) / (h[2].trim - h[0].trim)}};
  // Unknowns scaled to comparable sizes (heave in dp, trim in degrees) for Broyden's norm.
  const double sx[2] = {base.dp, kDeg};
  for (std::size_t i = 3; i < h.size(); ++i) {
    const double d[2] = {(h[i].heave - h[i - 1].heave) / sx[0], (h[i].trim - h[i - 1].trim) / sx[1]};
    const double dr[2] = {h[i].lift_residual - h[i - 1].lift_residual, h[i].moment_residual - h[i - 1].moment_residual};
    const double nn = d[0] * d[0] + d[1] * d[1];
    if (!(nn > 0)) continue;
    for (int a = 0; a < 2; ++a) {
      const double pred = J[a][0] * sx[0] * d[0] + J[a][1] * sx[1] * d[1];
      for (int b = 0; b < 2; ++b) J[a][b] += (dr[a] - pred) * d[b] / nn / sx[b];
    }
  }
  // Newton from the point with the smallest scaled residual so far, within a trust radius (a
  // fraction of the largest step) replayed from the history: a step that gave a new best point
  // doubles it (up to one), one that did not sets it to half that step's length. After a failed step
  // the next one is a fresh Newton step with the Jacobian Broyden has just corrected, not a
  // halving back along the failed one: at dp 0.023 m on the Fridsma under mDBC the moment's trim
  // derivative changed sign between the start and the best point, and eight halvings along the
  // first, wrong direction never left the best point.
  const Tolerance tol = tolerance(c, hull);
  auto size = [&](const EquilibriumPoint& q) { return scaled_residual(tol, q); };
  // A step's length in units of the largest one (one dp of heave, kMaxStepTrimDeg of trim).
  auto length = [&](double dh_, double dt_) {
    return std::max(std::fabs(dh_) / base.dp, std::fabs(dt_) / (kMaxStepTrimDeg * kDeg));
  };
  std::size_t from = 0;
  for (std::size_t i = 1; i < 3; ++i)
    if (size(h[i]) < size(h[from])) from = i;
  double radius = 1;
  for (std::size_t i = 3; i < h.size(); ++i) {
    if (size(h[i]) < size(h[from])) {
      radius = std::min(1.0, 2 * radius);
      from = i;
    } else {
      radius = 0.5 * length(h[i].heave - h[from].heave, h[i].trim - h[from].trim);
    }
  }
  const EquilibriumPoint& x = h[from];
  const double det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
  if (!(std::fabs(det) > 0)) return {x.heave + dh, x.trim + dt}; // no information: probe again
  const double step_h = -(J[1][1] * x.lift_residual - J[0][1] * x.moment_residual) / det;
  const double step_t = -(-J[1][0] * x.lift_residual + J[0][0] * x.moment_residual) / det;
  // Shortened as a whole to the radius, so it keeps Newton's direction: clipping each part alone
  // turned the Fridsma's first step (under mDBC, dp 0.028 m) from 8 mm down and 2 deg to a full
  // dp down and 2 deg, away from where the search then ended.
  const double scale = std::min(1.0, radius / std::max(length(step_h, step_t), 1e-300));
  return {x.heave + scale * step_h, x.trim + scale * step_t};
}

std::size_t equilibrium_row(const TowConfig& c, const TowHullModel& hull, const std::vector<EquilibriumPoint>& h) {
  const Tolerance tol = tolerance(c, hull);
  std::size_t best = 0;
  for (std::size_t i = 0; i < h.size(); ++i) {
    if (h[i].converged) return i;
    if (scaled_residual(tol, h[i]) < scaled_residual(tol, h[best])) best = i;
  }
  return best;
}

TowRun equilibrium_run(const TowConfig& c, const TowRun& base, int k, const std::array<double, 2>& attitude) {
  TowRun r = base;
  r.held = true;
  r.heave = attitude[0];
  r.trim = attitude[1];
  r.iteration = k;
  r.id = fmt::format("{}-eq{}", base.id, k);
  if (c.hull.continue_flow && k > 0) {
    r.continue_from = fmt::format("{}-eq{}", base.id, k - 1);
    r.start_time = c.time.end + (k - 1) * c.time.continued_length;
  }
  return r;
}

std::vector<ResistanceResult> equilibrium_history(const TowConfig& c, const TowHullModel& hull, const TankLayout& tank,
                                                  const TowRun& base, const std::string& runs_dir,
                                                  const HydrostaticResult* still, std::string* status) {
  std::vector<ResistanceResult> out;
  std::vector<EquilibriumPoint> points;
  if (status) status->clear();
  while (!equilibrium_done(c, points)) {
    const TowRun r = equilibrium_run(c, base, int(out.size()), next_attitude(c, hull, tank, base, points));
    const fs::path d = fs::path(runs_dir) / r.id;
    const std::string st = summary_text(io::read_file_or_empty((d / "summary.json").string()), "status");
    // A run made at another attitude (by another version of the search) is not this search's:
    // the sweep stops at it and says so (tow_pipeline's refuse_other_tow).
    if (run_folder_differs(d.string(), tank_case_text(c, hull, tank, r, kRunHullPath))) {
      if (status) *status = "made by another search (its case.yaml differs)";
      break;
    }
    if (st != "finished") {
      if (status) *status = st.empty() ? "missing" : st;
      break;
    }
    out.push_back(analyse_resistance(c, hull, tank, r, d.string(), still));
    points.push_back(equilibrium_point(c, hull, tank, out.back()));
  }
  return out;
}

bool equilibrium_done(const TowConfig& c, const std::vector<EquilibriumPoint>& h) {
  return (!h.empty() && h.back().converged) || int(h.size()) >= c.hull.max_iterations;
}

} // namespace froude
