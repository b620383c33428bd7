// A run that continues another run's flow with its bodies moved (case key continue_from, what an
// equilibrium search's later captive runs do): what is carried over and what is removed, counted
// by hand; the held body's hydrostatic lift at its new draft against Archimedes and against a
// fresh run of the same attitude; the refusals (another tank, no checkpoint, an end before the
// checkpoint) with exit code 2.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "froude/io/input_error.hpp"
#include "froude/run/continued_flow.hpp"
#include "froude/run/run_loop.hpp"
#include "froude/towtank/tow_analysis.hpp"
#include "process.hpp"
#include "test_support.hpp"

using namespace froude;

namespace {

namespace fs = std::filesystem;

// A 2-D tank 1.0 m long with 0.4 m of still water (dp 0.02 m, mDBC), a box 0.2 m wide held for
// the whole run with its bottom at z = bottom (the water inside its outline removed).
std::string held_box(double bottom, double end, const std::string& extra = "", double dp = 0.02) {
  return fmt::format("name: held-box\ndimensions: 2\ndp: {}\nend_time: {}\noutput_interval: 0\n"
                     "physics: {{coefsound: 20, boundary: mdbc, hydrostatic_walls: true}}\n"
                     "geometry:\n  - fluid: {{min: [0, 0], max: [1.0, 0.4]}}\n"
                     "  - wall: {{min: [0, 0], max: [1.0, 0.6], faces: [left, right, bottom], layers: 3}}\n"
                     "bodies:\n  - name: box\n    box: {{min: [0.4, {}], max: [0.6, {}]}}\n    density: 500\n"
                     "floating: {{hold: 100, output_interval: 0.005}}\n{}",
                     dp, end, bottom, bottom + 0.16, extra);
}

struct Dir {
  fs::path root = fs::temp_directory_path() / fmt::format("froude-continued-{}", ::testing::UnitTest::GetInstance()
                                                                                     ->current_test_info()
                                                                                     ->name());
  Dir() { fs::remove_all(root); fs::create_directories(root); }
  ~Dir() { fs::remove_all(root); }
};

// Runs a case written to DIR/name/case.yaml into DIR/name.
RunReport run_in(const fs::path& dir, const std::string& text) {
  fs::create_directories(dir);
  const std::string file = (dir / "case.yaml").string();
  std::ofstream(file) << text;
  RunOptions o;
  o.output_dir = dir.string();
  o.threads = 1;
  o.source = {file, text, {}};
  return run_case(parse_case(text, file), o);
}

// The mean vertical fluid force on the box (N per metre of span) over [t0, t1].
double mean_lift(const fs::path& run, double t0, double t1) {
  const std::string f = (run / "bodies/box.csv").string();
  const CsvTable t = read_csv_table(f);
  return test::mean_between(t.column("time_s", f), t.column("fz_N", f), t0, t1);
}

} // namespace

// What a continued flow is made of, particle by particle: the checkpoint's fixed walls (their
// densities), this case's body where it now is (ids after every id the run made), the
// checkpoint's fluid less exactly the particles inside the moved box or nearer to its particles
// than the nearest fluid came to them before (both counted here by brute force).
TEST(ContinuedFlow, CarriesTheFluidAndRemovesWhatTheMovedBodyCovers) {
  Dir d;
  ASSERT_EQ(run_in(d.root / "a", held_box(0.34, 0.1)).status, RunStatus::finished);
  const CheckpointData ck = read_checkpoint(CheckpointFolder((d.root / "a/checkpoints").string(), 3).list().back());
  const std::string text = held_box(0.32, 0.2, "continue_from: ../a\n");
  const CaseConfig c = parse_case(text, (d.root / "b/case.yaml").string());
  EXPECT_EQ(fs::path(c.continue_from), (d.root / "a").lexically_normal());
  const BuiltCase b = build_case(c);
  const ParticleStore& old = ck.particles;
  auto nearest_body = [](const ParticleStore& s, double x, double z) {
    double best = 1e9;
    for (std::size_t k = 0; k < s.boundary_count(); ++k)
      if (s.body[k] != 0) best = std::min(best, std::hypot(s.x[k] - x, s.z[k] - z));
    return best;
  };
  double contact = 1e9;
  for (std::size_t i = old.fluid_begin(); i < old.size(); ++i) contact = std::min(contact, nearest_body(old, old.x[i], old.z[i]));
  // mDBC keeps still water about one dp off the body's particles (they lie dp/2 inside its surface).
  EXPECT_NEAR(contact, c.dp, 0.05 * c.dp);
  contact = std::min(contact, c.dp);
  EXPECT_NEAR(contact_distance(old, body_points(old), c.dp), contact, 1e-12);
  const ContinuedFlow f = continue_flow(c, b.particles, ck, true, contact);
  EXPECT_EQ(f.contact, contact);
  std::size_t covered = 0, fluid = 0, walls = 0, body = 0;
  for (std::size_t i = 0; i < old.boundary_count(); ++i) walls += old.body[i] == 0 ? 1 : 0;
  for (std::size_t i = old.fluid_begin(); i < old.size(); ++i) {
    ++fluid;
    const double x = old.x[i], z = old.z[i];
    const bool inside = x > 0.4 && x < 0.6 && z > 0.32 && z < 0.48; // the box [0.4, 0.6] x [0.32, 0.48]
    covered += inside || nearest_body(b.particles, x, z) < contact ? 1 : 0;
  }
  for (std::size_t i = 0; i < b.particles.boundary_count(); ++i) body += b.particles.body[i] != 0 ? 1 : 0;
  EXPECT_GE(covered, 10u); // the box went one dp deeper: the row of fluid under it, 10 particles wide
  EXPECT_EQ(f.removed, covered);
  EXPECT_EQ(f.fixed_walls, walls);
  EXPECT_EQ(f.foreign_walls, 0u);
  ASSERT_EQ(f.particles.boundary_count(), walls + body);
  EXPECT_EQ(f.particles.fluid_count(), fluid - covered);
  EXPECT_EQ(f.clock.time, ck.clock.time);
  EXPECT_EQ(f.clock.steps, ck.clock.steps);
  EXPECT_EQ(f.clock.open_boundaries.next_id, ck.clock.open_boundaries.next_id + body);
  double lowest = 1e9;
  for (std::size_t i = 0; i < f.particles.boundary_count(); ++i) {
    if (f.particles.body[i] == 0) continue;
    EXPECT_GE(f.particles.id[i], ck.clock.open_boundaries.next_id);
    lowest = std::min(lowest, f.particles.z[i]);
  }
  EXPECT_NEAR(lowest, 0.33, 1e-9); // the body's first layer dp/2 inside its new bottom
  // A wall keeps its own state: the first wall of the checkpoint, by id.
  for (std::size_t i = 0; i < old.boundary_count(); ++i)
    if (old.body[i] == 0) {
      for (std::size_t k = 0; k < f.particles.boundary_count(); ++k)
        if (f.particles.id[k] == old.id[i]) {
          EXPECT_EQ(f.particles.rho[k], old.rho[i]);
        }
      break;
    }
  // Not moved: nothing is removed.
  const CaseConfig same = parse_case(held_box(0.34, 0.2, "continue_from: ../a\n"), (d.root / "b/case.yaml").string());
  EXPECT_EQ(continue_flow(same, build_case(same).particles, ck, true, contact).removed, 0u);
}

