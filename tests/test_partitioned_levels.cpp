// Refinement levels cut into slabs (levels/partitioned_levels.hpp): the same refined case on 1, 2
// and 3 ranks (ctest runs this file under mpirun -np 1, 2 and 3) gives, level by level, bit for
// bit the particles of the whole-domain refined run, and the same coupling counts, particle-steps
// and fluid mass. Every rank also steps the whole domain itself and compares the gathered levels
// with it (tolerance 0). The cuts run through the refinement box, so buffer, passive and daughter
// particles cross them.
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>

#include "froude/levels/partitioned_levels.hpp"
#include "froude/parallel/comm.hpp"
#include "device_test_support.hpp"
#include "partitioned_test_support.hpp"
#include "test_support.hpp"

namespace froude {
namespace {

parallel::Comm* g_comm = nullptr; // the world of this test process, made in main

void step_both(RefinedSimulation& whole, RefinedSimulation& cut, int steps) {
  for (int s = 0; s < steps; ++s) {
    whole.step();
    cut.step();
    ASSERT_FALSE(whole.instability() || cut.instability()) << "unstable at coarsest step " << s;
  }
}

// Every level of the cut run gathered against the whole-domain run, as numbers.
void expect_same_levels(const std::string& file, const RefinedSimulation& whole, const PartitionedLevels& part) {
  parallel::Comm& comm = *g_comm;
  const RefinedSimulation& cut = part.sim();
  ASSERT_EQ(cut.level_count(), whole.level_count());
  for (std::size_t k = 0; k < whole.level_count(); ++k) {
    SCOPED_TRACE(testing::Message() << "level " << k);
    const Simulation& w = whole.level(k);
    const parallel::ParticleSet all = parallel::gather_all(comm, cut.level(k).particles(), cut.level(k).verlet_history());
    const test::Mismatch m = test::compare(w.particles(), all.store);
    EXPECT_EQ(all.store.size(), w.particles().size());
    EXPECT_EQ(m.missing, 0u);
    EXPECT_EQ(m.count, 0u) << "particles that differ; worst |dx| + |dz| = " << m.worst_position;
    EXPECT_EQ(cut.level(k).time(), w.time());
    EXPECT_EQ(cut.level(k).steps(), w.steps());
    EXPECT_EQ(cut.particle_steps(k), whole.particle_steps(k));
    const LevelCounts& a = whole.counts(k);
    const LevelCounts& b = cut.counts(k);
    EXPECT_EQ(b.spawned, a.spawned);
    EXPECT_EQ(b.removed, a.removed);
    EXPECT_EQ(b.dry_removed, a.dry_removed);
    EXPECT_EQ(b.entered, a.entered);
    EXPECT_EQ(b.left, a.left);
    if (comm.rank() == 0)
      std::printf("%s level %zu on %d ranks (cuts at columns%s): %zu particles, %lld steps, daughters %llu, "
                  "removed %llu, to fluid %llu, to buffer %llu, halo %d\n",
                  file.c_str(), k, comm.size(),
                  [&] {
                    std::string t;
                    const CellGrid& g = cut.level(k).grid();
                    for (int r = 1; r < comm.size(); ++r) {
                      const int col = part.slabs(k).cut[std::size_t(r)];
                      t.append(" ").append(std::to_string(col)).append(" (x ");
                      t.append(std::to_string(g.origin[0] + col * g.cell[0])).append(")");
                    }
                    return t;
                  }().c_str(),
                  all.store.size(), (long long)w.steps(), (unsigned long long)a.spawned, (unsigned long long)a.removed,
                  (unsigned long long)a.entered, (unsigned long long)a.left, part.slabs(k).halo);
  }
  EXPECT_EQ(cut.fluid_mass(), whole.fluid_mass());
  if (const FloatingBodies* fb = whole.level(whole.level_count() - 1).bodies()) {
    const FloatingBodies* pb = cut.level(cut.level_count() - 1).bodies();
    for (std::size_t k = 0; k < fb->size(); ++k)
      for (int a = 0; a < 3; ++a) {
        EXPECT_EQ(fb->state(k).x[a], pb->state(k).x[a]) << "body " << k << " CoG axis " << a;
        EXPECT_EQ(fb->state(k).v[a], pb->state(k).v[a]) << "body " << k << " velocity axis " << a;
      }
    for (std::size_t k = 1; k < whole.level_count(); ++k)
      for (int a = 0; a < 3; ++a) {
        EXPECT_EQ(cut.region(k).lo[a], whole.region(k).lo[a]) << "box " << k;
        EXPECT_EQ(cut.region(k).hi[a], whole.region(k).hi[a]) << "box " << k;
      }
  }
}

void expect_levels_same_as_whole(const std::string& file, const std::vector<std::string>& overrides, int steps) {
  const CaseConfig c = test::load_case(file, overrides);
  RefinedSimulation whole = make_refined_simulation(c);
  BuiltLevels built = build_levels(c);
  PartitionedLevels part(*g_comm, built);
  step_both(whole, part.sim(), steps);
  expect_same_levels(file, whole, part);
}

// Half way, the cut run's whole state (every level gathered, the coupling's state merged over the
// ranks: what a checkpoint holds) makes a new cut run, cut again from its own loads, which goes on
// as the whole-domain run does.
void expect_restart_same_as_whole(const std::string& file, int steps) {
  const CaseConfig c = test::load_case(file, {});
  RefinedSimulation whole = make_refined_simulation(c);
  BuiltLevels built = build_levels(c);
  std::unique_ptr<PartitionedLevels> part = std::make_unique<PartitionedLevels>(*g_comm, built);
  step_both(whole, part->sim(), steps / 2);
  const RefinedState state = part->sim().state();
  std::vector<LevelStart> starts = part->whole_levels();
  part.reset();
  const BuiltLevels again = build_levels(c);
  part = std::make_unique<PartitionedLevels>(*g_comm, again, std::move(starts), state);
  step_both(whole, part->sim(), steps - steps / 2);
  expect_same_levels(file, whole, *part);
}

// The device backend on both (its OpenMP build here): its positions are float offsets from their
// cells, which a sub-domain's cells hold in another order, so the two agree to the rounding the
// device tests allow (device_test_support.hpp), not to the bit.
void expect_device_levels_close_to_whole(const std::string& file, std::vector<std::string> overrides, int steps,
                                         const test::Tolerance& tol) {
  parallel::Comm& comm = *g_comm;
  overrides.push_back("backend=device");
  const CaseConfig c = test::load_case(file, overrides);
  RefinedSimulation whole = make_refined_simulation(c);
  BuiltLevels built = build_levels(c);
  PartitionedLevels part(comm, built);
  ASSERT_STREQ(part.sim().level(1).backend_name(), "device");
  for (int s = 0; s < steps; ++s) {
    whole.step();
    part.sim().step();
    ASSERT_FALSE(whole.instability() || part.sim().instability()) << "unstable at coarsest step " << s;
  }
  for (std::size_t k = 0; k < whole.level_count(); ++k) {
    SCOPED_TRACE(testing::Message() << "level " << k);
    const Simulation& w = whole.level(k);
    const Simulation& p = part.sim().level(k);
    const parallel::ParticleSet all = parallel::gather_all(comm, p.particles(), p.verlet_history());
    test::Difference d;
    test::particle_difference(w.params(), w.particles(), all.store, d);
    d.time = std::fabs(p.time() - w.time()) / w.time();
    d.body = test::body_difference(w.params(), w.bodies(), p.bodies());
    d.cpu_pairs = w.interactions();
    d.device_pairs = comm.sum(std::uint64_t(p.interactions())); // each rank counts its own particles' pairs
    if (comm.rank() == 0)
      std::printf("%s level %zu on %d ranks, device: position %.2e dp, velocity %.2e, density %.2e, time %.1e\n",
                  file.c_str(), k, comm.size(), d.position, d.velocity, d.density, d.time);
    test::expect_fields_within(d, tol);
    EXPECT_EQ(part.sim().counts(k).spawned, whole.counts(k).spawned);
    EXPECT_EQ(part.sim().counts(k).removed, whole.counts(k).removed);
  }
}

} // namespace

// Still water across the box's faces: buffers blended in time, passive particles, no crossing.
TEST(PartitionedLevels, StillWaterSameAsWholeDomain) {
  expect_levels_same_as_whole("tests/data/refinement/still-water-2d.yaml", {}, 100);
}

// A current through the box: daughters spawned on one rank and handed to another, fine particles
// dropped past the downstream shell, the inlet and outlet on the coarse level.
TEST(PartitionedLevels, ChannelSameAsWholeDomain) {
  expect_levels_same_as_whole("tests/data/refinement/channel-2d.yaml", {}, 300);
}

// The wedge on the fine level, its box following it down; its particles on every rank.
TEST(PartitionedLevels, FollowingWedgeSameAsWholeDomain) {
  expect_levels_same_as_whole("tests/data/refinement/wedge-drop-following-2d.yaml", {}, 100);
}

// The state a checkpoint holds, restarted on this rank count: the channel (daughters across the
// cuts) and the following wedge (the body's state, the box where the body is).
TEST(PartitionedLevels, RestartsFromTheWholeStateBitForBit) {
  expect_restart_same_as_whole("tests/data/refinement/channel-2d.yaml", 200);
  expect_restart_same_as_whole("tests/data/refinement/wedge-drop-following-2d.yaml", 100);
}

// Three levels nested.
TEST(PartitionedLevels, ThreeLevelsSameAsWholeDomain) {
  expect_levels_same_as_whole("tests/data/refinement/still-water-3-levels-2d.yaml", {}, 60);
}

// The channel on the device backend: each level's sub-domain in device memory, the halos and the
// coupling through the host copy. The outlet's corrected interpolation amplifies the rounding in
// density, as in the uniform device channel (tolerance 1e-2, as there).
TEST(PartitionedLevels, DeviceChannelCloseToWholeDomain) {
  test::Tolerance tol;
  tol.density = 1e-2;
  expect_device_levels_close_to_whole("tests/data/refinement/channel-2d.yaml", {}, 200, tol);
}

} // namespace froude

int main(int argc, char** argv) { return froude::test::run_tests_on_every_rank(argc, argv, froude::g_comm); }
