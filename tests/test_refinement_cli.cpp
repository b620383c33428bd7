// `froude run` and `froude check` of a case with a refinement box (run/refined_run.hpp): every
// level's snapshot as a part of one .pvd entry with its `level` field, and summary.json with each
// level's counts; `check` lists the levels.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "froude/io/vtp_reader.hpp"
#include "process.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;

using froude::test::json_number;

TEST(RefinementCli, RunWritesEveryLevelAndItsCounts) {
  const fs::path out = froude::test::process_scratch("froude_refinement_cli") / "channel";
  const std::string case_file = froude::test::source_path("tests/data/refinement/channel-2d.yaml");
  const auto r = froude::test::run_process(
      {FROUDE_BINARY, "run", case_file, "-o", out.string(), "--threads", "1", "--set", "end_time=0.06", "--set",
       "output_interval=0.03", "--set", "geometry.1.fluid.max=[2.6, 0.5]", "--set",
       "open_boundaries.0.level.z=0.5", "--set",
       "gauges=[{name: h_box, type: level, position: [1.4]}, {name: h_up, type: level, position: [0.6]}, "
       "{name: u_box, type: velocity, point: [1.4, 0.3], component: x}]"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Gauges read where the finest level holds them: the water set 0.5 m deep (not a whole number of
  // the coarse dp), the box's level on the fine level (0.5 m at the start, to half a fine dp),
  // upstream on the coarse one (its lattice fills 0.48 m at dp 0.04), the current's speed 3 m/s in
  // the box.
  auto last = [&](const std::string& name) { // the value column of a gauge's last row
    const std::string text = froude::test::read_file((out / "gauges" / (name + ".csv")).string());
    const auto end = text.find_last_not_of('\n'), start = text.rfind('\n', end);
    const std::string row = text.substr(start + 1, end - start);
    return std::stod(row.substr(row.find(',') + 1));
  };
  EXPECT_NEAR(last("h_box"), 0.5, 0.01);
  EXPECT_NEAR(last("h_up"), 0.48, 0.01);
  EXPECT_NEAR(last("u_box"), 3.0, 0.03);
  const std::string pvd = froude::test::read_file((out / "snapshots" / "particles.pvd").string());
  for (int k = 0; k < 3; ++k)
    for (int l = 0; l < 2; ++l) {
      const std::string file = "particles_0000" + std::to_string(k) + "_level" + std::to_string(l) + ".vtp";
      EXPECT_NE(pvd.find("part=\"" + std::to_string(l) + "\" file=\"" + file + "\""), std::string::npos) << pvd;
    }
  const froude::io::VtpData fine = froude::io::read_vtp((out / "snapshots" / "particles_00002_level1.vtp").string());
  ASSERT_GT(fine.points, 0u);
  const auto& level = fine.at("level", "level1").values;
  EXPECT_EQ(*std::min_element(level.begin(), level.end()), 1.0);
  EXPECT_EQ(*std::max_element(level.begin(), level.end()), 1.0);
  const std::string json = froude::test::read_file((out / "summary.json").string());
  EXPECT_EQ(json_number(json, "levels"), 2);
  EXPECT_EQ(json_number(json, "level0_dp"), 0.04);
  EXPECT_EQ(json_number(json, "level1_dp"), 0.02);
  // The fine level sub-steps twice per coarse step (ratio 2, one more for the first).
  const double coarse = json_number(json, "level0_steps"), fine_steps = json_number(json, "level1_steps");
  EXPECT_GT(coarse, 0);
  EXPECT_LE(fine_steps, 2 * coarse + 2);
  EXPECT_GE(fine_steps, 2 * coarse);
  EXPECT_DOUBLE_EQ(json_number(json, "particle_steps"),
                   json_number(json, "level0_particle_steps") + json_number(json, "level1_particle_steps"));
  EXPECT_GT(json_number(json, "level1_daughters"), 0); // the current brings coarse particles into the shell
}

TEST(RefinementCli, CheckListsTheLevels) {
  const fs::path out = froude::test::process_scratch("froude_refinement_cli") / "check.txt";
  const std::string case_file = froude::test::source_path("tests/data/refinement/still-water-2d.yaml");
  const std::string cmd = std::string(FROUDE_BINARY) + " check " + case_file + " > " + out.string();
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const std::string text = froude::test::read_file(out.string());
  EXPECT_NE(text.find("level 0: dp 0.02 m"), std::string::npos) << text;
  EXPECT_NE(text.find("level 1: dp 0.01 m"), std::string::npos) << text;
  EXPECT_NE(text.find("box [0.34, 0.66]"), std::string::npos) << text; // moved out to the coarse cells
}

namespace {

// Every file under the given folders of run `a` exists in run `b` with the same bytes, and the
// other way round; returns how many were compared.
std::size_t expect_same_files(const fs::path& a, const fs::path& b, const std::vector<std::string>& folders) {
  std::size_t files = 0;
  for (const std::string& sub : folders) {
    if (!fs::exists(a / sub)) continue;
    for (const auto& e : fs::recursive_directory_iterator(a / sub)) {
      if (!e.is_regular_file()) continue;
      const fs::path other = b / fs::relative(e.path(), a);
      EXPECT_TRUE(fs::exists(other)) << other;
      if (!fs::exists(other)) continue;
      EXPECT_TRUE(froude::test::read_file(e.path().string()) == froude::test::read_file(other.string()))
          << "differs: " << other;
      ++files;
    }
    EXPECT_EQ(std::distance(fs::recursive_directory_iterator(a / sub), fs::recursive_directory_iterator{}),
              std::distance(fs::recursive_directory_iterator(b / sub), fs::recursive_directory_iterator{}))
        << sub;
  }
  return files;
}

} // namespace

// A refined run stopped and resumed from its checkpoint writes what the uninterrupted run writes,
// byte for byte: the channel (open boundaries on the coarse level, daughters crossing into the
// box), on either backend, and the wedge drop (a floating body on the fine level, its box
// following it down).
TEST(RefinementCli, ResumeGoesOnBitForBit) {
  struct Case {
    const char* name;
    const char* file;
    double half, end;
    std::vector<std::string> extra;
  };
  const std::vector<Case> cases = {
      {"channel", "tests/data/refinement/channel-2d.yaml", 0.04, 0.08,
       {"--set", "output_interval=0.02", "--set", "gauges=[{name: u_box, type: velocity, point: [1.4, 0.3], component: x}]"}},
      {"channel_device", "tests/data/refinement/channel-2d.yaml", 0.04, 0.08,
       {"--backend", "device", "--set", "output_interval=0.02"}},
      {"wedge", "tests/data/refinement/wedge-drop-following-2d.yaml", 0.008, 0.016, {"--set", "output_interval=0.004"}}};
  for (const Case& k : cases) {
    const fs::path dir = froude::test::process_scratch("froude_refinement_cli") / k.name;
    fs::remove_all(dir);
    const fs::path ref = dir / "reference", out = dir / "resumed";
    auto args = [&](const fs::path& o, double end, bool resume) {
      std::vector<std::string> a{FROUDE_BINARY, "run", froude::test::source_path(k.file), "-o", o.string(), "--threads",
                                 "1", "--end-time", std::to_string(end)};
      a.insert(a.end(), k.extra.begin(), k.extra.end());
      if (resume) a.push_back("--resume");
      return a;
    };
    auto r = froude::test::run_process(args(ref, k.end, false));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    r = froude::test::run_process(args(out, k.half, false));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    r = froude::test::run_process(args(out, k.end, true));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find("resumed from"), std::string::npos) << r.err;
    const std::size_t n = expect_same_files(ref, out, {"gauges", "bodies", "joints", "loads", "snapshots"});
    EXPECT_GE(n, 9u) << k.name; // the .pvd, 4 output times x 2 levels, the series
    const std::string a = froude::test::read_file((ref / "summary.json").string());
    const std::string b = froude::test::read_file((out / "summary.json").string());
    for (const char* key : {"particle_steps", "level1_particles", "level1_daughters", "level1_removed",
                            "fluid_mass_end_kg", "level0_steps", "level1_steps", "level1_box_zmin_m"})
      EXPECT_EQ(json_number(a, key), json_number(b, key)) << k.name << ": " << key;
  }
}

// A floating body that falls too near its box's faces (the wedge, its box's floor 0.14 m under the
// keel, 0.077 m the least clearance at dp 0.02 / 0.01) stops the run as unstable, saying why,
// rather than let the coarse level, which does not hold it, see the water it displaces; the same
// box following the wedge goes down with it (0.101 m in the 0.03 s) to the end.
TEST(RefinementCli, BodyLeavingItsBoxStopsTheRun) {
  const fs::path out = froude::test::process_scratch("froude_refinement_cli") / "wedge_out_of_box";
  fs::remove_all(out);
  const auto r = froude::test::run_process(
      {FROUDE_BINARY, "run", froude::test::source_path("tests/data/refinement/wedge-drop-2d.yaml"), "-o", out.string(),
       "--threads", "1", "--set", "refinement=[{min: [0.44, 0.96], max: [2.04, 1.75]}]"});
  EXPECT_EQ(r.exit_code, 5) << r.err;
  EXPECT_NE(r.err.find("floating body near its refinement box's faces"), std::string::npos) << r.err;
  const std::string json = froude::test::read_file((out / "summary.json").string());
  EXPECT_NE(json.find("\"status\": \"unstable\""), std::string::npos) << json;
  // It stopped as the keel came within the clearance, about 0.012 s into the 0.03 s drop.
  EXPECT_GT(json_number(json, "sim_time_s"), 0.005);
  EXPECT_LT(json_number(json, "sim_time_s"), 0.025);
  fs::remove_all(out);
  const auto f = froude::test::run_process(
      {FROUDE_BINARY, "run", froude::test::source_path("tests/data/refinement/wedge-drop-2d.yaml"), "-o", out.string(),
       "--threads", "1", "--set", "refinement=[{min: [0.44, 0.96], max: [2.04, 1.75], follow: wedge}]"});
  EXPECT_EQ(f.exit_code, 0) << f.err;
  const std::string followed = froude::test::read_file((out / "summary.json").string());
  EXPECT_NE(followed.find("\"status\": \"finished\""), std::string::npos) << followed;
  EXPECT_GE(json_number(followed, "sim_time_s"), 0.03);
  // From 0.96 down by the wedge's fall (about 0.1 m; the box's x faces followed a drift of none).
  EXPECT_NEAR(json_number(followed, "level1_box_zmin_m"), 0.96 - 0.101, 0.01);
  EXPECT_NEAR(json_number(followed, "level1_box_xmin_m"), 0.44, 1e-9);
}

// A following box that reaches the limit of its travel (its shell and the coarse support inside
// the domain: 0.1374 m under the wedge tank's floor) stops there while its body goes on, and the
// run log says when (the box starts 0.0174 m above that limit, the wedge falls at 5 m/s).
TEST(RefinementCli, FollowingBoxStopsAtItsLimit) {
  const fs::path out = froude::test::process_scratch("froude_refinement_cli") / "wedge_box_held";
  fs::remove_all(out);
  const auto h = froude::test::run_process(
      {FROUDE_BINARY, "run", froude::test::source_path("tests/data/refinement/wedge-drop-2d.yaml"), "-o", out.string(),
       "--threads", "1", "--end-time", "0.006", "--set",
       "refinement=[{min: [0.44, -0.12], max: [2.04, 1.75], follow: wedge}]"});
  ASSERT_EQ(h.exit_code, 0) << h.err;
  const std::string log = froude::test::read_file((out / "run.log").string());
  EXPECT_NE(log.find("level 1's box stopped following its body"), std::string::npos) << log;
  const std::string held = froude::test::read_file((out / "summary.json").string());
  EXPECT_NEAR(json_number(held, "level1_box_zmin_m"), -0.1374, 1e-3);
  EXPECT_NEAR(json_number(held, "level1_box_xmin_m"), 0.44, 1e-9); // x followed a drift of none
}
