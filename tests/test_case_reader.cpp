// Case reading and particle generation: counts on the two lattices, overrides, derived physics.
#include <gtest/gtest.h>

#include <cmath>

#include "froude/io/input_error.hpp"
#include "test_support.hpp"

using namespace froude;

TEST(CaseReader, DamBreak2dBenchMatchesDualSphysicsCounts) {
  // 20,000 fluid and 1,001 boundary particles, as DualSPHysics generates them.
  const BuiltCase b = build_case(test::load_case("cases/bench/dambreak-2d-dsph.yaml"));
  EXPECT_EQ(b.particles.fluid_count(), 20000u);
  EXPECT_EQ(b.particles.boundary_count(), 1001u);
  EXPECT_NEAR(b.physics.h, std::sqrt(2.0) * 0.01, 1e-12);
  EXPECT_NEAR(b.physics.eos.c0, 20 * std::sqrt(9.81 * 2.0), 1e-3);
}

TEST(CaseReader, DamBreak3dBenchCounts) {
  // About 79,200 fluid and 31,000 wall particles.
  const BuiltCase b = build_case(test::load_case("cases/bench/dambreak-3d-dsph.yaml"));
  EXPECT_EQ(b.particles.fluid_count(), 79200u);
  EXPECT_NEAR(double(b.particles.boundary_count()), 31000.0, 1000.0);
}

TEST(CaseReader, StillWaterCentredLattice) {
  const BuiltCase b = build_case(test::load_case("cases/still-water-2d.yaml"));
  EXPECT_EQ(b.particles.fluid_count(), 100u * 50u);
  EXPECT_NEAR(b.fluid.z_floor, 0.0, 1e-12);
  EXPECT_NEAR(b.fluid.z_surface, 0.5, 1e-12);
  EXPECT_NEAR(b.fluid.x_min, 0.0, 1e-12);
  // Fluid centres from dp/2; the lowest wall layer is 2.5 dp below the floor (3 layers).
  double zmin_wall = 1, zmin_fluid = 1;
  for (std::size_t i = 0; i < b.particles.size(); ++i)
    (i < b.particles.boundary_count() ? zmin_wall : zmin_fluid) =
        std::min(i < b.particles.boundary_count() ? zmin_wall : zmin_fluid, b.particles.z[i]);
  EXPECT_NEAR(zmin_fluid, 0.005, 1e-12);
  EXPECT_NEAR(zmin_wall, -0.025, 1e-12);
  // Hydrostatic initial density at the bottom: rho0 (1 + rho0 g H / B)^(1/7).
  const double B = b.physics.eos.b;
  float rho_bottom = 0;
  for (std::size_t i = b.particles.fluid_begin(); i < b.particles.size(); ++i)
    rho_bottom = std::max(rho_bottom, b.particles.rho[i]);
  EXPECT_NEAR(rho_bottom, 1000 * std::pow(1 + 1000 * 9.81 * 0.495 / B, 1 / 7.0), 1e-2);
}

TEST(CaseReader, OverridesAndDerivedSmoothingLength) {
  const CaseConfig c = test::load_case("cases/dambreak-lobovsky-2d.yaml",
                                       {"dp=0.005", "physics.alpha=0.05", "geometry.1.fluid.max=[0.3, 0.3]"});
  EXPECT_DOUBLE_EQ(c.dp, 0.005);
  EXPECT_DOUBLE_EQ(c.alpha, 0.05);
  EXPECT_DOUBLE_EQ(c.geometry[1].box.max[0], 0.3);
  const BuiltCase b = build_case(c);
  EXPECT_NEAR(b.physics.h, std::sqrt(2.0) * 0.005, 1e-12);
  EXPECT_EQ(b.particles.fluid_count(), 60u * 60u);
}

TEST(CaseReader, DefaultsDocumented) {
  const CaseConfig c = parse_case("geometry:\n  - fluid: {min: [0, 0], max: [1, 1]}\n", "t.yaml");
  EXPECT_EQ(c.dim, 2);
  EXPECT_DOUBLE_EQ(c.h_over_dp, 2.0);
  EXPECT_DOUBLE_EQ(c.alpha, 0.01);
  EXPECT_DOUBLE_EQ(c.delta, 0.1);
  EXPECT_DOUBLE_EQ(c.coefsound, 10);
  EXPECT_DOUBLE_EQ(c.cfl, 0.2);
  EXPECT_EQ(c.integrator, IntegratorType::symplectic);
  EXPECT_EQ(c.diffusion, DiffusionType::fourtakas);
}

