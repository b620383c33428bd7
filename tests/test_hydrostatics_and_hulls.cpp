// Hydrostatics: a box barge at draft M / (rho L B), a prismatic wedge at the analytic
// draft for its deadrise, trim of a barge with its centre of gravity off the middle against the
// closed-form trapezoid; the parametric hulls are closed solids with the dimensions asked for; and
// the CLI's `hydrostatics --json` prints one object.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "froude/geometry/mesh_clip.hpp"
#include "froude/geometry/mesh_transform.hpp"
#include "froude/geometry/mesh_validation.hpp"
#include "froude/io/input_error.hpp"
#include "froude/towtank/hydrostatics.hpp"
#include "froude/towtank/planing_hulls.hpp"
#include "mesh_shapes.hpp"
#include "process.hpp"

using namespace froude;
using froude::test::box_mesh;

namespace {
constexpr double kDeg = M_PI / 180;
}

TEST(Hydrostatics, BoxBargeDraft) {
  const double L = 3, B = 1.2, M = 1500;
  HydrostaticsInput in;
  in.mass = M;
  in.cog[0] = L / 2; in.cog[2] = 0.3;
  const HydrostaticsResult r = solve_hydrostatics(box_mesh({0, -B / 2, 0}, {L, B / 2, 1}), in, "barge");
  const double T = M / (1000 * L * B);
  EXPECT_NEAR(r.draft / T, 1, 1e-6);
  EXPECT_NEAR(r.trim, 0, 1e-9);
  EXPECT_NEAR(r.waterplane_area, L * B, 1e-9);
  EXPECT_NEAR(r.wetted_surface, L * B + 2 * (L + B) * T, 1e-6);
  EXPECT_NEAR(r.centre_of_buoyancy[2], T / 2, 1e-6);
  // Box: BM_T = B^2 / (12 T), BM_L = L^2 / (12 T); GM = KB + BM - KG.
  EXPECT_NEAR(r.bm_transverse, B * B / (12 * T), 1e-6);
  EXPECT_NEAR(r.bm_longitudinal, L * L / (12 * T), 1e-5);
  EXPECT_NEAR(r.gm_transverse, T / 2 + B * B / (12 * T) - 0.3, 1e-6);
}

// Prismatic wedge (V-section of deadrise beta, constant along its length): section area at draft T
// is T^2 / tan(beta), so T = sqrt(M tan(beta) / (rho L)).
TEST(Hydrostatics, PrismaticWedgeAtItsAnalyticDraft) {
  for (double beta_deg : {10.0, 20.0, 30.0}) {
    PrismaticHullSpec s;
    s.length = 2;
    s.beam = 0.6;
    s.deadrise = beta_deg * kDeg;
    s.bow_length = 0; // a pure prism
    s.topside = 0.3;
    const TriangleMesh hull = prismatic_hull(s);
    HydrostaticsInput in;
    in.mass = 20;
    in.cog[0] = 1.0; in.cog[2] = 0.1;
    const HydrostaticsResult r = solve_hydrostatics(hull, in, "wedge");
    const double T = std::sqrt(in.mass * std::tan(s.deadrise) / (1000 * s.length));
    ASSERT_LT(T, 0.3 * std::tan(s.deadrise)) << "the waterline must stay below the chine";
    EXPECT_NEAR(r.draft / T, 1, 1e-6) << beta_deg;
    EXPECT_NEAR(r.trim, 0, 1e-9);
    EXPECT_NEAR(r.waterplane_area, s.length * 2 * T / std::tan(s.deadrise), 1e-8);
    EXPECT_NEAR(r.centre_of_buoyancy[2], 2 * T / 3, 1e-7);
  }
}

// A barge of length L with G forward of the middle by e trims bow down: with drafts Ta aft and Tf
// forward the immersed section is a trapezoid whose centroid must lie under G (measured along the
// trimmed horizontal). Checked against that balance solved independently by bisection in 1-D.
TEST(Hydrostatics, BargeTrimMatchesTheTrapezoidBalance) {
  const double L = 4, B = 1, M = 1200, e = 0.1, zg = 0.2;
  HydrostaticsInput in;
  in.mass = M;
  in.cog[0] = L / 2 + e; in.cog[2] = zg;
  const HydrostaticsResult r = solve_hydrostatics(box_mesh({0, -B / 2, 0}, {L, B / 2, 1}), in, "barge");
  ASSERT_LT(r.trim, 0);
  // Independent: for trim t (bow down, t < 0), mean draft Tm fixed by volume: Tm = M / (rho L B)
  // in the hull frame (the trapezoid's area depends only on its mean height); centroid of the
  // trapezoid of heights Ta (x = 0) and Tf (x = L).
  const double Tm = M / (1000 * L * B);
  const auto lever = [&](double t) {
    const double Ta = Tm + 0.5 * L * std::tan(t), Tf = Tm - 0.5 * L * std::tan(t); // bow down: t < 0, Tf > Ta
    const double area = 0.5 * (Ta + Tf) * L;
    const double xc = L * (Ta + 2 * Tf) / (3 * (Ta + Tf));
    const double zc = (Ta * Ta + Ta * Tf + Tf * Tf) / (3 * (Ta + Tf));
    (void)area;
    // Horizontal (world) distance between B and G: along (cos t, -sin t) in the hull frame.
    return (xc - in.cog[0]) * std::cos(t) - (zc - zg) * std::sin(t);
  };
  double a = -0.2, b = 0.0;
  for (int i = 0; i < 200; ++i) {
    const double m = 0.5 * (a + b);
    ((lever(m) > 0) == (lever(a) > 0) ? a : b) = m;
  }
  EXPECT_NEAR(r.trim, 0.5 * (a + b), 1e-8);
  EXPECT_NEAR(r.displaced_volume, M / 1000.0, 1e-9);
}

