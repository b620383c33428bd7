// The towing tank's pieces on inputs with known answers: window statistics, the drift
// flag and the dominant period on synthetic series; the ITTC 7.5-03-01-01 grid-convergence
// formulas and Roache's GCI on solutions S(dp) = S0 + a dp^p; ITTC-57; the tow file reader; the
// tank layout (whole numbers of every dp, the hull's bow to the inlet at its static waterline);
// the deadrise rule.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include <filesystem>
#include <fstream>

#include "froude/geometry/mesh_transform.hpp"
#include "froude/io/input_error.hpp"
#include "froude/levels/level_builder.hpp"
#include "froude/setup/case_reader.hpp"
#include "froude/towtank/tank_refinement.hpp"
#include "froude/towtank/planing_hulls.hpp"
#include "froude/towtank/tank_case.hpp"
#include "froude/towtank/tow_analysis.hpp"
#include "froude/towtank/tow_equilibrium.hpp"
#include "froude/towtank/tow_statistics.hpp"
#include "froude/towtank/tow_surface.hpp"
#include "test_support.hpp"

namespace {

using namespace froude;
namespace fs = std::filesystem;

struct Series {
  std::vector<double> t, v;
};

Series sampled(double end, double dt, double (*f)(double)) {
  Series s;
  for (int i = 0; i * dt <= end + 1e-12; ++i) {
    s.t.push_back(i * dt);
    s.v.push_back(f(i * dt));
  }
  return s;
}

TEST(TowStatistics, MeanStdAndPeriodOfASine) {
  // 10 + 0.5 sin(2 pi t / 0.4) sampled every 5 ms, window 1-5 s (ten whole periods):
  // mean 10, standard deviation 0.5 / sqrt(2), period 0.4 s.
  const Series s = sampled(5.0, 0.005, [](double t) { return 10 + 0.5 * std::sin(2 * M_PI * t / 0.4); });
  const WindowStats w = window_stats(s.t, s.v, 1.0, 5.0);
  EXPECT_EQ(w.samples, 801u);
  EXPECT_NEAR(w.mean, 10.0, 1e-3);
  EXPECT_NEAR(w.std, 0.5 / std::sqrt(2.0), 1e-3);
  EXPECT_NEAR(w.period, 0.4, 0.4 * 0.01); // periodogram bin width: 1 / 4 s around 2.5 Hz
  EXPECT_NEAR(w.drift, 0.0, 1e-3);
  EXPECT_TRUE(is_steady(w));
}

TEST(TowStatistics, DriftFlagAtTwoPercent) {
  // A linear rise a t over 1-5 s: the halves' means differ by 2 a, the mean is 10 + 3 a.
  const Series slow = sampled(5.0, 0.005, [](double t) { return 10 + 0.1 * t; });  // 0.2 / 10.3 = 1.94 %
  const Series fast = sampled(5.0, 0.005, [](double t) { return 10 + 0.11 * t; }); // 0.22 / 10.33 = 2.13 %
  const WindowStats a = window_stats(slow.t, slow.v, 1.0, 5.0), b = window_stats(fast.t, fast.v, 1.0, 5.0);
  EXPECT_NEAR(a.drift, 0.2 / 10.3, 2e-4);
  EXPECT_NEAR(b.drift, 0.22 / 10.33, 2e-4);
  EXPECT_TRUE(is_steady(a));
  EXPECT_FALSE(is_steady(b));
}

TEST(TowStatistics, EmptyWindowIsNaN) {
  const Series s = sampled(1.0, 0.01, [](double t) { return t; });
  const WindowStats w = window_stats(s.t, s.v, 2.0, 3.0);
  EXPECT_EQ(w.samples, 0u);
  EXPECT_TRUE(std::isnan(w.mean));
  EXPECT_FALSE(is_steady(w));
}

// S(dp) = S0 + a dp^p on three grids: the observed order is p, the Richardson estimate recovers
// S0 (ITTC 7.5-03-01-01 sections 4.3-4.4; Celik et al. 2008 for unequal refinement ratios).
TEST(GridConvergence, MonotonicSecondOrderWithUnequalRatios) {
  const double S0 = 100, a = 2e5;
  const auto S = [&](double dp) { return S0 + a * dp * dp; };
  const GridConvergence g = grid_convergence(S(0.006), S(0.009), S(0.012), 0.006, 0.009, 0.012);
  EXPECT_EQ(g.kind, ConvergenceKind::monotonic);
  EXPECT_NEAR(g.r21, 1.5, 1e-12);
  EXPECT_NEAR(g.r32, 4.0 / 3.0, 1e-12);
  EXPECT_NEAR(g.order, 2.0, 1e-9);
  EXPECT_NEAR(g.extrapolated, S0, 1e-9);
  EXPECT_NEAR(g.correction, 1.0, 1e-9);
  // C_G = 1: U_G = [9.6 (1 - C_G)^2 + 1.1] |delta_RE| = 1.1 |S1 - S0|.
  EXPECT_NEAR(g.uncertainty, 1.1 * a * 0.006 * 0.006, 1e-9);
  // GCI_fine = 1.25 |eps21 / S1| / (r21^p - 1).
  EXPECT_NEAR(g.gci_fine, 1.25 * std::fabs((S(0.009) - S(0.006)) / S(0.006)) / (1.5 * 1.5 - 1), 1e-12);
  EXPECT_NEAR(g.ratio, (S(0.009) - S(0.006)) / (S(0.012) - S(0.009)), 1e-12);
}

TEST(GridConvergence, MonotonicOrderOneAndAHalf) {
  // Equal ratios 2: p = 1.5, C_G = (2^1.5 - 1) / (2^2 - 1), |1 - C_G| > 0.125 so
  // U_G = (2 |1 - C_G| + 1) |delta_RE|.
  const auto S = [](double dp) { return 5.0 - 40 * std::pow(dp, 1.5); };
  const GridConvergence g = grid_convergence(S(0.005), S(0.01), S(0.02), 0.005, 0.01, 0.02);
  EXPECT_EQ(g.kind, ConvergenceKind::monotonic);
  EXPECT_NEAR(g.order, 1.5, 1e-9);
  const double c = (std::pow(2.0, 1.5) - 1) / 3.0;
  EXPECT_NEAR(g.correction, c, 1e-9);
  EXPECT_NEAR(g.delta_re, S(0.005) - 5.0, 1e-9); // the fine solution's error, exactly
  EXPECT_NEAR(g.uncertainty, (2 * std::fabs(1 - c) + 1) * std::fabs(S(0.005) - 5.0), 1e-9);
}

TEST(GridConvergence, OscillatoryAndDivergent) {
  const GridConvergence o = grid_convergence(1.0, 1.1, 0.95, 0.01, 0.02, 0.04);
  EXPECT_EQ(o.kind, ConvergenceKind::oscillatory);
  EXPECT_NEAR(o.uncertainty, 0.5 * (1.1 - 0.95), 1e-12); // half the range of the three solutions
  const GridConvergence d = grid_convergence(1.0, 1.1, 1.15, 0.01, 0.02, 0.04);
  EXPECT_EQ(d.kind, ConvergenceKind::divergent);
  EXPECT_NEAR(d.ratio, 2.0, 1e-12);
  EXPECT_TRUE(std::isnan(d.uncertainty));
}

TEST(Ittc57, CorrelationLine) {
  EXPECT_NEAR(ittc57_cf(1e7), 0.075 / 25, 1e-15); // (log10 Re - 2)^2 = 25
  EXPECT_NEAR(ittc57_cf(4.5e6), 0.075 / std::pow(std::log10(4.5e6) - 2, 2), 1e-15);
}

const char* kTow = R"(name: t
hull:
  parametric: {family: prismatic, length: 0.8, beam: 0.2, deadrise: 20, bow_length: 0.2, topside: 0.1}
  mass: 3.0
  cog: [0.32, 0, 0.06]
speeds: [2.0]
resolutions: [0.012, 0.009, 0.006]
)";

