// Mirror planes in whole runs: each case run as its half, mirrored at the centre plane,
// against the whole, at a coarse dp. The whole is built so that it is the half's exact mirror twin
// (its centre plane between particle columns), so the two agree to round-off growing over the run;
// the tolerances: levels, velocity and in/out balance within 0.5 %, a floating body's heave
// history within 1 % (of its release offset).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "froude/gauges/gauges.hpp"
#include "test_support.hpp"

using namespace froude;

namespace {

Simulation make(const BuiltCase& b) {
  return Simulation(b.physics, b.particles, b.domain, b.open_boundaries, b.bodies.bodies.empty() ? nullptr : &b.bodies);
}

void step_to(Simulation& sim, double t) {
  while (sim.time() < t) {
    sim.step();
    ASSERT_FALSE(sim.instability()) << sim.instability()->what << ": " << sim.instability()->detail;
  }
}

} // namespace

// cases/channel-3d.yaml at dp = 1/12 m: the whole is periodic over y in [0, 1]; the half is
// y in [0.5, 1] with mirror planes at both faces (the same flow when it is symmetric about 0.5).
TEST(MirrorRuns, ChannelHalfMatchesTheWhole) {
  const std::string dp = "dp=0.0833333333333333";
  const BuiltCase whole = build_case(test::load_case("cases/channel-3d.yaml", {dp}));
  const BuiltCase half = build_case(test::load_case(
      "cases/channel-3d.yaml", {dp, "domain.min=[-0.7, 0.5, -0.3]", "periodic=[]", "symmetry=[ymin, ymax]"}));
  Simulation a = make(whole), b = make(half);
  EXPECT_EQ(a.particles().fluid_count(), 2 * b.particles().fluid_count());
  const double H = 0.5, U = 3.0, h = 1.0 / 24;
  double level_diff = 0, u_diff = 0;
  for (double t = 0.25; t <= 1.0 + 1e-9; t += 0.25) {
    step_to(a, t);
    step_to(b, t);
    for (double x : {1.0, 2.6, 4.2})
      for (double y : {0.5, 0.75, 0.98})
        level_diff = std::max(level_diff, std::fabs(water_level(a, x, y, 0, 1.0, h) - water_level(b, x, y, 0, 1.0, h)) / H);
    for (double y : {0.5, 0.75}) {
      const double p[3] = {2.6, y, 0.25};
      u_diff = std::max(u_diff, std::fabs(sample_point(a, p).velocity[0] - sample_point(b, p).velocity[0]) / U);
    }
  }
  const auto& ca = a.open_boundaries().counters();
  const auto& cb = b.open_boundaries().counters();
  std::printf("[ measured ] channel: level %.2g, speed %.2g (of H, U); in %.0f / %.0f, out %.0f / %.0f (whole / 2 half)\n",
              level_diff, u_diff, double(ca.particles_in), 2.0 * double(cb.particles_in), double(ca.particles_out),
              2.0 * double(cb.particles_out));
  EXPECT_LT(level_diff, 0.005);
  EXPECT_LT(u_diff, 0.005);
  EXPECT_NEAR(2.0 * double(cb.particles_in), double(ca.particles_in), 0.005 * double(ca.particles_in));
  EXPECT_NEAR(2.0 * double(cb.particles_out), double(ca.particles_out), 0.005 * double(ca.particles_out));
}

// cases/floating-box-3d.yaml at dp = 0.05 m, released 0.05 m above its equilibrium with surge,
// heave and pitch free: the half (y >= 0.5, the box cut through its CoG) against the whole.
TEST(MirrorRuns, FloatingBoxHeavesAsTheWhole) {
  const std::vector<std::string> common = {"dp=0.05", "bodies.0.dofs={translate: [x, z], rotate: [y]}"};
  auto with = [&](std::vector<std::string> more) {
    more.insert(more.begin(), common.begin(), common.end());
    return build_case(test::load_case("cases/floating-box-3d.yaml", more));
  };
  const BuiltCase whole = with({"domain={min: [-0.4, -0.3, -0.4], max: [2.4, 1.3, 1.6]}"});
  const BuiltCase half = with({"domain={min: [-0.4, 0.5, -0.4], max: [2.4, 1.3, 1.6]}", "symmetry=[ymin]"});
  Simulation a = make(whole), b = make(half);
  const double z0 = a.bodies()->state(0).x[2], offset = 0.05;
  double heave_diff = 0, pitch_diff = 0, heave_range = 0;
  while (a.time() < 1.0) {
    const double t = a.time() + 0.01;
    step_to(a, t);
    step_to(b, t);
    const bodies::BodyState sa = a.bodies()->state(0), sb = b.bodies()->state(0);
    heave_diff = std::max(heave_diff, std::fabs(sa.x[2] - sb.x[2]));
    pitch_diff = std::max(pitch_diff, std::fabs(std::atan2(sa.R[0][2], sa.R[0][0]) - std::atan2(sb.R[0][2], sb.R[0][0])));
    heave_range = std::max(heave_range, std::fabs(sa.x[2] - z0));
    ASSERT_EQ(sb.x[1], half.bodies.bodies[0].body.cog[1]); // no sway
  }
  std::printf("[ measured ] floating box: heave difference %.3g m (of a %.3g m release, %.3g m travel), pitch %.3g rad\n",
              heave_diff, offset, heave_range, pitch_diff);
  EXPECT_GT(heave_range, 0.5 * offset); // it did fall towards its equilibrium
  EXPECT_LT(heave_diff, 0.01 * offset);
}

// cases/hull-obstacle-3d.yaml at dp = 0.05 m with the hull's centre plane moved to y = 0.5 (between
// particle columns): the half y in [0.5, 1] against the whole, over 0.5 s of the current.
TEST(MirrorRuns, CaptiveHullHalfMatchesTheWhole) {
  const std::vector<std::string> common = {"dp=0.05", "geometry.2.obstacle.transform.1.translate=[2.65, 0.5, 0.4297]"};
  auto with = [&](std::vector<std::string> more) {
    more.insert(more.begin(), common.begin(), common.end());
    return build_case(test::load_case("cases/hull-obstacle-3d.yaml", more));
  };
  const BuiltCase whole = with({});
  const BuiltCase half = with({"domain.min=[-0.7, 0.5, -0.3]", "periodic=[]", "symmetry=[ymin, ymax]"});
  Simulation a = make(whole), b = make(half);
  const double H = 0.5;
  double level_diff = 0;
  for (double t = 0.1; t <= 0.5 + 1e-9; t += 0.1) {
    step_to(a, t);
    step_to(b, t);
    for (double x : {1.2, 2.0, 3.0})
      for (double y : {0.5, 0.62, 0.75})
        level_diff = std::max(level_diff, std::fabs(water_level(a, x, y, 0, 1.0, 0.025) - water_level(b, x, y, 0, 1.0, 0.025)) / H);
  }
  std::printf("[ measured ] captive hull: level difference %.2g of the depth\n", level_diff);
  EXPECT_LT(level_diff, 0.005);
}
