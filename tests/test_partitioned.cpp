// Partitioned runs: the same case on 1, 2 and 3 ranks (ctest runs this file under
// mpirun -np 1, 2 and 3) gives bit for bit the particles of the plain whole-domain simulation.
// Every rank also steps the whole domain itself and compares the gathered sub-domains with it:
// positions, velocities and densities must be equal as numbers (tolerance 0), as must the time,
// the time step and the particle count. Reference: the whole-domain Simulation, whose cells hold
// their particles in id order (CellSorter), as every sub-domain's do.
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <unordered_map>

#include "froude/parallel/comm.hpp"
#include "froude/parallel/partitioned_simulation.hpp"
#include "froude/setup/case_builder.hpp"
#include "device_test_support.hpp"
#include "partitioned_test_support.hpp"
#include "test_support.hpp"

namespace froude {
namespace {

parallel::Comm* g_comm = nullptr; // the world of this test process, made in main

// Steps the case `steps` times both ways (moving the cuts to `moved` half way when given) and
// expects the same particles.
// Returns the particles that changed rank on the way (summed over ranks).
// `balance`: the measured-time rebalancing (off by default, so the migrations are the flow's).
std::uint64_t expect_same_as_whole(const std::string& file, const std::vector<std::string>& overrides, int steps,
                                   bool move_cuts = false, parallel::BalancePolicy balance = {0, 0, 0}) {
  parallel::Comm& comm = *g_comm;
  const BuiltCase b = build_case(test::load_case(file, overrides));

  const BodySystemSpec* bodies = b.bodies.bodies.empty() ? nullptr : &b.bodies;
  Simulation whole(b.physics, b.particles, b.domain, b.open_boundaries, bodies);
  parallel::PartitionedSimulation part(comm, b.physics, b.particles, b.domain, bodies, b.open_boundaries, {}, nullptr,
                                       balance);
  const int columns = part.slabs().columns();
  for (int s = 0; s < steps; ++s) {
    whole.step();
    part.step();
    if (whole.instability() || part.sim().instability()) {
      ADD_FAILURE() << "unstable at step " << s;
      return 0;
    }
    if (move_cuts && s == steps / 2 && comm.size() > 1) {
      // Uneven cuts: the first slab a quarter of its even share.
      parallel::Slabs moved = part.slabs();
      moved.cut[1] = std::max(1, moved.cut[1] / 4);
      part.repartition(moved);
    }
  }
  const parallel::ParticleSet all = parallel::gather_all(comm, part.sim().particles(), part.sim().verlet_history());
  const test::Mismatch m = test::compare(whole.particles(), all.store);
  EXPECT_EQ(all.store.size(), whole.particles().size());
  EXPECT_EQ(all.store.boundary_count(), whole.particles().boundary_count());
  EXPECT_EQ(m.missing, 0u);
  EXPECT_EQ(m.count, 0u) << "particles that differ; worst |dx| + |dz| = " << m.worst_position;
  EXPECT_EQ(part.sim().time(), whole.time());
  EXPECT_EQ(part.sim().last_dt(), whole.last_dt());
  EXPECT_EQ(part.global_clock().excluded, whole.excluded());
  if (const FloatingBodies* fb = whole.bodies()) { // the bodies' motion, on every rank
    for (std::size_t k = 0; k < fb->size(); ++k) {
      const bodies::BodyState w = fb->state(k), p = part.sim().bodies()->state(k);
      for (int a = 0; a < 3; ++a) {
        EXPECT_EQ(w.x[a], p.x[a]) << "body " << k << " CoG axis " << a;
        EXPECT_EQ(w.v[a], p.v[a]) << "body " << k << " velocity axis " << a;
        EXPECT_EQ(w.w[a], p.w[a]) << "body " << k << " rotation rate axis " << a;
        EXPECT_EQ(fb->fluid_wrench(k).f[a], part.sim().bodies()->fluid_wrench(k).f[a]) << "body " << k << " force";
        EXPECT_EQ(fb->fluid_wrench(k).m[a], part.sim().bodies()->fluid_wrench(k).m[a]) << "body " << k << " moment";
      }
    }
  }
  const auto loads = part.loads();
  const std::uint64_t migrants = comm.sum(part.link().stats().migrants_sent);
  if (balance.check_every > 0 && comm.size() > 1) {
    EXPECT_GT(part.rebalances(), 0) << "the balance policy never moved the cuts";
  }
  if (comm.rank() == 0) {
    std::printf("%s on %d ranks (%d columns): %zu particles, %d steps, %llu migrations, owned/ghosts per rank:",
                file.c_str(), comm.size(), columns, all.store.size(), steps, (unsigned long long)migrants);
    for (const auto& l : loads) std::printf(" %.0f/%.0f", l.owned, l.ghosts);
    std::printf("\n");
  }
  return migrants;
}

TEST(Partitioned, DamBreak3dSameAsWholeDomain) {
  expect_same_as_whole("cases/dambreak-3d.yaml", {"dp=0.05"}, 100);
}

TEST(Partitioned, DamBreakSurgeAcrossTheCuts) {
  // 0.36 s of the 2-D collapse: the surge crosses the cuts, so particles change owner every step.
  const std::uint64_t migrants = expect_same_as_whole("cases/dambreak-2d.yaml", {"dp=0.04"}, 1500);
  if (g_comm->size() > 1) {
    EXPECT_GT(migrants, 20u);
  }
}

TEST(Partitioned, FloatingBoxAcrossTheCuts) {
  // The body's particles are on every rank; its load is summed cell by cell over the ranks in cell
  // order, as the whole domain sums it. The cuts move half way (the body state travels too).
  expect_same_as_whole("cases/floating-box-2d.yaml", {"dp=0.02"}, 300, true);
}

TEST(Partitioned, FloatingBox3d) {
  expect_same_as_whole("cases/floating-box-3d.yaml", {"dp=0.04"}, 60);
}

TEST(Partitioned, Channel3dWithPeriodicSidesAndOpenBoundaries) {
  // Inlet and outlet each whole on one rank (the cuts go round them); created particles numbered
  // in the whole domain's order; periodic side walls (y) inside every slab.
  expect_same_as_whole("cases/channel-3d.yaml", {"dp=0.0833333333333333"}, 150);
}

TEST(Partitioned, Channel2dCurrentThroughTheCuts) {
  const std::uint64_t migrants = expect_same_as_whole("cases/channel-2d.yaml", {"dp=0.04"}, 600);
  if (g_comm->size() > 1) {
    EXPECT_GT(migrants, 100u) << "the current carries particles across the cuts";
  }
}

TEST(Partitioned, PeriodicPoiseuilleAcrossTheSeam) {
  // Periodic in x: the first and last slabs are neighbours across the seam.
  expect_same_as_whole("cases/poiseuille-2d.yaml",
                       {"domain={min: [0, -0.0003], max: [0.002, 0.0013]}",
                        "geometry=[{wall: {min: [0, 0], max: [0.002, 0.001], faces: [bottom, top], layers: 4}}, "
                        "{fluid: {min: [0, 0], max: [0.002, 0.001]}}]"},
                       100);
}

TEST(Partitioned, VerletDamBreakWithCutsMovedHalfWay) {
  // Verlet's history travels with the particles; the cuts move half way, and the balance policy
  // (threshold 1: any imbalance) moves them again every 40 steps from the measured times.
  expect_same_as_whole("cases/dambreak-2d.yaml", {"dp=0.04", "physics.integrator=verlet"}, 120, true, {40, 1.0, 40});
}

TEST(Partitioned, MirrorPlaneOnTheFirstSlab) {
  // The left wall replaced by a mirror plane at x = 0: the first slab holds the images' sources.
  expect_same_as_whole("cases/dambreak-2d.yaml",
                       {"dp=0.04", "lattice=centred", "domain={min: [0, -0.2], max: [4.2, 3.2]}", "symmetry=[xmin]",
                        "geometry=[{wall: {min: [0, 0], max: [4.0, 3.0], faces: [right, bottom], layers: 1}}, "
                        "{fluid: {min: [0, 0], max: [1.0, 2.0]}}]"},
                       100, true);
}

// mDBC: every boundary particle's ghost node reads the fluid a few dp into the flow, so
// the slabs' halo widens to cover it (halo_columns_for) and each rank sends the walls it set to
// the ranks whose halo holds them. The same bit-for-bit comparison as above.
TEST(Partitioned, MdbcFloatingBoxAcrossTheCuts) {
  // The body's particles change owner as it moves; the cuts move half way; the body's
  // accelerations (in the pressure clone) travel with its state.
  expect_same_as_whole("cases/floating-box-2d.yaml", {"dp=0.025", "physics.boundary=mdbc"}, 300, true);
}

TEST(Partitioned, MdbcChannelWithOpenBoundariesAndAMovingFloor) {
  const std::uint64_t migrants =
      expect_same_as_whole("cases/channel-2d.yaml", {"dp=0.04", "physics.boundary=mdbc"}, 400);
  if (g_comm->size() > 1) {
    EXPECT_GT(migrants, 50u) << "the current carries particles across the cuts";
  }
}

TEST(Partitioned, MdbcPeriodicPoiseuilleAcrossTheSeam) {
  // Ghost nodes of the walls near the seam sample the fluid on the far side of the domain.
  expect_same_as_whole("cases/poiseuille-2d.yaml",
                       {"physics.boundary=mdbc", "physics.wall_slip=no_slip",
                        "domain={min: [0, -0.0003], max: [0.002, 0.0013]}",
                        "geometry=[{wall: {min: [0, 0], max: [0.002, 0.001], faces: [bottom, top], layers: 4}}, "
                        "{fluid: {min: [0, 0], max: [0.002, 0.001]}}]"},
                       100);
}

TEST(Partitioned, MdbcHaloIsWiderThanOneColumn) {
  // The walls' three layers put the deepest ghost nodes 5 dp from their particles (the interface
  // dp/2 outside the outermost layer), beyond one column of cells: DBC keeps its one column.
  for (const char* model : {"dbc", "mdbc"}) {
    const BuiltCase b = build_case(test::load_case("cases/floating-box-2d.yaml", {"dp=0.025",
                                                   std::string("physics.boundary=") + model}));
    parallel::PartitionedSimulation part(*g_comm, b.physics, b.particles, b.domain, &b.bodies, {});
    if (std::string(model) == "dbc") {
      EXPECT_EQ(part.slabs().halo, 1);
    } else {
      EXPECT_GE(part.slabs().halo, 2);
    }
  }
}

// The device backend cut into the same slabs, against its own whole-domain run. The device keeps
// a cell's particles in the order they came (migrants after the rest), not in id order, so its
// sums' order and their rounding differ from the whole domain's: the comparison takes the
// tolerances of the device against the CPU backend (device_test_support.hpp), with the same
// time, particle count and losses.
void expect_device_close_to_whole(const std::string& file, const std::vector<std::string>& overrides, int steps,
                                  bool move_cuts = false, test::Tolerance tol = {}) {
  parallel::Comm& comm = *g_comm;
  BuiltCase b = build_case(test::load_case(file, overrides));
  b.physics.backend = BackendKind::device;
  const BodySystemSpec* bodies = b.bodies.bodies.empty() ? nullptr : &b.bodies;
  Simulation whole(b.physics, b.particles, b.domain, b.open_boundaries, bodies);
  parallel::PartitionedSimulation part(comm, b.physics, b.particles, b.domain, bodies, b.open_boundaries, {}, nullptr,
                                       {0, 0, 0});
  ASSERT_STREQ(part.sim().backend_name(), "device");
  for (int s = 0; s < steps; ++s) {
    whole.step();
    part.step();
    if (whole.instability() || part.sim().instability()) {
      ADD_FAILURE() << "unstable at step " << s;
      return;
    }
    if (move_cuts && s == steps / 2 && comm.size() > 1) {
      parallel::Slabs moved = part.slabs();
      moved.cut[1] = std::max(1, moved.cut[1] / 4);
      part.repartition(moved);
    }
  }
  const parallel::ParticleSet all = parallel::gather_all(comm, part.sim().particles(), part.sim().verlet_history());
  test::Difference d;
  test::particle_difference(b.physics, whole.particles(), all.store, d);
  d.time = std::fabs(part.sim().time() - whole.time()) / whole.time();
  d.body = test::body_difference(b.physics, whole.bodies(), part.sim().bodies());
  d.cpu_pairs = whole.interactions();
  d.device_pairs = part.global_clock().interactions;
  if (comm.rank() == 0)
    std::printf("%s on %d ranks, device: position %.2e dp, velocity %.2e, density %.2e, time %.1e, body %.1e dp\n",
                file.c_str(), comm.size(), d.position, d.velocity, d.density, d.time, d.body);
  test::expect_fields_within(d, tol);
  EXPECT_EQ(part.global_clock().excluded, whole.excluded());
}

TEST(Partitioned, DeviceDamBreakSurgeAcrossTheCuts) {
  expect_device_close_to_whole("cases/dambreak-2d.yaml", {"dp=0.04"}, 600);
}

TEST(Partitioned, DeviceMdbcFloatingBoxWithCutsMovedHalfWay) {
  expect_device_close_to_whole("cases/floating-box-2d.yaml", {"dp=0.025", "physics.boundary=mdbc"}, 200, true);
}

TEST(Partitioned, DeviceChannelWithOpenBoundaries) {
  // The outlet's corrected interpolation amplifies the rounding of the sums' order in density
  // (as against the CPU backend: test_device_backend.cpp's channel): 6e-4 after 300 steps on 3 ranks.
  test::Tolerance tol;
  tol.density = 1e-2;
  expect_device_close_to_whole("cases/channel-2d.yaml", {"dp=0.04"}, 300, false, tol);
}

TEST(Partitioned, DeviceVerletMirrorPlane) {
  expect_device_close_to_whole("cases/dambreak-2d.yaml",
                               {"dp=0.04", "physics.integrator=verlet", "lattice=centred",
                                "domain={min: [0, -0.2], max: [4.2, 3.2]}", "symmetry=[xmin]",
                                "geometry=[{wall: {min: [0, 0], max: [4.0, 3.0], faces: [right, bottom], layers: 1}}, "
                                "{fluid: {min: [0, 0], max: [1.0, 2.0]}}]"},
                               200);
}

TEST(Partitioned, DevicePeriodicPoiseuilleMdbcAcrossTheSeam) {
  expect_device_close_to_whole("cases/poiseuille-2d.yaml",
                               {"physics.boundary=mdbc", "physics.wall_slip=no_slip",
                                "domain={min: [0, -0.0003], max: [0.002, 0.0013]}",
                                "geometry=[{wall: {min: [0, 0], max: [0.002, 0.001], faces: [bottom, top], layers: 4}}, "
                                "{fluid: {min: [0, 0], max: [0.002, 0.001]}}]"},
                               100);
}

} // namespace
} // namespace froude

int main(int argc, char** argv) { return froude::test::run_tests_on_every_rank(argc, argv, froude::g_comm); }