TEST(TowReader, DefaultsAndOverrides) {
  const TowConfig c = parse_tow(kTow, "t.yaml", {"time.end=4", "tank.width_beams=6"});
  EXPECT_EQ(c.name, "t");
  EXPECT_EQ(c.resolutions, (std::vector<double>{0.012, 0.009, 0.006}));
  EXPECT_DOUBLE_EQ(c.time.end, 4.0);
  EXPECT_DOUBLE_EQ(c.time.average_from, 1.0);
  EXPECT_DOUBLE_EQ(c.tank.width_beams, 6.0);
  EXPECT_DOUBLE_EQ(c.hull.prismatic.deadrise, 20 * M_PI / 180);
  EXPECT_TRUE(c.tank.symmetry); // the half tank by default
  EXPECT_TRUE(c.tank.mirror_output);
  EXPECT_FALSE(parse_tow(kTow, "t.yaml", {"tank.symmetry=false"}).tank.symmetry);
}

TEST(TowReader, BadInputNamesTheKey) {
  const auto message = [](const std::vector<std::string>& sets) {
    try {
      (void)parse_tow(kTow, "t.yaml", sets);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message({"hull.colour=red"}).find("unknown key 'hull.colour'"), std::string::npos);
  EXPECT_NE(message({"speeds=[]"}).find("'speeds'"), std::string::npos);
  EXPECT_NE(message({"froude_numbers=[1.0]"}).find("either 'speeds'"), std::string::npos);
  EXPECT_NE(message({"time.average_from=6"}).find("time.average_from"), std::string::npos);
  EXPECT_NE(message({"hull.parametric.family=kayak"}).find("hull.parametric.family"), std::string::npos);
  EXPECT_NE(message({"resolutions=[0.01, 0.01]"}).find("without repeats"), std::string::npos);
}

TEST(TowHull, PointsOutsideTheHullAreRefused) {
  for (const char* set : {"hull.cog=[9, 9, 9]", "hull.towing_point=[0.3, 0, -0.1]", "hull.cog=[0.3, 0.02, 0.06]"}) {
    const TowConfig c = parse_tow(kTow, "t.yaml", {set});
    EXPECT_THROW((void)make_tow_hull(c), InputError) << set;
  }
}

TEST(TankLayout, WholeNumbersOfEveryDpAndTheHullAtItsWaterline) {
  const TowConfig c = parse_tow(kTow, "t.yaml", {"time.start_attitude=static"});
  const TowHullModel hull = make_tow_hull(c);
  const TankLayout tank = layout_tank(c, hull);
  EXPECT_NEAR(tank.unit, 0.036, 1e-12); // the least common multiple of 0.012, 0.009, 0.006
  for (double v : {tank.width, tank.length, tank.depth, tank.hydrostatic_length})
    EXPECT_NEAR(v / 0.036, std::round(v / 0.036), 1e-9) << v;
  // 5 B_WL, rounded to the nearest two units: the centre plane W/2 is a whole number of every dp too.
  EXPECT_NEAR(tank.width / 0.072, std::round(tank.width / 0.072), 1e-9);
  EXPECT_NEAR(tank.width, 5 * hull.bwl, 0.036 + 1e-12);
  EXPECT_GE(tank.depth, 3 * hull.hydro.draft - 1e-12);
  const TowRun run{TowRunKind::resistance, 2.0, 0.012, "x"};
  const HullPlacement p = place_hull(c, hull, tank, run);
  double xmin = 1e9, zmin = 1e9;
  for (const auto& v : hull.mesh.vertices) {
    double w[3];
    p.to_world(v.data(), w);
    xmin = std::min(xmin, w[0]);
    zmin = std::min(zmin, w[2]);
  }
  EXPECT_NEAR(xmin, tank.bow_x, 1e-12);                 // bow towards the inlet, 0.2 L_OA behind it
  EXPECT_NEAR(tank.bow_x, 0.2 * hull.loa, 1e-12);
  EXPECT_NEAR(zmin, tank.depth - hull.hydro.draft, 1e-9); // keel at the static draft below the calm water
  // The stem lies at the lowest x, the transom downstream: the hull's +x points against the current.
  const double stem[3] = {hull.hi[0], 0, hull.hi[2]}, transom[3] = {0, 0, 0};
  double ws[3], wt[3];
  p.to_world(stem, ws);
  p.to_world(transom, wt);
  EXPECT_LT(ws[0], wt[0]);
  // The generated case: the half y >= W/2 mirrored at both faces (symmetry, the default), the hull's
  // centre plane on the first; or the whole tank with periodic side walls.
  const std::string half = tank_case_text(c, hull, tank, run, "hull.stl");
  EXPECT_NE(half.find("symmetry: [ymin, ymax]"), std::string::npos);
  EXPECT_NE(half.find(fmt::format("domain: {{min: [{:.10g}, {:.10g},", -(4 + 5) * 0.012, 0.5 * tank.width)),
            std::string::npos) << half;
  EXPECT_EQ(half.find("periodic"), std::string::npos);
  EXPECT_NEAR(p.cog[1], 0.5 * tank.width, 1e-12);
  const std::string whole = tank_case_text(parse_tow(kTow, "t.yaml", {"tank.symmetry=false"}), hull, tank, run, "hull.stl");
  EXPECT_NE(whole.find("periodic: [y]"), std::string::npos);
  EXPECT_EQ(whole.find("symmetry"), std::string::npos);
  // snapshot_region: hull: the snapshots of a box around the hull only, mirrored.
  const std::string roi = tank_case_text(parse_tow(kTow, "t.yaml", {"time.snapshot_region=hull"}), hull, tank, run, "hull.stl");
  EXPECT_NE(roi.find("output: {mirror: true, region: {min: ["), std::string::npos) << roi;
  EXPECT_EQ(half.find("region"), std::string::npos);
  // The guard: spray torn in tension is dropped and counted by default; `stop` ends the run.
  EXPECT_NE(half.find("guard: {density_outside_limits: exclude, dt_below_min: stop}"), std::string::npos);
  const std::string stop = tank_case_text(parse_tow(kTow, "t.yaml", {"guard.density_outside_limits=stop"}), hull, tank,
                                          run, "hull.stl");
  EXPECT_NE(stop.find("guard: {density_outside_limits: stop, dt_below_min: stop}"), std::string::npos);
  EXPECT_THROW(parse_tow(kTow, "t.yaml", {"guard.density_outside_limits=ignore"}), InputError);
  // The tow runs mDBC by default, with the gradient clone and its boundaries floored at ambient
  // unless the tow file says otherwise; neither key under DBC.
  EXPECT_NE(half.find("boundary: mdbc"), std::string::npos) << half;
  EXPECT_NE(half.find("mdbc_clone: gradient"), std::string::npos) << half;
  EXPECT_NE(half.find("mdbc_pressure_floor: 0"), std::string::npos) << half;
  EXPECT_NE(half.find("mdbc_dry_velocity: fluid"), std::string::npos) << half; // an older run folder then differs
  const std::string dbc = tank_case_text(parse_tow(kTow, "t.yaml", {"physics.boundary=dbc"}), hull, tank, run, "hull.stl");
  EXPECT_NE(dbc.find("boundary: dbc"), std::string::npos) << dbc;
  EXPECT_EQ(dbc.find("mdbc_clone"), std::string::npos) << dbc;
  EXPECT_EQ(dbc.find("mdbc_pressure_floor"), std::string::npos) << dbc;
  EXPECT_EQ(dbc.find("mdbc_dry_velocity"), std::string::npos) << dbc;
  const std::string floored = tank_case_text(parse_tow(kTow, "t.yaml", {"physics.mdbc_pressure_floor=-5000"}), hull,
                                             tank, run, "hull.stl");
  EXPECT_NE(floored.find("mdbc_pressure_floor: -5000"), std::string::npos) << floored;
  const std::string mdbc = tank_case_text(parse_tow(kTow, "t.yaml", {"physics.boundary=mdbc"}), hull, tank, run, "hull.stl");
  EXPECT_NE(mdbc.find("mdbc_clone: gradient"), std::string::npos) << mdbc;
  const std::string hydro = tank_case_text(parse_tow(kTow, "t.yaml", {"physics.boundary=mdbc", "physics.mdbc_clone=hydrostatic"}),
                                           hull, tank, run, "hull.stl");
  EXPECT_NE(hydro.find("mdbc_clone: hydrostatic"), std::string::npos) << hydro;
  EXPECT_THROW(parse_tow(kTow, "t.yaml", {"guard.splash=drop"}), InputError);
}

// The start attitude (time.start_attitude: savitsky, the default): the hull at Savitsky's running
// trim with its keel entering the calm water L_K forward of the transom, i.e. the transom's keel
// L_K sin(tau) deep (Savitsky 1964); the hydrostatic test and a speed outside his range at the
// static float; the case file's hull rotation is the start trim.
TEST(TankLayout, ResistanceRunsStartAtSavitskysAttitude) {
  const TowConfig c = parse_tow(kTow, "t.yaml");
  const TowHullModel hull = make_tow_hull(c);
  const TankLayout tank = layout_tank(c, hull);
  const SavitskyPoint sp = tow_savitsky(c, hull, 2.0);
  ASSERT_TRUE(sp.warning.empty()) << sp.warning;
  const TowRun run{TowRunKind::resistance, 2.0, 0.012, "x"};
  const HullPlacement p = place_hull(c, hull, tank, run);
  EXPECT_NEAR(p.trim, sp.trim_deg * M_PI / 180, 1e-12);
  const double transom_keel[3] = {0, 0, 0}; // the prismatic hull's keel at the transom (hull frame origin)
  double w[3];
  p.to_world(transom_keel, w);
  EXPECT_NEAR(w[2], tank.depth - sp.keel_length * std::sin(p.trim), 1e-9);
  EXPECT_NE(tank_case_text(c, hull, tank, run, "hull.stl").find(fmt::format("angle_deg: {:.10g}", sp.trim_deg)),
            std::string::npos);
  const HullPlacement still = place_hull(c, hull, tank, {TowRunKind::hydrostatic, 0.0, 0.012, "h"});
  EXPECT_NEAR(still.trim, hull.hydro.trim, 1e-12);
  const HullPlacement slow = place_hull(c, hull, tank, {TowRunKind::resistance, 0.2, 0.012, "s"});
  EXPECT_NEAR(slow.trim, hull.hydro.trim, 1e-12); // Cv 0.14: below Savitsky's range
  EXPECT_NE(slow.attitude.find("Savitsky does not apply"), std::string::npos) << slow.attitude;
}

// A captive hull (hull.mode: captive): held at the given trim with its CoG heave_m above the
// static float for the whole run; the reader refuses an attitude without the mode and a captive
// hull without one.
TEST(TankLayout, CaptiveHullIsHeldAtItsAttitude) {
  const TowConfig c = parse_tow(kTow, "t.yaml", {"hull.mode=captive", "hull.trim_deg=5", "hull.heave_m=0.01"});
  const TowHullModel hull = make_tow_hull(c);
  const TankLayout tank = layout_tank(c, hull);
  const TowRun run = sweep_runs(c, hull).back(); // a resistance run, held at the tow's attitude
  ASSERT_TRUE(run.held);
  const HullPlacement p = place_hull(c, hull, tank, run);
  const HullPlacement still = place_hull(c, hull, tank, {TowRunKind::hydrostatic, 0.0, 0.012, "h"});
  EXPECT_NEAR(p.trim, 5 * M_PI / 180, 1e-12);
  double cog_static[3];
  HullPlacement flat = still;
  flat.origin[0] = p.origin[0];
  flat.to_world(c.hull.cog.data(), cog_static);
  EXPECT_NEAR(p.cog[2], cog_static[2] + 0.01, 1e-9);
  const std::string text = tank_case_text(c, hull, tank, run, "hull.stl");
  EXPECT_NE(text.find(fmt::format("floating: {{hold: {:.10g},", 2 * c.time.end)), std::string::npos) << text;
  EXPECT_THROW(parse_tow(kTow, "t.yaml", {"hull.trim_deg=5"}), InputError);
  EXPECT_THROW(parse_tow(kTow, "t.yaml", {"hull.mode=captive", "hull.trim_deg=5"}), InputError);
  EXPECT_THROW(parse_tow(kTow, "t.yaml", {"hull.mode=captive", "hull.attitude=savitsky", "hull.heave_m=0"}), InputError);
  EXPECT_NO_THROW(parse_tow(kTow, "t.yaml", {"hull.mode=captive", "hull.attitude=savitsky"}));
}

// hull.particles: the hull's layout in every run's case (lattice by default, conforming on request),
// and a bad value named with its key.
TEST(TankLayout, HullParticlesLayoutReachesTheCase) {
  for (const char* layout : {"lattice", "conforming"}) {
    const TowConfig c = parse_tow(kTow, "t.yaml", {fmt::format("hull.particles={}", layout)});
    const TowHullModel hull = make_tow_hull(c);
    const TankLayout tank = layout_tank(c, hull);
    for (const TowRun& run : sweep_runs(c, hull)) {
      const std::string text = tank_case_text(c, hull, tank, run, "hull.stl");
      EXPECT_NE(text.find(fmt::format("    layout: {}\n", layout)), std::string::npos) << text;
    }
  }
  // The default follows the boundary model: along the surface under mDBC (the tow's default),
  // on the lattice under DBC.
  EXPECT_TRUE(parse_tow(kTow, "t.yaml", {}).hull.conforming_particles);
  EXPECT_FALSE(parse_tow(kTow, "t.yaml", {"physics.boundary=dbc"}).hull.conforming_particles);
  EXPECT_FALSE(parse_tow(kTow, "t.yaml", {"physics.boundary=mdbc", "hull.particles=lattice"}).hull.conforming_particles);
  try {
    (void)parse_tow(kTow, "t.yaml", {"hull.particles=grid"});
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("hull.particles"), std::string::npos) << e.what();
  }
}

