// Open boundaries: the first-order corrected interpolation reproduces linear fields exactly (also
// one-sided, next to a free surface or the threshold), falls back to Shepard where it must; time
// series; and the coarse channel (cases/channel-2d.yaml at dp = 0.05 m, so that the 0.5 m depth
// is a whole number of particle rows) holds depth, speed and mass balance (the channel's acceptance
// tolerances: depth within max(2 %, dp/H), at CI cost).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "froude/boundaries/corrected_interpolation.hpp"
#include "froude/boundaries/open_boundary.hpp"
#include "froude/gauges/gauges.hpp"
#include "froude/io/input_error.hpp"
#include "test_support.hpp"

using namespace froude;

namespace {

// A block of fluid 0 <= x, z < 0.4 (dp = 0.02, h = 2 dp) with velocity and density linear in x, z.
struct LinearField {
  BuiltCase b;
  Simulation sim;
  static double u(double x, double z) { return 1.0 + 2.0 * x - 3.0 * z; }
  static double rho(double x, double z) { return 1000.0 + 5.0 * x + 7.0 * z; }
  LinearField()
      : b(build_case(parse_case("dp: 0.02\nphysics: {gravity: [0, 0], reference_speed: 1, hydrostatic_fluid: false}\n"
                                "geometry:\n  - fluid: {min: [0, 0], max: [0.4, 0.4]}\n",
                                "linear.yaml"))),
        sim(b.physics, set_fields(b.particles), b.domain) {}
  static ParticleStore set_fields(ParticleStore s) {
    for (std::size_t i = 0; i < s.size(); ++i) {
      s.vx[i] = float(u(s.x[i], s.z[i]));
      s.rho[i] = float(rho(s.x[i], s.z[i]));
    }
    return s;
  }
  sph::CorrectedSample at(double x, double z, double thr = 1e-3) const {
    const double p[3] = {x, 0, z};
    return corrected_interpolation(sim.particles(), sim.grid(), sim.fluid_cells(), sim.params(), p, thr);
  }
};

} // namespace

TEST(CorrectedInterpolation, ReproducesLinearFieldsInsideAndNearEdges) {
  const LinearField f;
  // Inside, near the top surface (one-sided in z) and near the left edge (one-sided in x).
  for (const auto& [x, z] : {std::pair{0.2, 0.2}, std::pair{0.21, 0.385}, std::pair{0.015, 0.2}}) {
    const sph::CorrectedSample g = f.at(x, z);
    ASSERT_TRUE(g.first_order) << x << ", " << z;
    EXPECT_NEAR(g.value[0], LinearField::u(x, z), 1e-4) << x << ", " << z;
    EXPECT_NEAR(g.gradient[0][0], 2.0, 1e-3);
    EXPECT_NEAR(g.gradient[0][2], -3.0, 1e-3);
    EXPECT_NEAR(g.value[3], LinearField::rho(x, z), 1e-3);
    // Extrapolated a distance out of the fluid, as to a buffer particle: still exact.
    const double ghost[3] = {x, 0, z}, out[3] = {x - 0.1, 0, z};
    EXPECT_NEAR(g.at(0, ghost, out), LinearField::u(x - 0.1, z), 1e-3);
  }
  // Shepard (zeroth order) alone is off at an edge: the correction is what makes it exact.
  const sph::CorrectedSample s = f.at(0.015, 0.2, 1e30);
  EXPECT_FALSE(s.first_order);
  EXPECT_GT(std::fabs(s.value[0] - LinearField::u(0.015, 0.2)), 1e-3);
  // Beyond the support of every particle: no neighbours.
  EXPECT_EQ(f.at(1.0, 1.0).neighbours, 0);
}

TEST(OpenBoundaries, TimeSeriesInterpolatesAndHolds) {
  TimeSeries t{{{0.0, 1.0}, {1.0, 3.0}, {2.0, 2.0}}};
  EXPECT_DOUBLE_EQ(t.at(-1), 1.0);
  EXPECT_DOUBLE_EQ(t.at(0.5), 2.0);
  EXPECT_DOUBLE_EQ(t.at(1.5), 2.5);
  EXPECT_DOUBLE_EQ(t.at(9), 2.0);
}