// A held box in settled still water: continued without a move, its lift goes on as it was (within
// 1 %); lowered by one dp, the lift settles on the new draft's Archimedes force (rho g B T with
// T = 0.08 m: 157.0 N/m; the water the box now covers is removed, as a fresh case removes the water
// inside a body's outline, so the level stays at 0.4 m) and on a fresh run's at that attitude.
TEST(ContinuedFlow, HeldBodyMovedInSettledWaterCarriesItsNewBuoyancy) {
  Dir d;
  ASSERT_EQ(run_in(d.root / "a", held_box(0.34, 0.6)).status, RunStatus::finished);
  const RunReport same = run_in(d.root / "same", held_box(0.34, 0.8, "continue_from: ../a\n"));
  ASSERT_EQ(same.status, RunStatus::finished) << same.message;
  const RunReport b = run_in(d.root / "b", held_box(0.32, 1.2, "continue_from: ../a\n"));
  ASSERT_EQ(b.status, RunStatus::finished) << b.message;
  const RunReport fresh = run_in(d.root / "fresh", held_box(0.32, 0.6));
  ASSERT_EQ(fresh.status, RunStatus::finished);
  const std::string f = (d.root / "b/bodies/box.csv").string();
  EXPECT_NEAR(read_csv_table(f).column("time_s", f).front(), 0.6, 1e-3);
  // (The first row of a run, at its start, carries no force yet: the windows begin after it.)
  const double lift_a = mean_lift(d.root / "a", 0.4, 0.6), lift_same = mean_lift(d.root / "same", 0.601, 0.8);
  EXPECT_NEAR(lift_same, lift_a, 0.01 * lift_a);
  const double lift_b = mean_lift(d.root / "b", 0.9, 1.2), lift_fresh = mean_lift(d.root / "fresh", 0.3, 0.6);
  const double archimedes = 1000 * 9.81 * 0.2 * 0.08;
  EXPECT_NEAR(lift_fresh, archimedes, 0.05 * archimedes);
  EXPECT_NEAR(lift_b, lift_fresh, 0.02 * lift_fresh);
  const std::string log = test::read_file((d.root / "b/run.log").string());
  EXPECT_NE(log.find("continues the flow of"), std::string::npos) << log;
}

// Refusals, each an InputError naming continue_from or end_time: a tank of another dp, a folder
// without checkpoints, an end before the flow it continues.
TEST(ContinuedFlow, RefusesAnotherTankNoCheckpointAndAnEarlyEnd) {
  Dir d;
  ASSERT_EQ(run_in(d.root / "a", held_box(0.34, 0.05)).status, RunStatus::finished);
  auto refused = [&](const std::string& text, const std::string& key) {
    try {
      run_in(d.root / "b", text);
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
      return true;
    }
    return false;
  };
  EXPECT_TRUE(refused(held_box(0.32, 0.2, "continue_from: ../a\n", 0.025), "continue_from"));
  EXPECT_TRUE(refused(held_box(0.32, 0.2, "continue_from: ../none\n"), "continue_from"));
  EXPECT_TRUE(refused(held_box(0.32, 0.04, "continue_from: ../a\n"), "end_time"));
  EXPECT_THROW(parse_case(held_box(0.32, 0.2, "continue_from: [1]\n"), "x.yaml"), InputError);
}