// The tow's physics is read as a case reads its physics (tow_case_physics): the tow's own
// defaults, the tow file's keys over them, the case reader's checks; and the analysis reads a run's
// physics and mirror planes back from the case the tow wrote for it (run_case_frame).
TEST(TowPhysics, ReadAsACaseReadsItAndBackFromTheRunsCase) {
  const TowConfig d = parse_tow(kTow, "t.yaml", {});
  EXPECT_DOUBLE_EQ(tow_h_over_dp(d), 2.0);           // the tow's default (the seed's h = 2 dp)
  EXPECT_DOUBLE_EQ(tow_case_physics(d).rho0, CaseConfig{}.rho0); // the case's defaults, not the tow's own
  EXPECT_DOUBLE_EQ(gravity_of(d), -CaseConfig{}.gravity[2]);
  const TowConfig c = parse_tow(kTow, "t.yaml", {"physics.h_over_dp=1.5", "physics.rho0=1025",
                                                 "physics.gravity=[0, 0, -9.80665]"});
  EXPECT_DOUBLE_EQ(tow_h_over_dp(c), 1.5);
  EXPECT_DOUBLE_EQ(tow_case_physics(c).rho0, 1025.0);
  EXPECT_DOUBLE_EQ(gravity_of(c), 9.80665);
  EXPECT_DOUBLE_EQ(tow_h_over_dp(parse_tow(kTow, "t.yaml", {"physics.coefh=0.9"})), 0.9 * std::sqrt(3.0));
  const auto message = [](const std::vector<std::string>& sets, bool gravity) {
    try {
      const TowConfig t = parse_tow(kTow, "t.yaml", sets);
      (void)(gravity ? gravity_of(t) : tow_h_over_dp(t));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message({"physics.h_over_dp=-1"}, false).find("physics.h_over_dp"), std::string::npos);
  EXPECT_NE(message({"physics.gravity=[1, 0, -9.81]"}, true).find("vertical gravity"), std::string::npos);
  // A run's generated case, read back: its h, mirror plane (the half tank's centre plane) and rho0.
  const TowHullModel hull = make_tow_hull(c);
  const TankLayout tank = layout_tank(c, hull);
  const TowRun run = sweep_runs(c, hull).back();
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "froude_run_case_frame";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "case.yaml") << tank_case_text(c, hull, tank, run, "hull.stl");
  const CaseConfig frame = run_case_frame(dir.string());
  EXPECT_DOUBLE_EQ(frame.smoothing_length(), 1.5 * run.dp);
  EXPECT_DOUBLE_EQ(frame.rho0, 1025.0);
  ASSERT_TRUE(frame.domain.has_value());
  EXPECT_TRUE(frame.domain->mirror_lo[1]); // the half tank: its centre plane at ymin
  EXPECT_EQ(frame.domain->mirror_count(), 1);
  std::filesystem::remove_all(dir);
}

