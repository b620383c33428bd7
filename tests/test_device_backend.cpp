// The device backend against the CPU backend: the same case stepped 100 times by
// both, every particle compared by id. Here the device backend runs its OpenMP build (the CUDA
// build runs the same source on a GPU: bench/device-check.sh). The two sum each particle's
// neighbours in a different order (the CPU loops fold 16 SIMD lanes), so they differ by float
// rounding that the flow then carries; the issue's tolerance: every field within 5e-4 of its
// scale after 100 steps (positions: dp; velocities: the largest speed; density: the largest
// departure from rho0, at least rho0 v^2 / c0^2 ... taken as 1e-3 rho0 when the flow is slower).
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>
#include <vector>

#include "froude/setup/case_builder.hpp"
#include "froude/setup/case_reader.hpp"
#include "froude/io/input_error.hpp"
#include "froude/solver/simulation.hpp"
#include "device_test_support.hpp"

using namespace froude;
using namespace froude::test;

// DBC walls, artificial viscosity, Fourtakas diffusion, Symplectic: the 2-D dam break (3-D in
// test_device_backend_3d.cpp).
TEST(DeviceBackend, DamBreakMatchesTheCpuBackend) {
  expect_equivalent("dam break 2-D", from_file("cases/dambreak-2d.yaml", {"dp=0.02"}));
}

// Verlet with its Euler step, the cubic spline, Molteni-Colagrossi diffusion with walls.
TEST(DeviceBackend, VerletCubicMolteniMatchesTheCpuBackend) {
  expect_equivalent("dam break 2-D verlet cubic molteni",
                    from_file("cases/dambreak-2d.yaml", {"dp=0.02", "physics.integrator=verlet",
                                                         "physics.kernel=cubic",
                                                         "physics.density_diffusion=molteni-colagrossi",
                                                         "physics.diffusion_with_walls=true"}));
}

// Laminar viscosity with the Morris no-slip and a periodic seam: Poiseuille flow.
TEST(DeviceBackend, LaminarMorrisPeriodicMatchesTheCpuBackend) {
  expect_equivalent("poiseuille 2-D (laminar, morris, periodic)", from_file("cases/poiseuille-2d.yaml"));
}