TEST(Hydrostatics, RefusesAHullThatSinks) {
  HydrostaticsInput in;
  in.mass = 5000;
  in.cog[0] = 1;
  EXPECT_THROW(solve_hydrostatics(box_mesh({0, 0, 0}, {2, 1, 1}), in, "barge"), InputError);
}

TEST(PlaningHulls, GenericPrismaticPlaningHullDimensions) {
  const PrismaticHullSpec s; // defaults: the GPPH's 2.414 m, 0.6274 m, 17.2 deg
  const TriangleMesh m = prismatic_hull(s);
  EXPECT_NO_THROW(require_solid(m, "gpph"));
  const MeshProperties p = mesh_properties(m);
  EXPECT_NEAR(p.hi[0] - p.lo[0], 2.414, 1e-12);
  EXPECT_NEAR(p.hi[1] - p.lo[1], 0.6274, 1e-12);
  EXPECT_NEAR(p.lo[2], 0, 1e-12);
  // The transom section: chine at (b/2) tan(17.2 deg) above the keel.
  Plane cut;
  cut.n[0] = 1; cut.n[1] = 0; cut.n[2] = 0;
  cut.d = 0.5;
  const double u[3] = {0, 1, 0};
  const double area = clip_below(m, cut, u).section.area;
  EXPECT_NEAR(s.deadrise / kDeg, 17.2, 1e-12);
  const double half = 0.3137, zc = half * std::tan(s.deadrise), zd = zc + s.topside;
  EXPECT_NEAR(area, half * zc + 2 * half * (zd - zc), 1e-9); // V bottom plus the rectangle above it
}

TEST(PlaningHulls, FridsmaFamily) {
  for (double lb : {4.0, 5.0, 6.0})
    for (double beta : {10.0, 20.0, 30.0}) {
      FridsmaHullSpec f;
      f.length_beam_ratio = lb;
      f.deadrise = beta * kDeg;
      const TriangleMesh m = prismatic_hull(fridsma_spec(f));
      EXPECT_NO_THROW(require_solid(m, "fridsma"));
      const MeshProperties p = mesh_properties(m);
      EXPECT_NEAR(p.hi[0], lb * 0.2286, 1e-12);
      EXPECT_NEAR(p.hi[1] - p.lo[1], 0.2286, 1e-12);
      EXPECT_NEAR(p.hi[2], 0.1143 * std::tan(beta * kDeg) + 5.625 * 0.0254, 1e-12);
    }
}

TEST(PlaningHulls, C1ReconstructionFollowsItsDeadriseLaw) {
  const C1HullSpec c;
  EXPECT_NEAR(c1_deadrise(c, 0) / kDeg, 13.2, 1e-9);
  EXPECT_NEAR(c1_deadrise(c, 0.5 * c.lwl) / kDeg, 22.3, 1e-9);
  EXPECT_NEAR(c1_deadrise(c, 0.75 * c.lwl) / kDeg, 38.5, 1e-9);
  for (double x = 0.05; x < c.loa; x += 0.05) EXPECT_GE(c1_deadrise(c, x + 0.05), c1_deadrise(c, x)); // rising
  const TriangleMesh m = c1_hull(c);
  EXPECT_NO_THROW(require_solid(m, "c1"));
  const MeshProperties p = mesh_properties(m);
  EXPECT_NEAR(p.hi[0], c.loa, 1e-12);
  EXPECT_NEAR(p.hi[1] - p.lo[1], c.bwl, 1e-9);
  EXPECT_NEAR(p.centroid[1], 0, 1e-12); // symmetric about the centreline
}

TEST(HydrostaticsCli, JsonIsOneObject) {
  namespace fs = std::filesystem;
  const std::string stl = (fs::temp_directory_path() / fmt::format("froude-hydro-{}.stl", ::getpid())).string();
  const auto made = froude::test::run_process({FROUDE_BINARY, "hull", "fridsma", "--length-beam-ratio", "4",
                                               "--deadrise", "20", "-o", stl});
  ASSERT_EQ(made.exit_code, 0) << made.err;
  // stdout holds the JSON and nothing else: capture it through the shell.
  const std::string json = stl + ".json";
  const auto r = froude::test::run_process(
      {"/bin/sh", "-c", fmt::format("'{}' hydrostatics '{}' --mass 10 --cog 0.35,0,0.08 --json > '{}'", FROUDE_BINARY, stl, json)});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string out = froude::test::read_file(json);
  ASSERT_GT(out.size(), 2u);
  EXPECT_EQ(out.front(), '{');
  EXPECT_EQ(out.substr(out.size() - 2), "}\n");
  for (const char* key : {"\"draft_m\"", "\"trim_deg\"", "\"displaced_volume_m3\": 0.01", "\"centre_of_buoyancy_m\": [",
                          "\"waterplane_area_m2\"", "\"wetted_surface_m2\""})
    EXPECT_NE(out.find(key), std::string::npos) << key << "\n" << out;
  const auto bad = froude::test::run_process({FROUDE_BINARY, "hydrostatics", stl, "--mass", "1e6", "--cog", "0.35,0,0.08"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("it sinks"), std::string::npos) << bad.err;
  const auto wrong = froude::test::run_process({FROUDE_BINARY, "hull", "c1", "--deadrise", "20", "-o", stl});
  EXPECT_EQ(wrong.exit_code, 2);
  EXPECT_NE(wrong.err.find("option --deadrise does not apply"), std::string::npos) << wrong.err;
  std::filesystem::remove(stl);
  std::filesystem::remove(json);
}