// The equilibrium search's steps on residuals linear in heave and trim: the start at Savitsky's
// attitude, the two probes (one dp of heave up, the lift exceeding the weight; one degree of
// trim), then Newton on the finite-difference Jacobian lands on the root.
TEST(Equilibrium, NewtonOnTheProbesJacobianFindsALinearRoot) {
  const TowConfig c = parse_tow(kTow, "t.yaml", {"hull.mode=equilibrium"});
  const TowHullModel hull = make_tow_hull(c);
  const TankLayout tank = layout_tank(c, hull);
  const TowRun base = sweep_runs(c, hull).back();
  std::vector<EquilibriumPoint> h;
  const std::array<double, 2> x0 = next_attitude(c, hull, tank, base, h);
  const HullPlacement start = place_hull(c, hull, tank, base); // Savitsky's attitude, unheld
  EXPECT_NEAR(x0[1], start.trim, 1e-12);
  const double root[2] = {x0[0] + 0.3 * base.dp, x0[1] + 1.2 * M_PI / 180};
  auto point = [&](const std::array<double, 2>& x) {
    EquilibriumPoint p;
    p.heave = x[0];
    p.trim = x[1];
    p.lift_residual = -4000 * (x[0] - root[0]) + 300 * (x[1] - root[1]);
    p.moment_residual = 150 * (x[0] - root[0]) - 900 * (x[1] - root[1]);
    return p;
  };
  h.push_back(point(x0));
  const auto x1 = next_attitude(c, hull, tank, base, h);
  EXPECT_NEAR(x1[0] - x0[0], kProbeHeaveDp * base.dp, 1e-12);
  h.push_back(point(x1));
  const auto x2 = next_attitude(c, hull, tank, base, h);
  EXPECT_NEAR(x2[1] - x0[1], kProbeTrimDeg * M_PI / 180, 1e-12);
  h.push_back(point(x2));
  const auto x3 = next_attitude(c, hull, tank, base, h);
  EXPECT_NEAR(x3[0], root[0], 1e-9);
  EXPECT_NEAR(x3[1], root[1], 1e-9);
  // After a step that made things worse, a fresh Newton step from the best point with the
  // Jacobian Broyden has corrected, at most half the failed step's length. Replayed on the
  // Fridsma's search under mDBC at dp 0.023 m (tows/fridsma.yaml, 4.49 m/s; docs/validation.md),
  // in dp of heave and tolerances of residual, so that it holds at this case's dp and weight: its
  // Newton step from run 1 went 2 deg bow up and made both residuals worse (run 3), and the
  // halving rule that came before then stayed on that line for eight runs. The fresh step turns
  // 1 deg bow down (to 3.44 deg, 36.4 mm: the free hull runs at 3.06 deg and 38.2 mm).
  const double w = c.hull.mass * gravity_of(c);
  const double tol_lift = kEquilibriumLift * w, tol_moment = kEquilibriumMoment * w * hull.loa;
  const double deg = M_PI / 180;
  {
    // heave (mm), trim (deg), lift - weight (N), moment (N m); tolerances there 0.69 N, 0.39 N m
    const double runs[4][4] = {{14.8901, 4.43743, 76.9341, -5.77714},
                               {37.8901, 4.43743, 17.7813, -4.98322},
                               {14.8901, 5.43743, 78.6163, -3.41774},
                               {46.1068, 6.42929, 27.4949, -12.4815}};
    std::vector<EquilibriumPoint> f;
    for (const auto& r : runs) {
      EquilibriumPoint p;
      p.heave = x0[0] + (r[0] - runs[0][0]) / 23 * base.dp;
      p.trim = x0[1] + (r[1] - runs[0][1]) * deg;
      p.lift_residual = r[2] / 0.69 * tol_lift;
      p.moment_residual = r[3] / 0.39 * tol_moment;
      f.push_back(p);
    }
    std::vector<EquilibriumPoint> first(f.begin(), f.end() - 1);
    const auto n3 = next_attitude(c, hull, tank, base, first); // the recorded Newton step
    EXPECT_NEAR((n3[0] - x0[0]) / base.dp * 23, runs[3][0] - runs[0][0], 1e-3);
    EXPECT_NEAR((n3[1] - x0[1]) / deg, runs[3][1] - runs[0][1], 1e-4);
    const auto n4 = next_attitude(c, hull, tank, base, f);
    EXPECT_NEAR((n4[0] - x0[0]) / base.dp * 23 + runs[0][0], 36.427, 0.01);
    EXPECT_NEAR((n4[1] - x0[1]) / deg + runs[0][1], 3.4415, 1e-3);
    // no longer than half the failed step (one degree of its 1.99 deg), from run 1
    EXPECT_LE(std::fabs(n4[1] - f[1].trim), 0.5 * std::fabs(f[3].trim - f[1].trim) + 1e-12);
  }
  // A whole search on residuals that behave like that one (the moment's trim derivative changes
  // sign with the heave; the lift curved in heave) converges within max_iterations. (The halving
  // rule, on the same model: 12 runs, lift 2.8 and moment 2.1 tolerances off at the end.)
  {
    const double us = 1.0, vs = -1.4; // the root: one dp above the start, 1.4 deg below
    auto curved = [&](const std::array<double, 2>& x) {
      EquilibriumPoint p;
      p.heave = x[0];
      p.trim = x[1];
      const double u = (x[0] - x0[0]) / base.dp, v = (x[1] - x0[1]) / deg;
      p.lift_residual = tol_lift / 0.69 * (-60 * (u - us) + 2 * (v - vs) + 25 * (u - us) * (u - us));
      p.moment_residual = tol_moment / 0.39 * ((3 - 4.5 * u) * (v - vs) + 0.5 * (u - us));
      p.converged = std::fabs(p.lift_residual) <= tol_lift && std::fabs(p.moment_residual) <= tol_moment;
      return p;
    };
    std::vector<EquilibriumPoint> f;
    while (!equilibrium_done(c, f)) f.push_back(curved(next_attitude(c, hull, tank, base, f)));
    ASSERT_TRUE(f.back().converged) << f.size() << " runs";
    EXPECT_LE(int(f.size()), 8);
    EXPECT_NEAR((f.back().heave - x0[0]) / base.dp, us, 0.05);
    EXPECT_NEAR((f.back().trim - x0[1]) / deg, vs, 0.1);
  }
  // A Newton step longer than one dp or 2 deg is shortened as a whole: its direction is kept (a
  // root 5 dp up and 1 deg over: one dp up and 0.2 deg over, not one dp and 1 deg).
  {
    const double far[2] = {x0[0] + 5 * base.dp, x0[1] + M_PI / 180};
    auto linear = [&](const std::array<double, 2>& x) {
      EquilibriumPoint p = point(x);
      p.lift_residual = -4000 * (x[0] - far[0]) + 300 * (x[1] - far[1]);
      p.moment_residual = 150 * (x[0] - far[0]) - 900 * (x[1] - far[1]);
      return p;
    };
    std::vector<EquilibriumPoint> f = {linear(x0), linear(x1), linear(x2)};
    const auto s = next_attitude(c, hull, tank, base, f);
    // The model is linear, so Newton from whichever point the search takes aims at the root.
    int along = 0;
    for (const EquilibriumPoint& q : f)
      if (std::fabs(s[0] - q.heave - base.dp) < 1e-12 &&
          std::fabs((s[1] - q.trim) / (far[1] - q.trim) - base.dp / (far[0] - q.heave)) < 1e-9)
        ++along;
    EXPECT_EQ(along, 1) << s[0] - x0[0] << " m, " << (s[1] - x0[1]) * 180 / M_PI << " deg from the first point";
  }
  const TowRun r3 = equilibrium_run(c, base, 3, x3);
  EXPECT_EQ(r3.id, base.id + "-eq3");
  EXPECT_TRUE(r3.held);
  // Continued from the previous run's flow (hull.continue_flow, the default): the first run from
  // rest for time.end, each later one time.continued_length on from where the previous ended.
  EXPECT_TRUE(equilibrium_run(c, base, 0, x0).continue_from.empty());
  EXPECT_EQ(r3.continue_from, base.id + "-eq2");
  EXPECT_NEAR(r3.start_time, c.time.end + 2 * c.time.continued_length, 1e-12);
  EXPECT_NEAR(run_end_time(c, r3), c.time.end + 3 * c.time.continued_length, 1e-12);
  const auto window = averaging_window(c, r3);
  EXPECT_NEAR(window[0], r3.start_time + c.time.continued_average_from, 1e-12);
  const std::string text = tank_case_text(c, hull, tank, r3, "hull.stl");
  EXPECT_NE(text.find("continue_from: ../" + base.id + "-eq2\n"), std::string::npos) << text;
  EXPECT_NE(text.find(fmt::format("end_time: {:.10g}", run_end_time(c, r3))), std::string::npos) << text;
  const TowConfig fresh = parse_tow(kTow, "t.yaml", {"hull.mode=equilibrium", "hull.continue_flow=false"});
  EXPECT_TRUE(equilibrium_run(fresh, base, 3, x3).continue_from.empty());
  EXPECT_THROW(parse_tow(kTow, "t.yaml", {"hull.continue_flow=false"}), InputError); // not a search
  EXPECT_THROW(parse_tow(kTow, "t.yaml", {"hull.mode=equilibrium", "time.continued_average_from=2",
                                          "time.continued_length=1"}), InputError);
}