// A mirror plane (symmetry) and the normal-only wall viscosity (3-D: test_device_backend_3d.cpp).
TEST(DeviceBackend, MirrorPlaneMatchesTheCpuBackend) {
  expect_equivalent("mirror xmin 2-D, normal wall viscosity", from_text(R"(dimensions: 2
dp: 0.02
domain: {min: [0, -0.1], max: [0.5, 0.5]}
symmetry: [xmin]
physics: {wall_viscosity: normal}
geometry:
  - wall: {min: [-0.3, 0], max: [0.4, 0.5], faces: [bottom, right], layers: 3}
  - fluid: {min: [-0.3, 0], max: [0.4, 0.24]}
)"));
}

// Fluid leaving the domain is dropped the same way on both (counted in excluded()).
TEST(DeviceBackend, ExcludesTheSameParticles) {
  const BuiltCase b = from_text(R"(dimensions: 2
dp: 0.02
domain: {min: [-0.1, -0.1], max: [0.6, 0.6]}
physics: {fixed_dt: 2e-4}
geometry:
  - wall: {min: [0, 0], max: [0.5, 0.3], faces: [bottom, left], layers: 2}
  - fluid: {min: [0, 0], max: [0.2, 0.28], velocity: [3, 0]}
)");
  Simulation cpu = make(b, BackendKind::cpu), dev = make(b, BackendKind::device);
  for (int s = 0; s < 800 && !cpu.instability() && !dev.instability(); ++s) {
    cpu.step();
    dev.step();
  }
  ASSERT_FALSE(cpu.instability());
  ASSERT_FALSE(dev.instability());
  EXPECT_GT(cpu.excluded(), 0u);
  EXPECT_EQ(cpu.excluded(), dev.excluded());
  EXPECT_EQ(cpu.particles().size(), dev.particles().size());
}

// The guard reports the same first offender on both (an absurd density limit trips at step 1).
TEST(DeviceBackend, GuardStopsLikeTheCpuBackend) {
  BuiltCase b = from_file("cases/dambreak-2d.yaml", {"dp=0.04"});
  b.physics.rho_max = b.physics.eos.rho0 * 1.0001f;
  Simulation cpu = make(b, BackendKind::cpu), dev = make(b, BackendKind::device);
  for (int s = 0; s < 50 && !cpu.instability(); ++s) cpu.step();
  for (int s = 0; s < 50 && !dev.instability(); ++s) dev.step();
  ASSERT_TRUE(cpu.instability());
  ASSERT_TRUE(dev.instability());
  EXPECT_EQ(cpu.instability()->what, dev.instability()->what);
  EXPECT_EQ(cpu.instability()->step, dev.instability()->step);
  EXPECT_EQ(cpu.instability()->id, dev.instability()->id);
}

// Floating bodies: the body particles' fluid loads summed per (cell, body) on the device, the
// bodies advanced on the host from those sums, their particles moved and re-sorted on the device.
TEST(DeviceBackend, FloatingBoxMatchesTheCpuBackend) {
  expect_equivalent("floating box 2-D", from_file("cases/floating-box-2d.yaml", {"dp=0.02"}));
}

// Joints and springs (the towing rig: slider and hinge), the body's start-up hold and ramp.
TEST(DeviceBackend, TowingRigMatchesTheCpuBackend) {
  expect_equivalent("towing rig 2-D", from_file("cases/towing-rig-2d.yaml", {"dp=0.02"}));
}

// Open boundaries: inlet and outlet buffers set from their zones on the device (the fluid at their
// ghost nodes and the outlet's measured level sampled there) and held at those values, removals
// flagged and compacted on the device, an inlet's new particles appended from the host copy. The
// outlet's buffers take their density from the fluid by first-order corrected interpolation, whose
// moment matrices (condition up to 1 / det_threshold = 1e3) amplify the backends' float rounding of
// positions; the walls under the outlet integrate it. Measured with the buffers on the host copy:
// 5.5e-4 of the density scale after 60 steps, 4.4e-3 after 200, with positions within 1e-4 dp;
// density tolerance 1e-2 at 200 steps. The second channel takes the zones' other modes: a ramped
// velocity profile blended into the fluid's near the threshold, a fixed density, a series level.
TEST(DeviceBackend, ChannelWithOpenBoundariesMatchesTheCpuBackend) {
  Tolerance tol;
  tol.density = 1e-2;
  expect_equivalent("channel 2-D (inlet, outlet)", from_file("cases/channel-2d.yaml", {"dp=0.02"}), 200, tol);
  expect_equivalent("channel 2-D (profile, fixed density)",
                    from_file("cases/channel-2d.yaml",
                              {"dp=0.02",
                               "open_boundaries.0.velocity={type: profile, table: [[0, 2.6], [0.5, 3.2]], "
                               "ramp_time: 0.02, smoothing: 0.03}",
                               "open_boundaries.0.density={type: fixed, value: 1001}",
                               "open_boundaries.1.level={type: fixed, z: 0.5}",
                               "open_boundaries.1.density=hydrostatic"}),
                    200, tol);
}

// Every stage of a step runs in device memory: the open boundaries (levels, buffers, conversions,
// creations, removals), the floating bodies and mDBC make no copy of the state to the host; the
// first read of the particles makes one. On a GPU a copy crosses the bus (about 100 B a particle).
TEST(DeviceBackend, StepsWithoutCopiesToTheHost) {
  for (const auto& [what, b] :
       {std::pair{"channel 2-D", from_file("cases/channel-2d.yaml", {"dp=0.04"})},
        std::pair{"floating box 2-D mDBC", from_file("cases/floating-box-2d.yaml", {"dp=0.04", "physics.boundary=mdbc"})}}) {
    SCOPED_TRACE(what);
    Simulation dev = make(b, BackendKind::device);
    for (int s = 0; s < 100; ++s) dev.step();
    ASSERT_FALSE(dev.instability());
    EXPECT_EQ(dev.host_copies(), 0u);
    EXPECT_GT(dev.particles().size(), 0u);
    EXPECT_EQ(dev.host_copies(), 1u);
  }
  // The channel's zones did their work on the device: particles released, converted, removed.
  Simulation ch = make(from_file("cases/channel-2d.yaml", {"dp=0.04"}), BackendKind::device);
  for (int s = 0; s < 300; ++s) ch.step();
  const OpenBoundaryCounters c = ch.clock().open_boundaries;
  EXPECT_GT(c.particles_in, 0u);
  EXPECT_GT(c.particles_out, 0u);
  EXPECT_GT(c.removed, 0u);
}

// mDBC: the walls' densities and velocities from their ghost nodes (summed on the device), the
// pair pass with those velocities and no wall continuity; on a floating body too. The box starts
// at rest, so the velocity scale (the largest speed, about 0.1 m/s after 100 steps) is small and
// the summation order's rounding weighs more in it: the no-slip box measured 7.1e-4 to 8.6e-4 of
// it (9e-5 m/s), the free-slip one 4.1e-4 (release build), 4.4e-4 (sanitizers at -O2) and
// 6.3e-4 (sanitizers at -O1): tolerance 3e-3 for both; positions within 5e-6 dp.
TEST(DeviceBackend, MdbcMatchesTheCpuBackend) {
  expect_equivalent("dam break 2-D mDBC", from_file("cases/dambreak-2d.yaml", {"dp=0.02", "physics.boundary=mdbc"}));
  Tolerance tol;
  tol.velocity = 3e-3;
  expect_equivalent("floating box 2-D mDBC free slip",
                    from_file("cases/floating-box-2d.yaml", {"dp=0.02", "physics.boundary=mdbc"}), 100, tol);
  expect_equivalent("floating box 2-D mDBC no-slip",
                    from_file("cases/floating-box-2d.yaml", {"dp=0.02", "physics.boundary=mdbc", "physics.wall_slip=no_slip"}),
                    100, tol);
}

// A checkpoint's state (the host copy, the clock with the open boundaries' counters, the bodies'
// state) continued on the other backend: CPU 50 steps then the device 50, and the device then the
// CPU, each against the first backend's uninterrupted 100 steps, within the equivalence tolerances
// (the channel's density as in its own test above).
TEST(DeviceBackend, ContinuesAcrossBackends) {
  struct Case { const char* what; BuiltCase b; Tolerance tol; };
  Tolerance channel;
  channel.density = 1e-2;
  std::vector<Case> cases;
  cases.push_back({"floating box 2-D", from_file("cases/floating-box-2d.yaml", {"dp=0.02"}), {}});
  cases.push_back({"channel 2-D", from_file("cases/channel-2d.yaml", {"dp=0.02"}), channel});
  for (const Case& c : cases)
    for (const BackendKind first : {BackendKind::cpu, BackendKind::device}) {
      const BackendKind second = first == BackendKind::cpu ? BackendKind::device : BackendKind::cpu;
      const std::string what = fmt::format("{}: {} then {}", c.what, first == BackendKind::cpu ? "cpu" : "device",
                                           second == BackendKind::cpu ? "cpu" : "device");
      SCOPED_TRACE(what);
      Simulation whole = make(c.b, first), part = make(c.b, first);
      for (int s = 0; s < 100; ++s) whole.step();
      for (int s = 0; s < 50; ++s) part.step();
      PhysicsParams prm = c.b.physics;
      prm.backend = second;
      const std::vector<double> body_state = part.bodies() ? part.bodies()->saved_state() : std::vector<double>{};
      Simulation rest(prm, part.particles(), c.b.domain, part.clock(), part.verlet_history(), c.b.open_boundaries,
                      c.b.bodies.bodies.empty() ? nullptr : &c.b.bodies, body_state);
      EXPECT_STREQ(rest.backend_name(), second == BackendKind::cpu ? "cpu" : "device");
      for (int s = 0; s < 50; ++s) rest.step();
      ASSERT_FALSE(rest.instability());
      EXPECT_EQ(rest.steps(), whole.steps());
      expect_within(what, first == BackendKind::cpu ? difference(whole, rest) : difference(rest, whole), c.tol);
    }
}

// A run continued from the state a checkpoint holds (the host copy, its clock and the Verlet
// history) goes on bit for bit like the uninterrupted one: the device's cell + offset positions
// survive the round trip through double (docs/running-long-jobs.md).
TEST(DeviceBackend, ContinuesFromTheHostCopyBitForBit) {
  for (const char* integrator : {"symplectic", "verlet"}) {
    SCOPED_TRACE(integrator);
    BuiltCase b = from_file("cases/dambreak-2d.yaml", {"dp=0.04", std::string("physics.integrator=") + integrator});
    b.physics.backend = BackendKind::device;
    Simulation whole(b.physics, b.particles, b.domain);
    Simulation first(b.physics, b.particles, b.domain);
    for (int s = 0; s < 60; ++s) whole.step();
    for (int s = 0; s < 30; ++s) first.step();
    Simulation second(b.physics, first.particles(), b.domain, first.clock(), first.verlet_history());
    for (int s = 0; s < 30; ++s) second.step();
    const ParticleStore& a = whole.particles();
    const ParticleStore& c = second.particles();
    ASSERT_EQ(a.size(), c.size());
    EXPECT_EQ(whole.time(), second.time());
    EXPECT_EQ(a.x, c.x);
    EXPECT_EQ(a.z, c.z);
    EXPECT_EQ(a.vx, c.vx);
    EXPECT_EQ(a.rho, c.rho);
  }
}