TEST(OpenBoundaries, CaseChecks) {
  const std::string base = "dp: 0.05\ndomain: {min: [-0.5, -0.2], max: [2, 1]}\ngeometry:\n"
                           "  - fluid: {min: [0, 0], max: [1, 0.5]}\nopen_boundaries:\n";
  auto message = [&](const std::string& zone) {
    try {
      parse_case(base + zone, "ob.yaml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("  - {name: in, point: [0, 0], direction: [0, 0], velocity: extrapolated}\n")
                .find("key 'open_boundaries.0.direction': expected a non-zero vector"),
            std::string::npos);
  EXPECT_NE(message("  - {name: in, point: [0, 0], direction: [1, 0], velocity: fixed}\n")
                .find("key 'open_boundaries.0.velocity': expected a map with its value"),
            std::string::npos);
  EXPECT_NE(message("  - {name: in, point: [0, 0], direction: [1, 0], velocity: {type: series, file: none.csv}}\n")
                .find("a readable CSV file"),
            std::string::npos);
  EXPECT_NE(message("  - {name: in, point: [0, 0], direction: [1, 0], velocity: {type: fast}}\n")
                .find("expected one of fixed, series, profile, extrapolated, got 'fast'"),
            std::string::npos);
  EXPECT_EQ(message("  - {name: in, point: [0, 0], direction: [1, 0], velocity: {type: fixed, value: 1}, "
                    "level: {type: fixed, z: 0.5}}\n"),
            "accepted");
  // A buffer reaching past the domain would lose every particle created at its back.
  try {
    build_case(parse_case(base + "  - {name: in, point: [0, 0], direction: [1, 0], layers: 12, "
                                 "velocity: {type: fixed, value: 1}, level: {type: fixed, z: 0.5}}\n",
                          "ob.yaml"));
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("reaches outside the domain"), std::string::npos) << e.what();
  }
}

TEST(OpenBoundaries, BuffersFillLayersBehindTheThreshold) {
  // channel-2d at dp = 0.05: h = 1.41 dp, so ceil(2h/dp) + 1 = 4 layers of 10 rows per zone.
  const BuiltCase b = build_case(test::load_case("cases/channel-2d.yaml", {"dp=0.05"}));
  std::size_t in = 0, out = 0;
  const ParticleStore& s = b.particles;
  for (std::size_t i = s.fluid_begin(); i < s.size(); ++i) {
    if (s.kind[i] == buffer_kind(0)) { ++in; EXPECT_TRUE(s.x[i] < 0 && s.x[i] > -0.2 && s.z[i] > 0); }
    if (s.kind[i] == buffer_kind(1)) { ++out; EXPECT_TRUE(s.x[i] > 5.2 && s.x[i] < 5.4 && s.z[i] > 0); }
  }
  EXPECT_EQ(b.open_boundaries[0].layers, 4);
  EXPECT_EQ(in, 40u);
  EXPECT_EQ(out, 40u);
  // A zone with a vertical normal (inflow through the floor of the fluid box) fills below it.
  const BuiltCase v = build_case(parse_case(
      "dp: 0.05\ndomain: {min: [-1, -1], max: [2, 2]}\ngeometry:\n  - fluid: {min: [0, 0], max: [1, 0.5]}\n"
      "open_boundaries:\n  - {name: up, point: [0, 0], direction: [0, 1], velocity: {type: fixed, value: 0.1},"
      " level: {type: fixed, z: 0.5}, layers: 3}\n",
      "up.yaml"));
  std::size_t n = 0;
  for (std::size_t i = v.particles.fluid_begin(); i < v.particles.size(); ++i)
    if (v.particles.kind[i] == buffer_kind(0)) {
      ++n;
      EXPECT_LT(v.particles.z[i], 0.0);
      EXPECT_GT(v.particles.z[i], -0.15);
      EXPECT_NEAR(v.particles.vz[i], 0.1f, 1e-6);
    }
  EXPECT_EQ(n, 3u * 20u);
}

TEST(OpenBoundaries, ImposedVelocitySmoothedAtTheThreshold) {
  // Inlet 3.0 m/s with smoothing 0.1 m into fluid that starts at 2.0 m/s: deeper than 0.1 m the
  // buffer moves at 3.0, the row next to the threshold (0.025 m behind it, weight 0.25) at
  // 0.25 x 3.0 + 0.75 x 2.0 = 2.25 m/s.
  const BuiltCase b = build_case(test::load_case(
      "cases/channel-2d.yaml", {"dp=0.05", "geometry.1.fluid.velocity=[2.0, 0]",
                                "open_boundaries.0.velocity={type: fixed, value: 3.0, smoothing: 0.1}"}));
  const Simulation sim(b.physics, b.particles, b.domain, b.open_boundaries);
  const ParticleStore& s = sim.particles();
  int deep = 0, near = 0;
  for (std::size_t i = s.fluid_begin(); i < s.size(); ++i) {
    if (s.kind[i] != buffer_kind(0) || s.z[i] < 0.1 || s.z[i] > 0.4) continue;
    if (s.x[i] < -0.1) { EXPECT_FLOAT_EQ(s.vx[i], 3.0f); ++deep; }
    if (s.x[i] > -0.03) { EXPECT_NEAR(s.vx[i], 2.25, 0.02) << s.x[i] << ", " << s.z[i]; ++near; }
  }
  EXPECT_GT(deep, 0);
  EXPECT_GT(near, 0);
}

TEST(Channel2d, CoarseCurrentHoldsDepthSpeedAndMassBalance) {
  const BuiltCase b = build_case(test::load_case("cases/channel-2d.yaml", {"dp=0.05"}));
  Simulation sim(b.physics, b.particles, b.domain, b.open_boundaries);
  const double dp = 0.05, H = 0.5, U = 3.0;
  double level_err = 0, u_err = 0;
  std::uint64_t in_at_1 = 0, out_at_1 = 0;
  const std::size_t n0 = sim.particles().size();
  double next = 0.5;
  while (sim.time() < 3.0) {
    sim.step();
    ASSERT_FALSE(sim.instability()) << sim.instability()->what << ": " << sim.instability()->detail;
    if (sim.time() >= 1.0 && in_at_1 == 0) {
      in_at_1 = sim.open_boundaries().counters().particles_in;
      out_at_1 = sim.open_boundaries().counters().particles_out;
    }
    if (sim.time() < next) continue;
    next += 0.1;
    if (sim.time() < 1.0) continue;
    for (double x : {1.0, 2.6, 4.2})
      level_err = std::max(level_err, std::fabs(water_level(sim, x, 0, 0, 1.0, 0.5 * dp) - H) / H);
    const double p[3] = {2.6, 0, 0.25};
    u_err = std::max(u_err, std::fabs(sample_point(sim, p).velocity[0] - U) / U);
  }
  const auto& c = sim.open_boundaries().counters();
  const double t = sim.time() - 1.0;
  const double ideal = U * H / (dp * dp) * t; // particles per second in 2-D, times the window
  std::printf("level error %.4f, speed error %.4f, in %.0f / ideal %.0f, out %.0f\n", level_err, u_err,
              double(c.particles_in - in_at_1), ideal, double(c.particles_out - out_at_1));
  EXPECT_LT(level_err, 0.02); // the acceptance is max(2 %, dp/H); 2 % holds at this resolution
  EXPECT_LT(u_err, 0.02);
  EXPECT_NEAR(double(c.particles_in - in_at_1), ideal, 0.02 * ideal);
  EXPECT_NEAR(double(c.particles_out - out_at_1), double(c.particles_in - in_at_1), 0.01 * ideal);
  EXPECT_LT(std::fabs(double(sim.particles().size()) - double(n0)), 0.01 * double(n0));
}

TEST(Channel3d, CoarseCurrentWithPeriodicSidesHoldsDepthAndSpeed) {
  // cases/channel-3d.yaml at dp = 1/12 m (12 particles across the 1 m periodic width, 6 deep), 1 s.
  const BuiltCase b = build_case(test::load_case("cases/channel-3d.yaml", {"dp=0.0833333333333333"}));
  Simulation sim(b.physics, b.particles, b.domain, b.open_boundaries);
  const double dp = 1.0 / 12, H = 0.5, U = 3.0;
  double level_err = 0, u_err = 0;
  double next = 0.5;
  while (sim.time() < 1.0) {
    sim.step();
    ASSERT_FALSE(sim.instability()) << sim.instability()->what << ": " << sim.instability()->detail;
    if (sim.time() < next) continue;
    next += 0.1;
    for (double x : {1.0, 2.6, 4.2})
      for (double y : {0.04, 0.5}) // one line next to the periodic seam
        level_err = std::max(level_err, std::fabs(water_level(sim, x, y, 0, 1.0, 0.5 * dp) - H) / H);
    const double p[3] = {2.6, 0.5, 0.25};
    u_err = std::max(u_err, std::fabs(sample_point(sim, p).velocity[0] - U) / U);
  }
  const auto& c = sim.open_boundaries().counters();
  const double ideal = U * H * 1.0 / (dp * dp * dp) * sim.time(); // particles per second in 3-D
  std::printf("3-D: level error %.4f, speed error %.4f, in %.0f / ideal %.0f, out %.0f\n", level_err, u_err,
              double(c.particles_in), ideal, double(c.particles_out));
  EXPECT_LT(level_err, std::max(0.02, dp / H)); // the acceptance: max(2 %, dp/H)
  EXPECT_LT(u_err, 0.02);
  EXPECT_NEAR(double(c.particles_in), ideal, 0.02 * ideal);
  EXPECT_NEAR(double(c.particles_out), double(c.particles_in), 0.01 * ideal);
}