// A search's run folder made at another attitude (by an earlier version of the search, whose
// steps differed) is not read as this search's run: the history stops there and says why, and
// the sweep then refuses the folder (tow_pipeline's refuse_other_tow) instead of analysing the old
// run as if it had been held at the new attitude.
TEST(Equilibrium, HistoryStopsAtARunMadeByAnotherSearch) {
  const TowConfig c = parse_tow(kTow, "t.yaml", {"hull.mode=equilibrium"});
  const TowHullModel hull = make_tow_hull(c);
  const TankLayout tank = layout_tank(c, hull);
  const TowRun base = sweep_runs(c, hull).back();
  const std::filesystem::path runs = froude::test::process_scratch("froude_eq_history") / "runs";
  TowRun other = equilibrium_run(c, base, 0, next_attitude(c, hull, tank, base, {}));
  other.trim += 0.5 * M_PI / 180; // held half a degree away from where this search starts
  const std::filesystem::path d = runs / other.id;
  std::filesystem::create_directories(d);
  std::ofstream(d / "case.yaml") << tank_case_text(c, hull, tank, other, kRunHullPath);
  std::ofstream(d / "summary.json") << "{\"status\": \"finished\"}\n";
  std::string status;
  EXPECT_TRUE(equilibrium_history(c, hull, tank, base, runs.string(), nullptr, &status).empty());
  EXPECT_NE(status.find("another search"), std::string::npos) << status;
}

