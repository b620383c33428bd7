#include "froude/towtank/tank_case.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <utility>

#include "froude/io/atomic_file.hpp"
#include "froude/io/input_error.hpp"
#include "froude/setup/case_reader.hpp"
#include "froude/towtank/tank_refinement.hpp"

namespace froude {
namespace {

constexpr double kDeg = M_PI / 180;

// The smallest length that is a whole number of every dp (to 1e-7 relative), searched up to `limit`
// (a refined tow's coarse levels' dp too).
double common_unit(const TowConfig& c, double limit) {
  const std::vector<double> spacings = tow_spacings(c);
  const double finest = *std::min_element(spacings.begin(), spacings.end());
  for (long k = 1; k * finest <= limit; ++k) {
    const double q = double(k) * finest;
    bool whole = true;
    for (double dp : spacings) {
      const double n = q / dp;
      whole = whole && std::fabs(n - std::round(n)) < 1e-7 * n;
    }
    if (whole) return q;
  }
  throw InputError(fmt::format("{}: key 'resolutions': the spacings {} have no common multiple below {:.4g} m, so no tank "
                               "width holds a whole number of each (periodic side walls need that); choose spacings "
                               "such as 0.012, 0.009, 0.006",
                               c.file, fmt::join(spacings, ", "), limit));
}

double rounded(double target, double unit) { return std::max(unit, std::round(target / unit) * unit); }

std::string pt(const double* p) { return fmt::format("[{:.10g}, {:.10g}, {:.10g}]", p[0], p[1], p[2]); }

// The physics section: the tow tank's defaults, then the tow file's overrides over them.
YAML::Node physics_node(const TowConfig& c, double speed) {
  YAML::Node p(YAML::NodeType::Map);
  p["kernel"] = "wendland";
  // h = 2 dp, the seed's; against 1.5 the Fridsma at dp 0.019 m, 4.49 m/s trimmed 1.89 deg instead
  // of 3.70 (Savitsky 4.44) with 80 times the resistance's scatter (docs/validation.md).
  p["h_over_dp"] = 2.0;
  p["alpha"] = 0.01;
  p["density_diffusion"] = "fourtakas";
  p["delta"] = 0.1;
  p["coefsound"] = c.tank.coefsound;
  p["reference_speed"] = speed;
  p["cfl"] = 0.2;
  p["hydrostatic_walls"] = true;
  p["boundary"] = kTowDefaultBoundary;
  if (c.physics && c.physics.IsMap())
    for (const auto& kv : c.physics) {
      const std::string k = kv.first.as<std::string>();
      if (k == "coefh") p.remove("h_over_dp");
      p[k] = kv.second;
    }
  // Under mDBC the tow clones the ghost's density along its measured gradient: on the Fridsma hull
  // at 4.49 m/s, dp 0.019 m, the hydrostatic clone's particles carried 66 N of lift where the
  // fluid's pressure at the surface said 90 N, and the hull trimmed 1.26 deg under Savitsky's; the
  // gradient clone brought the two within 16 % and the trim to 0.90 deg under (docs/validation.md).
  // And its boundaries hold no tension: with the case's floor (-1 atm) the Fridsma at 5.99 m/s
  // took suction along its forebody from the spray sheet's particles in tension, pitched bow down
  // and dived through the tank floor within 1.4 s; floored at ambient it runs (docs/validation.md).
  // The dry particles' velocity is the case default (fluid), written out so that a run folder made
  // before that default (the dry particles at the hull's velocity) reads as another tow's.
  if (tow_uses_mdbc(c)) {
    const YAML::Node& given = p; // reads that add no keys
    if (!given["mdbc_clone"]) p["mdbc_clone"] = "gradient";
    if (!given["mdbc_pressure_floor"]) p["mdbc_pressure_floor"] = 0.0;
    if (!given["mdbc_dry_velocity"]) p["mdbc_dry_velocity"] = "fluid";
  }
  return p;
}

std::string physics_text(const TowConfig& c, double speed) {
  YAML::Emitter e;
  e.SetDoublePrecision(10);
  e << YAML::Flow << physics_node(c, speed);
  return e.c_str();
}

} // namespace

CaseConfig tow_case_physics(const TowConfig& c) { return read_case_physics(physics_node(c, 0), c.file, 3, 1.0); }

double gravity_of(const TowConfig& c) {
  const CaseConfig p = tow_case_physics(c);
  if (p.gravity[2] < 0 && p.gravity[0] == 0 && p.gravity[1] == 0) return -p.gravity[2];
  throw InputError(fmt::format("{}: key 'physics.gravity': a towing tank needs vertical gravity [0, 0, -g]", c.file));
}

double tow_h_over_dp(const TowConfig& c) { return tow_case_physics(c).smoothing_length(); }

CaseConfig run_case_frame(const std::string& run_dir) {
  return read_case_frame((std::filesystem::path(run_dir) / "case.yaml").string());
}

void HullPlacement::to_hull(const double w[3], double out[3], bool vector) const {
  const double d[3] = {w[0] - (vector ? 0 : origin[0]), w[1] - (vector ? 0 : origin[1]), w[2] - (vector ? 0 : origin[2])};
  const double cs = std::cos(trim), sn = std::sin(trim);
  const double q[3] = {cs * d[0] - sn * d[2], d[1], sn * d[0] + cs * d[2]};
  out[0] = -q[0]; // Rz(pi) undone
  out[1] = -q[1];
  out[2] = q[2];
}

void HullPlacement::to_world(const double p[3], double out[3]) const {
  const double q[3] = {-p[0], -p[1], p[2]}; // Rz(pi)
  const double cs = std::cos(trim), sn = std::sin(trim);
  out[0] = origin[0] + cs * q[0] + sn * q[2];
  out[1] = origin[1] + q[1];
  out[2] = origin[2] - sn * q[0] + cs * q[2];
}

TankLayout layout_tank(const TowConfig& c, const TowHullModel& hull) {
  TankLayout t;
  const double width_target = c.tank.width ? *c.tank.width : c.tank.width_beams * hull.bwl;
  t.unit = common_unit(c, 0.34 * width_target);
  // The centre plane y = W/2 a whole number of every dp too: with symmetry it is a domain face,
  // and without, the whole tank is then the exact mirror twin of the half (same particles).
  t.width = rounded(width_target, 2 * t.unit);
  const double length_target = c.tank.length ? *c.tank.length : c.tank.length_loa * hull.loa;
  t.length = rounded(length_target, t.unit);
  const double depth_target = c.tank.depth ? *c.tank.depth : c.tank.depth_drafts * hull.hydro.draft;
  t.depth = std::max(t.unit, std::ceil(depth_target / t.unit - 1e-9) * t.unit);
  t.hydrostatic_length = rounded(2.0 * hull.loa, t.unit);
  t.bow_x = c.tank.bow_to_inlet ? *c.tank.bow_to_inlet : c.tank.bow_to_inlet_loa * hull.loa;
  // A refined tank's fine box ahead of the bow needs room from the inlet.
  const double room = refined_bow_room(c, hull);
  if (!c.tank.bow_to_inlet && t.bow_x < room) {
    t.notes.push_back(fmt::format("the bow {:.6g} m behind the inlet, not {:.6g} m: room for the fine box ahead of it "
                                  "(tank.refinement)", std::ceil(room / t.unit - 1e-9) * t.unit, t.bow_x));
    t.bow_x = std::ceil(room / t.unit - 1e-9) * t.unit;
  }
  const auto note = [&](const char* what, double target, double got) {
    if (std::fabs(target - got) > 1e-12)
      t.notes.push_back(fmt::format("tank {} {:.6g} m rounded to {:.6g} m (a whole number of every dp: {:.6g} m units)",
                                    what, target, got, t.unit));
  };
  note("width", width_target, t.width);
  note("length", length_target, t.length);
  note("depth", depth_target, t.depth);
  if (t.bow_x + hull.loa >= t.length)
    throw InputError(fmt::format("{}: key 'tank': the hull ({:.4g} m, bow {:.4g} m behind the inlet) does not fit the tank's "
                                 "{:.4g} m length", c.file, hull.loa, t.bow_x, t.length));
  if (hull.max_beam >= t.width)
    throw InputError(fmt::format("{}: key 'tank.width': the tank ({:.4g} m) must be wider than the hull ({:.4g} m)", c.file,
                                 t.width, hull.max_beam));
  return t;
}

std::vector<double> sweep_speeds(const TowConfig& c, const TowHullModel& hull) {
  if (!c.speeds.empty()) return c.speeds;
  std::vector<double> v;
  for (double fr : c.froude_numbers) v.push_back(fr * std::sqrt(gravity_of(c) * hull.lwl));
  return v;
}

std::vector<TowRun> sweep_runs(const TowConfig& c, const TowHullModel& hull) {
  std::vector<TowRun> runs;
  for (double dp : c.resolutions)
    runs.push_back({TowRunKind::hydrostatic, 0.0, dp, fmt::format("hydrostatic-dp{:.6g}", dp)});
  for (double dp : c.resolutions)
    for (double v : sweep_speeds(c, hull)) {
      TowRun r{TowRunKind::resistance, v, dp, fmt::format("V{:.4f}-dp{:.6g}", v, dp)};
      if (c.hull.mode == HullMode::captive && !c.hull.captive_savitsky) {
        r.held = true;
        r.trim = c.hull.captive_trim;
        r.heave = c.hull.captive_heave;
      }
      runs.push_back(r);
    }
  return runs;
}

// The hull's extent along x in the world for a placement (its origin's x included).
std::pair<double, double> world_x_extent(const HullPlacement& p, const TowHullModel& hull) {
  double lo = std::numeric_limits<double>::max(), hi = -lo;
  for (const auto& v : hull.mesh.vertices) {
    double w[3];
    p.to_world(v.data(), w);
    lo = std::min(lo, w[0]);
    hi = std::max(hi, w[0]);
  }
  return {lo, hi};
}

SavitskyPoint tow_savitsky(const TowConfig& c, const TowHullModel& hull, double speed) {
  SavitskyInput in;
  in.beam = hull.savitsky_beam;
  in.mass = c.hull.mass;
  in.lcg = c.hull.cog[0];
  in.vcg = c.hull.cog[2];
  in.deadrise_deg = hull.deadrise / kDeg;
  in.rho = tow_case_physics(c).rho0;
  in.nu = c.nu;
  in.g = gravity_of(c);
  in.spray = true;
  return savitsky(in, speed);
}

namespace {

// The keel at the transom (hull frame): the lowest vertex within 2 % of L_OA of the aftmost one.
std::array<double, 2> transom_keel(const TowHullModel& hull) {
  double x0 = std::numeric_limits<double>::max();
  for (const auto& v : hull.mesh.vertices) x0 = std::min(x0, v[0]);
  double z = std::numeric_limits<double>::max();
  for (const auto& v : hull.mesh.vertices)
    if (v[0] <= x0 + 0.02 * hull.loa) z = std::min(z, v[2]);
  return {x0, z};
}

} // namespace

double run_end_time(const TowConfig& c, const TowRun& r) {
  if (r.kind == TowRunKind::hydrostatic) return c.time.hydrostatic_end;
  return r.continue_from.empty() ? c.time.end : r.start_time + c.time.continued_length;
}

std::array<double, 2> averaging_window(const TowConfig& c, const TowRun& r) {
  if (r.kind == TowRunKind::hydrostatic) return {c.time.hydrostatic_average_from, c.time.hydrostatic_end};
  if (r.continue_from.empty()) return {c.time.average_from, c.time.end};
  return {r.start_time + c.time.continued_average_from, run_end_time(c, r)};
}

HullPlacement place_hull(const TowConfig& c, const TowHullModel& hull, const TankLayout& tank, const TowRun& run) {
  HullPlacement p;
  p.trim = hull.hydro.trim;
  p.attitude = "the static float";
  p.origin[1] = 0.5 * tank.width;
  p.origin[2] = tank.depth - hull.hydro.waterplane_height;
  if (run.kind == TowRunKind::resistance && run.held) {
    // Held at the run's trim with the CoG `heave` above its static float.
    double cog0[3];
    p.to_world(c.hull.cog.data(), cog0);
    p.trim = run.trim;
    double cog1[3];
    p.to_world(c.hull.cog.data(), cog1);
    p.origin[2] += cog0[2] + run.heave - cog1[2];
    p.attitude = fmt::format("a captive attitude (trim {:.4g} deg, CoG {:+.4g} m above its static float)",
                             run.trim / kDeg, run.heave);
  } else if (run.kind == TowRunKind::resistance &&
             (c.hull.mode != HullMode::free || c.time.start_attitude == StartAttitude::savitsky)) {
    // Savitsky's running attitude: his trim, the keel entering the calm water L_K forward of the
    // transom (the transom's keel L_K sin(tau) deep). Where his method does not apply, the static float.
    const SavitskyPoint sp = tow_savitsky(c, hull, run.speed);
    if (std::isfinite(sp.trim_deg) && sp.warning.empty() && sp.keel_length > 0) {
      const double tau = sp.trim_deg * kDeg;
      const auto [xt, zt] = transom_keel(hull);
      p.trim = tau;
      // world z of the transom keel = origin_z + sin(tau) xt + cos(tau) zt (to_world).
      p.origin[2] = tank.depth - sp.keel_length * std::sin(tau) - std::sin(tau) * xt - std::cos(tau) * zt;
      p.attitude = fmt::format("Savitsky's running attitude (trim {:.3f} deg, keel wetted length {:.4g} m)", sp.trim_deg,
                               sp.keel_length);
    } else {
      p.attitude = fmt::format("the static float (Savitsky does not apply at {:.4g} m/s: {})", run.speed,
                               sp.warning.empty() ? std::string("no trim found") : sp.warning);
    }
  }
  const auto [lo, hi] = world_x_extent(p, hull);
  p.origin[0] = run.kind == TowRunKind::resistance ? tank.bow_x - lo : 0.5 * tank.hydrostatic_length - 0.5 * (lo + hi);
  p.to_world(c.hull.cog.data(), p.cog);
  p.to_world(hull.towing_point.data(), p.towing_point);
  return p;
}

std::string tank_case_text(const TowConfig& c, const TowHullModel& hull, const TankLayout& tank, const TowRun& run,
                           const std::string& hull_path) {
  const bool still = run.kind == TowRunKind::hydrostatic;
  const bool refined = c.tank.refinement.on;
  // A refined run's case is the tank at the coarse dp, its refinement box at the run's.
  const double dp = refined ? c.tank.refinement.ratio * run.dp : run.dp, V = still ? 0.0 : run.speed;
  const double hr = tow_h_over_dp(c);
  const int support_layers = int(std::ceil(2 * hr - 1e-9));
  const double margin = (support_layers + 5) * dp; // room behind the inlet and outlet for their buffers
  const double L = still ? tank.hydrostatic_length : tank.length, W = tank.width, d = tank.depth;
  const HullPlacement pl = place_hull(c, hull, tank, run);
  double top = -std::numeric_limits<double>::max();
  for (const auto& v : hull.mesh.vertices) {
    double w[3];
    pl.to_world(v.data(), w);
    top = std::max(top, w[2]);
  }
  double z_hi = std::max(d + c.tank.air_loa * hull.loa, top + 4 * hr * dp);
  const double x_lo = still ? 0.0 : -margin, x_hi = still ? L : L + margin;
  double z_lo = -(support_layers + 2) * dp;
  const bool half = c.tank.symmetry;
  std::optional<RefinementBox> box;
  if (refined) {
    const double lo[3] = {x_lo, half ? 0.5 * W : 0.0, z_lo}, hi[3] = {x_hi, W, z_hi};
    box = refinement_box(c, hull, tank, run, pl, lo, hi);
    z_lo = box->domain_z_lo;
    z_hi = box->domain_z_hi;
  }
  for (const double* p : {pl.cog, pl.towing_point})
    if (!(p[0] > x_lo && p[0] < x_hi && p[2] > 0 && p[2] < z_hi))
      throw InputError(fmt::format("{}: key 'hull': the CoG or towing point falls outside the tank at {} m", c.file, pt(p)));
  std::string s;
  s += fmt::format("# Generated by `froude tow` from {} ({}): {} at dp = {} m.\n", c.file, c.name,
                   still ? (c.tank.symmetry ? "the SPH hydrostatic test (still water, periodic in x, mirrored in y)"
                                            : "the SPH hydrostatic test (still water, periodic in x and y)")
                         : fmt::format("the resistance run at {:.6g} m/s", V), dp);
  s += fmt::format("# Hull: {}; bow towards the inlet (-x), static trim {:.6g} deg, draft {:.6g} m; starts at {}.\n",
                   hull.description, hull.hydro.trim / kDeg, hull.hydro.draft, pl.attitude);
  s += fmt::format("name: {}-{}\ndimensions: 3\ndp: {:.10g}\nend_time: {:.10g}\noutput_interval: {:.10g}\n", c.name, run.id,
                   dp, run_end_time(c, run), c.time.output_interval);
  // Symmetry: the half y >= W/2, mirrored at the centre plane and at the side wall (for a
  // symmetric flow the same as the periodic side walls of the whole tank); the hull is given whole.
  s += fmt::format("domain: {{min: [{:.10g}, {:.10g}, {:.10g}], max: [{:.10g}, {:.10g}, {:.10g}]}}\n", x_lo,
                   half ? 0.5 * W : 0.0, z_lo, x_hi, W, z_hi);
  s += still ? (half ? "periodic: [x]\n" : "periodic: [x, y]\n") : (half ? "" : "periodic: [y]\n");
  if (half) s += "symmetry: [ymin, ymax]\n";
  // Snapshots: the mirror images (the whole tank in ParaView) and, with snapshot_region: hull, only
  // a box of half a hull length around the hull (all the spray analysis reads).
  std::string output;
  if (half && c.tank.mirror_output) output += "mirror: true";
  if (c.time.snapshot_near_hull) {
    const auto [lo, hi] = world_x_extent(pl, hull);
    const double m = 0.5 * hull.loa, yc = 0.5 * W, yr = 0.5 * hull.max_beam + m;
    output += fmt::format("{}region: {{min: [{:.10g}, {:.10g}, {:.10g}], max: [{:.10g}, {:.10g}, {:.10g}]}}",
                          output.empty() ? "" : ", ", lo - m, std::max(0.0, yc - yr), z_lo, hi + m, std::min(W, yc + yr), z_hi);
  }
  if (!output.empty()) s += "output: {" + output + "}\n";
  s += fmt::format("physics: {}\n", physics_text(c, V));
  s += fmt::format("guard: {{density_outside_limits: {}, dt_below_min: {}}}\n",
                   c.guard.exclude_density_outliers ? "exclude" : "stop", c.guard.clamp_dt ? "clamp" : "stop");
  s += fmt::format("checkpoints: {{every: {:.10g}, every_wall_minutes: 10}}\n", c.time.checkpoint_every);
  const double floor_v = still || !c.tank.floor_moving ? 0.0 : V;
  s += "geometry:\n";
  s += fmt::format("  - wall: {{min: [{:.10g}, 0, 0], max: [{:.10g}, {:.10g}, {:.10g}], faces: [bottom], layers: {}, "
                   "velocity: [{:.10g}, 0, 0]}}\n", x_lo, x_hi, W, d, support_layers, floor_v);
  s += fmt::format("  - fluid: {{min: [0, 0, 0], max: [{:.10g}, {:.10g}, {:.10g}], velocity: [{:.10g}, 0, 0]}}\n", L, W, d, V);
  const auto& k = hull.gyration;
  s += "bodies:\n  - name: hull\n";
  s += fmt::format("    mesh: {}\n    transform:\n      - rotate: {{axis: z, angle_deg: 180, point: [0, 0, 0]}}\n"
                   "      - rotate: {{axis: y, angle_deg: {:.10g}, point: [0, 0, 0]}}\n      - translate: {}\n",
                   hull_path, pl.trim / kDeg, pt(pl.origin));
  s += fmt::format("    fill: surface\n    layers: {}\n    layout: {}\n    mass: {:.10g}\n    cog: {}\n"
                   "    gyration: [{:.10g}, {:.10g}, {:.10g}]\n",
                   support_layers, c.hull.conforming_particles ? "conforming" : "lattice", c.hull.mass, pt(pl.cog),
                   k[0], k[1], k[2]);
  // Made for one side and mirrored: the half tank's hull and the whole tank's hold the same particles.
  if (c.hull.conforming_particles && hull.symmetric) s += "    symmetric_about: y\n";
  s += fmt::format("joints:\n  - {{name: rig, type: slider_hinge, body: hull, point: {}}}\n", pt(pl.towing_point));
  // A captive hull is held for the whole run (and beyond its end: never released).
  const bool captive = hull_held(c.hull.mode, run);
  s += fmt::format("floating: {{hold: {:.10g}, ramp: {:.10g}, output_interval: {:.10g}}}\n",
                   captive ? 2 * run_end_time(c, run) : c.time.hold, c.time.release_ramp, c.time.body_output_interval);
  if (box) {
    s += fmt::format("# The fine level: dp {:.6g} m in the box round the hull (tank.refinement){}{}.\n", run.dp,
                     box->notes.empty() ? "" : "; ", fmt::join(box->notes, "; "));
    s += fmt::format("refinement:\n  - {{min: {}, max: {}, ratio: {}}}\n", pt(box->min), pt(box->max),
                     c.tank.refinement.ratio);
  }
  // An equilibrium search's later run: the previous run's flow, the hull at this run's attitude.
  if (!run.continue_from.empty()) s += fmt::format("continue_from: ../{}\n", run.continue_from);
  if (still) return s;
  s += "open_boundaries:\n";
  s += fmt::format("  - {{name: inlet, point: [0, 0, 0], direction: [1, 0, 0], velocity: {{type: fixed, value: {:.10g}, "
                   "ramp_time: {:.10g}}}, density: hydrostatic, level: {{type: fixed, z: {:.10g}}}}}\n",
                   V, c.tank.inlet_ramp, d);
  s += fmt::format("  - {{name: outlet, point: [{:.10g}, 0, 0], direction: [-1, 0, 0], velocity: extrapolated, "
                   "density: extrapolated, level: extrapolated}}\n", L);
  const double xs = tank.bow_x + 0.5 * hull.loa, xw = std::min(tank.bow_x + 1.3 * hull.loa, L - margin);
  s += "gauges:\n";
  s += fmt::format("  - {{name: h_ahead, type: level, position: [{:.10g}, {:.10g}], interval: 0.01}}\n", 0.5 * tank.bow_x, 0.5 * W);
  s += fmt::format("  - {{name: h_side, type: level, position: [{:.10g}, {:.10g}], interval: 0.01}}\n", xs,
                   0.5 * W + std::min(hull.max_beam, 0.45 * W));
  s += fmt::format("  - {{name: h_wake, type: level, position: [{:.10g}, {:.10g}], interval: 0.01}}\n", xw, 0.5 * W);
  return s;
}

bool run_folder_differs(const std::string& run_dir, const std::string& text) {
  const std::string old = io::read_file_or_empty(run_dir + "/case.yaml");
  return !old.empty() && old != text;
}

} // namespace froude