TEST(CaseReader, GuardAndCheckpointKeys) {
  const std::string base = "geometry:\n  - fluid: {min: [0, 0], max: [1, 1]}\n";
  const CaseConfig d = parse_case(base, "t.yaml");
  EXPECT_TRUE(d.stop_on_density_limits); // docs/case-format.md: both default to stop
  EXPECT_TRUE(d.stop_on_dt_below_min);
  EXPECT_DOUBLE_EQ(d.checkpoints.every, 0);
  EXPECT_DOUBLE_EQ(d.checkpoints.every_wall_minutes, 30);
  EXPECT_EQ(d.checkpoints.keep, 3);
  const CaseConfig c = parse_case(base + "guard: {density_outside_limits: exclude, dt_below_min: clamp}\n"
                                         "checkpoints: {every: 0.5, every_wall_minutes: 0, keep: 5}\n",
                                  "t.yaml");
  EXPECT_FALSE(c.stop_on_density_limits);
  EXPECT_FALSE(c.stop_on_dt_below_min);
  EXPECT_DOUBLE_EQ(c.checkpoints.every, 0.5);
  EXPECT_DOUBLE_EQ(c.checkpoints.every_wall_minutes, 0);
  EXPECT_EQ(c.checkpoints.keep, 5);
  EXPECT_FALSE(build_case(c).physics.stop_on_density_limits);
  EXPECT_THROW(parse_case(base + "checkpoints: {keep: 0}\n", "t.yaml"), InputError);
  EXPECT_THROW(parse_case(base + "guard: {dt_below_min: ignore}\n", "t.yaml"), InputError);
}

TEST(CaseReader, OversizedGeometryRefusedBeforeAllocating) {
  // 1e-7 m spacing over a 1 m box: indices overflow the lattice key; 3-D at 0.2 mm: 1.25e11
  // particles, more than 32-bit ids can number.
  const std::string box = "geometry:\n  - fluid: {min: [0, 0], max: [1, 1]}\n";
  try {
    build_case(parse_case("dp: 1.0e-7\n" + box, "t.yaml"));
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("particle spacings from the lattice origin"), std::string::npos) << e.what();
  }
  try {
    build_case(parse_case("dimensions: 3\ndp: 2.0e-4\ngeometry:\n  - fluid: {min: [0, 0, 0], max: [1, 1, 1]}\n", "t.yaml"));
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("more than the 4,294,967,295"), std::string::npos) << e.what();
  }
}

TEST(CaseReader, SetOverrideOnAValueIsAnInputError) {
  // Found by fuzzing (tests/data/fuzz-regressions/README.md).
  const std::string base = "dp: 0.1\ngeometry:\n  - fluid: {min: [0, 0], max: [1, 1]}\n";
  EXPECT_THROW(parse_case(base, "t.yaml", {"dp.x=1"}), InputError);
  EXPECT_THROW(parse_case(base, "t.yaml", {"geometry.x.fluid=1"}), InputError);
  EXPECT_THROW(parse_case(base, "t.yaml", {"geometry.0.fluid.min.5=1"}), InputError);
  EXPECT_THROW(parse_case(base, "t.yaml", {"a..b=1"}), InputError);
  EXPECT_DOUBLE_EQ(parse_case(base, "t.yaml", {"geometry.0.fluid.max.1=2"}).geometry[0].box.max[2], 2.0);
}

// c0 follows the imposed speeds whether or not reference_speed is given (without it a
// 7 m/s current ran at c0 = 43 m/s, Mach 0.16): a current of 3 m/s in water 0.5 m deep gives
// c0 = coefsound x max(sqrt(g H), 3) = 30 m/s with coefsound 10.
TEST(CaseReader, SoundSpeedFromImposedSpeeds) {
  const std::string base = "dimensions: 2\ndp: 0.05\ndomain: {min: [-0.5, -0.5], max: [2.5, 1.5]}\nperiodic: [x]\n"
                           "physics: {coefsound: 10}\ngeometry:\n"
                           "  - wall: {min: [-0.5, 0], max: [2.5, 1], faces: [bottom], layers: 3}\n"
                           "  - fluid: {min: [-0.5, 0], max: [2.5, 0.5], velocity: [3.0, 0]}\n";
  const BuiltCase b = build_case(parse_case(base, "c.yaml"));
  EXPECT_NEAR(b.physics.eos.c0, 30.0, 1e-4);
  const BuiltCase slow = build_case(parse_case(base, "c.yaml", {"geometry.1.fluid.velocity=[0.5, 0]"}));
  EXPECT_NEAR(slow.physics.eos.c0, 10 * std::sqrt(9.81 * 0.5), 1e-3);
  const BuiltCase ref = build_case(parse_case(base, "c.yaml", {"physics.reference_speed=5"}));
  EXPECT_NEAR(ref.physics.eos.c0, 50.0, 1e-4);
}