// The search's row in results.csv: its converged run, else the run nearest equilibrium in units
// of the tolerances (not the last: a noise-limited search scatters about its best point).
TEST(Equilibrium, RowIsTheConvergedRunElseTheNearest) {
  const TowConfig c = parse_tow(kTow, "t.yaml", {"hull.mode=equilibrium"});
  const TowHullModel hull = make_tow_hull(c);
  const double w = c.hull.mass * gravity_of(c);
  const double tl = kEquilibriumLift * w, tm = kEquilibriumMoment * w * hull.loa;
  auto at = [&](double lift, double moment, bool converged = false) {
    EquilibriumPoint p;
    p.lift_residual = lift * tl;
    p.moment_residual = moment * tm;
    p.converged = converged;
    return p;
  };
  // In tolerances: run 1 is nearest (hypot 1.25) though run 2 has the smaller lift residual and
  // run 3 the smaller moment.
  std::vector<EquilibriumPoint> h = {at(30, -8), at(0.75, 1.0), at(0.1, 2.0), at(3.0, 0.05)};
  EXPECT_EQ(equilibrium_row(c, hull, h), 1u);
  h.push_back(at(0.5, -0.9, true));
  EXPECT_EQ(equilibrium_row(c, hull, h), 4u);
  EXPECT_EQ(equilibrium_row(c, hull, {at(5, 5)}), 0u);
}

