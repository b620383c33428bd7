// Refinement levels on the device backend against the CPU backend: the same refined case stepped by
// both, every level's particles compared by id with the device tests' tolerances
// (device_test_support.hpp), and the coupling's counts (daughters, removals, buffers turned fluid
// and back) equal. Each level steps on its backend; the coupling (buffers sampled from the coarser
// level, passive particles from the finer, daughters spawned, particles dropped) reads and edits
// the levels' host copies (levels/refined_simulation.hpp), so both backends couple alike.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "froude/levels/refined_simulation.hpp"
#include "froude/setup/case_reader.hpp"
#include "device_test_support.hpp"

using namespace froude;
using namespace froude::test;

namespace {

RefinedSimulation refined_on(const std::string& rel, std::vector<std::string> overrides, const char* backend) {
  overrides.push_back(std::string("backend=") + backend);
  return make_refined_simulation(read_case(std::string(FROUDE_SOURCE_DIR) + "/" + rel, overrides));
}

void expect_levels_equivalent(const std::string& what, const std::string& rel, const std::vector<std::string>& overrides,
                              int steps, const Tolerance& tol = {}) {
  SCOPED_TRACE(what);
  RefinedSimulation cpu = refined_on(rel, overrides, "cpu"), dev = refined_on(rel, overrides, "device");
  for (std::size_t k = 0; k < dev.level_count(); ++k) EXPECT_STREQ(dev.level(k).backend_name(), "device");
  for (int s = 0; s < steps; ++s) {
    cpu.step();
    dev.step();
    ASSERT_FALSE(cpu.instability() || dev.instability()) << "went unstable at coarsest step " << s;
  }
  for (std::size_t k = 0; k < cpu.level_count(); ++k) {
    expect_within(what + ", level " + std::to_string(k), difference(cpu.level(k), dev.level(k)), tol);
    const LevelCounts& c = cpu.counts(k);
    const LevelCounts& d = dev.counts(k);
    std::printf("%-40s daughters %llu, removed %llu, to fluid %llu, to buffer %llu (cpu); steps %lld / %lld, "
                "%llu copies to the host\n", "", (unsigned long long)c.spawned, (unsigned long long)c.removed,
                (unsigned long long)c.entered, (unsigned long long)c.left, (long long)cpu.level(k).steps(),
                (long long)dev.level(k).steps(), (unsigned long long)dev.level(k).host_copies());
    EXPECT_EQ(c.spawned, d.spawned);
    EXPECT_EQ(c.removed, d.removed);
    EXPECT_EQ(c.dry_removed, d.dry_removed);
    EXPECT_EQ(c.entered, d.entered);
    EXPECT_EQ(c.left, d.left);
    EXPECT_EQ(cpu.level(k).steps(), dev.level(k).steps());
    // The transfers: one host copy per step of the level (the coupling reads its particles), and
    // the first one and the comparison's.
    EXPECT_LE(dev.level(k).host_copies(), std::uint64_t(dev.level(k).steps()) + 2);
  }
  EXPECT_EQ(cpu.particle_steps(), dev.particle_steps());
}

} // namespace

// Still water across the interface: buffers from the coarser level blended in time over the fine
// level's sub-steps, passive coarse particles from the fine level; the fine level has no walls.
// The velocity scale is the spurious speed (8 mm/s after 100 steps), in which the backends'
// rounding weighs more: the uniform run of this case measured 1.19e-3 of it, the levels 1.23e-3
// and 1.04e-3; tolerance 3e-3 (2.4e-5 m/s).
TEST(DeviceLevels, StillWaterMatchesTheCpuBackend) {
  Tolerance tol;
  tol.velocity = 3e-3;
  expect_levels_equivalent("still water 2-D, two levels", "tests/data/refinement/still-water-2d.yaml", {}, 100, tol);
}

// A current through the box: coarse particles entering its shell spawn daughters, fine ones
// leaving it are dropped; the open boundaries run on the coarse level. The outlet's corrected
// interpolation amplifies the rounding in density, as in DeviceBackend's channel test (whose
// tolerance this takes): the uniform run of this case measured 1.57e-3, the coarse level 6.1e-4.
TEST(DeviceLevels, ChannelMatchesTheCpuBackend) {
  Tolerance tol;
  tol.density = 1e-2;
  expect_levels_equivalent("channel 2-D, two levels", "tests/data/refinement/channel-2d.yaml", {}, 100, tol);
}

// A floating body on the fine level, its loads summed on the device, with mDBC on both levels; 50
// coarsest steps (CI's sanitizer stage: 100 took 27 s there). At 100 steps it measured positions
// 2.1e-5 dp, velocity 7.6e-6, density 4.4e-5 on the fine level, and the DBC wedge the same
// (1.9e-5, 8.1e-6, 3.7e-6).
TEST(DeviceLevels, WedgeDropMatchesTheCpuBackend) {
  expect_levels_equivalent("wedge drop 2-D, two levels, mDBC", "tests/data/refinement/wedge-drop-2d.yaml",
                           {"physics.boundary=mdbc"}, 50);
}