TEST(TowHull, DeadriseRule) {
  // The mesh measurement reproduces a prismatic hull's deadrise and the C1's distribution.
  const PrismaticHullSpec spec{};
  const TriangleMesh prism = prismatic_hull(spec);
  EXPECT_NEAR(measured_deadrise(prism, 0.8), spec.deadrise, 0.05 * M_PI / 180);
  const C1HullSpec c1{};
  const TriangleMesh m = c1_hull(c1);
  for (double x : {0.5, 0.945, 1.2})
    EXPECT_NEAR(measured_deadrise(m, x), c1_deadrise(c1, x), 1.0 * M_PI / 180) << x;
}

} // namespace

// Wetted lengths and the stagnation line on a synthetic bottom: the demo's prismatic
// hull (b = 0.2 m, 20 deg) wetted aft of a stagnation line from (x, |y|) = (0.5, 0) to (0.3, 0.1)
// plus a 0.03 m whisker-spray band ahead of it, the pressure peaking on the line.
TEST(PlaningBottom, WettedLengthsAndStagnationLineOfASyntheticBottom) {
  PrismaticHullSpec spec;
  spec.length = 0.8; spec.beam = 0.2; spec.deadrise = 20 * M_PI / 180; spec.bow_length = 0.2; spec.topside = 0.1;
  const PlaningBottom b = planing_bottom(prismatic_hull(spec), 0.1, 0.005);
  ASSERT_NEAR(b.transom_x, 0.0, 1e-12);
  BottomState s{std::vector<double>(b.samples.size(), 0), std::vector<double>(b.samples.size(), 0)};
  auto line = [](double ay) { return 0.5 - 2.0 * ay; };
  double band = 0;
  for (std::size_t i = 0; i < b.samples.size(); ++i) {
    if (!b.bottom[i]) continue;
    const double x = b.samples[i].p[0], ay = std::fabs(b.samples[i].p[1]), d = x - line(ay);
    if (d > 0.03) continue;
    s.wet[i] = 1;
    s.pressure[i] = 1000 * std::exp(-d * d / (0.01 * 0.01)) + 200;
    if (d > 0.005) band += b.samples[i].area;
  }
  const WettedLengths w = wetted_lengths(b, s);
  EXPECT_NEAR(w.keel, 0.5, 0.005);
  EXPECT_NEAR(w.chine, 0.3, 0.005);
  EXPECT_NEAR(w.lambda, (0.5 + 0.3) / (2 * 0.2), 0.03);
  EXPECT_NEAR(w.stagnation_angle_deg, std::atan(0.1 / 0.2) * 180 / M_PI, 1.0);
  // The band ahead of the line: 0.03 m in x over the 0.2 m beam, on a bottom sloped at 20 deg.
  EXPECT_NEAR(w.whisker_area, 0.025 * 0.2 / std::cos(20 * M_PI / 180), 0.15 * 0.025 * 0.2);
  EXPECT_NEAR(band, w.whisker_area, 0.1 * band);
}

// A hull riding on its keel: wetted only within |y| < 0.05 m up to x = 0.6 (the pressure ridge at
// its front), and wetted at the transom corners (x < 0.05) outboard, the chine dry. The line is
// fitted on the inner buttocks only, does not reach the chine, and L_C is the chine's own extent.
TEST(PlaningBottom, ChineDryLineStaysOnTheWettedKeel) {
  PrismaticHullSpec spec;
  spec.length = 0.8; spec.beam = 0.2; spec.deadrise = 20 * M_PI / 180; spec.bow_length = 0.2; spec.topside = 0.1;
  const PlaningBottom b = planing_bottom(prismatic_hull(spec), 0.1, 0.005);
  BottomState s{std::vector<double>(b.samples.size(), 0), std::vector<double>(b.samples.size(), 0)};
  for (std::size_t i = 0; i < b.samples.size(); ++i) {
    if (!b.bottom[i]) continue;
    const double x = b.samples[i].p[0], ay = std::fabs(b.samples[i].p[1]);
    if (ay < 0.05 && x < 0.6) s.pressure[i] = 1000 * std::exp(-std::pow((x - 0.59) / 0.01, 2));
    else if (ay >= 0.05 && ay < 0.09 && x < 0.05) s.pressure[i] = 800;
    else continue;
    s.wet[i] = 1;
  }
  const WettedLengths w = wetted_lengths(b, s);
  EXPECT_NEAR(w.keel, 0.59, 0.01);
  EXPECT_EQ(w.chine, 0.0);
  EXPECT_TRUE(std::isnan(w.stagnation_chine_x));
  EXPECT_LT(w.stagnation_reach, 0.05);
  EXPECT_GT(w.stagnation_angle_deg, 80.0); // a ridge across the keel strip
  for (const auto& p : w.stagnation_points) EXPECT_GT(p[0], 0.5);
}

// tank.refinement: the run's case is the tank at twice the tow's dp with a fine box at it round
// the hull, reaching across the centre plane and (in this shallow tank) down through the floor,
// the bow moved back from the inlet to make room for the box ahead of it; built, the hull lives on
// the fine level alone, deep enough in its box (level_builder's check), and the fine level holds
// less than the whole tank.
TEST(TankLayout, RefinedTankHoldsTheHullOnItsFineLevel) {
  const TowConfig c = parse_tow(kTow, "t.yaml", {"resolutions=[0.02]", "tank.refinement=auto"});
  EXPECT_TRUE(c.tank.refinement.on);
  EXPECT_FALSE(parse_tow(kTow, "t.yaml", {}).tank.refinement.on); // the uniform tank by default
  const TowHullModel hull = make_tow_hull(c);
  const TankLayout tank = layout_tank(c, hull);
  const LevelSpacing s = level_spacing(c, 0.02);
  EXPECT_DOUBLE_EQ(s.coarse, 0.04);
  EXPECT_NEAR(s.shell, 0.12, 1e-12);     // ceil((2 h + dp) / coarse dp) coarse dp, h = 2 dp
  EXPECT_NEAR(s.clearance, 0.24, 1e-12); // the coarse support (0.16) and two coarse dp
  EXPECT_NEAR(tank.unit, 0.04, 1e-12);   // whole numbers of the coarse dp too
  EXPECT_GE(tank.bow_x, refined_bow_room(c, hull) - 1e-12);
  const TowRun run{TowRunKind::resistance, 2.0, 0.02, "x"};
  const std::string text = tank_case_text(c, hull, tank, run, "../../hull.stl");
  EXPECT_NE(text.find("dp: 0.04\n"), std::string::npos) << text;
  EXPECT_NE(text.find("refinement:\n  - {min: ["), std::string::npos) << text;
  const fs::path dir = test::process_scratch("froude_tow_refined");
  fs::create_directories(dir / "runs" / "x");
  write_stl(hull.mesh, (dir / "hull.stl").string(), "test");
  const CaseConfig cc = parse_case(text, (dir / "runs" / "x" / "case.yaml").string(), {});
  ASSERT_EQ(cc.refinement.size(), 1u);
  EXPECT_DOUBLE_EQ(cc.finest_dp(), 0.02);
  const BuiltLevels built = build_levels(cc);
  ASSERT_EQ(built.levels.size(), 2u);
  EXPECT_TRUE(built.levels[0].bodies.bodies.empty());
  ASSERT_EQ(built.levels[1].bodies.bodies.size(), 1u);
  const sph::LevelRegion& box = built.regions[0];
  EXPECT_TRUE(box.open_lo[1]); // across the centre plane, the half tank's mirror
  EXPECT_LT(box.lo[2], 0.0);   // through the floor of a tank shallower than the room under the box
  // The hull within the box by the clearance, the box within the tank's length.
  const HullPlacement pl = place_hull(c, hull, tank, run);
  double xlo = 1e9, xhi = -1e9;
  for (const auto& v : hull.mesh.vertices) {
    double w[3];
    pl.to_world(v.data(), w);
    xlo = std::min(xlo, w[0]);
    xhi = std::max(xhi, w[0]);
  }
  EXPECT_LE(box.lo[0], xlo - s.clearance + 1e-9);
  EXPECT_GE(box.hi[0], xhi + s.clearance - 1e-9);
  EXPECT_GE(box.lo[0] - box.shell, 0.0);
  EXPECT_LE(box.hi[0] + box.shell, tank.length);
  // An equilibrium search continuing its flow is refused at once; the device backend takes it.
  EXPECT_THROW((void)parse_tow(kTow, "t.yaml", {"tank.refinement=auto", "hull.mode=equilibrium"}), InputError);
  EXPECT_NO_THROW((void)parse_tow(kTow, "t.yaml", {"tank.refinement=auto", "backend=device"}));
  EXPECT_THROW((void)parse_tow(kTow, "t.yaml", {"tank.refinement=fine"}), InputError);
  EXPECT_THROW((void)parse_tow(kTow, "t.yaml", {"tank.refinement.ratio=5"}), InputError);
}
