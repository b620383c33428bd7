// Floating bodies in the fluid: the 2-D floating box settles at its analytic draft with
// the fluid force equal to its weight; the forced wedge's force against Wagner; the CSV columns;
// a resumed run continues the bodies exactly.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "process.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using froude::test::mean_between;
using froude::test::read_file;
using froude::test::run_process;

namespace {

struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  std::vector<double> column(const std::string& name) const {
    std::vector<double> v;
    for (std::size_t c = 0; c < columns.size(); ++c)
      if (columns[c] == name)
        for (const auto& r : rows) v.push_back(r[c]);
    return v;
  }
};

Table read_csv(const std::string& path) {
  Table t;
  std::istringstream in(read_file(path));
  std::string line;
  std::getline(in, line);
  std::stringstream h(line);
  for (std::string c; std::getline(h, c, ',');) t.columns.push_back(c);
  while (std::getline(in, line)) {
    std::stringstream r(line);
    std::vector<double> row;
    for (std::string c; std::getline(r, c, ',');) row.push_back(std::stod(c));
    t.rows.push_back(row);
  }
  return t;
}


fs::path run_dir(const std::string& name) {
  const fs::path d = froude::test::process_scratch("froude_bodies") / name;
  fs::remove_all(d);
  return d;
}

} // namespace

// The draft (level at least 0.3 m from the box minus the box bottom), averaged over three
// heave periods (1-4 s; the period is about 1.2 s), within 2 % + 0.5 dp of 0.1 m at dp = 0.025 m
// (a resolution whose lattice holds the box's faces); the mean fluid force within 3 % of the
// imposed weight, 40 kg x 9.81 per metre.
TEST(FloatingBox2d, SettlesAtItsAnalyticDraft) {
  const double dp = 0.025;
  const fs::path out = run_dir("box");
  const auto r = run_process({FROUDE_BINARY, "run", froude::test::source_path("cases/floating-box-2d.yaml"), "-o",
                              out.string(), "--dp", fmt::format("{}", dp), "--end-time", "4"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Table box = read_csv((out / "bodies/box.csv").string());
  const std::vector<std::string> expected = {"time_s", "x_m", "y_m", "z_m", "roll_deg", "pitch_deg", "yaw_deg",
                                             "vx_mps", "vy_mps", "vz_mps", "wx_radps", "wy_radps", "wz_radps",
                                             "fx_N", "fy_N", "fz_N", "mx_Nm", "my_Nm", "mz_Nm"};
  EXPECT_EQ(box.columns, expected);
  const Table left = read_csv((out / "gauges/level_left.csv").string());
  const Table right = read_csv((out / "gauges/level_right.csv").string());
  const double level = 0.5 * (mean_between(left.column("time_s"), left.column("z_m"), 1, 4) +
                              mean_between(right.column("time_s"), right.column("z_m"), 1, 4));
  const double cog = mean_between(box.column("time_s"), box.column("z_m"), 1, 4);
  const double draft = level - (cog - 0.1);
  EXPECT_NEAR(draft, 0.1, 0.02 * 0.1 + 0.5 * dp) << "level " << level << " cog " << cog;
  const double fz = mean_between(box.column("time_s"), box.column("fz_N"), 1, 4);
  EXPECT_NEAR(fz / (40 * 9.81), 1, 0.03);
  // Free in sway and pitch, yet symmetric: it stays put and level.
  EXPECT_NEAR(mean_between(box.column("time_s"), box.column("x_m"), 1, 4), 1.0, 0.005);
  EXPECT_NEAR(mean_between(box.column("time_s"), box.column("pitch_deg"), 1, 4), 0, 0.5);
}

// Wagner's constant-speed force rho pi^3 V^3 t / (4 tan^2 beta) is an upper estimate (flat-plate
// linearisation); at dp = 0.02 m the SPH force of the forced wedge lies at 0.5-0.8 of it over
// 10-30 ms (docs/validation.md: the same at dp = 0.01 and 0.005 m).
TEST(WedgeEntry, ForcedForceAgainstWagner) {
  const fs::path out = run_dir("wedge");
  const auto r = run_process({FROUDE_BINARY, "run", froude::test::source_path("cases/wedge-entry-forced-2d.yaml"),
                              "-o", out.string(), "--dp", "0.02", "--end-time", "0.03"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Table w = read_csv((out / "bodies/wedge.csv").string());
  const auto t = w.column("time_s"), fz = w.column("fz_N"), vz = w.column("vz_mps");
  const double beta = 25 * M_PI / 180, V = 5.05;
  const double k = 1000 * std::pow(M_PI, 3) * V * V * V / (4 * std::tan(beta) * std::tan(beta));
  // Means over 10-30 ms against Wagner's mean (k x 20 ms).
  const double ratio = mean_between(t, fz, 0.01, 0.03) / (k * 0.02);
  EXPECT_GT(ratio, 0.5);
  EXPECT_LT(ratio, 0.8);
  for (double v : vz) EXPECT_DOUBLE_EQ(v, -5.05); // imposed
}

// Checkpoint and resume with a body on the rig: bodies/ and joints/ continue byte for byte.
TEST(TowingRig2d, ResumeContinuesBodiesExactly) {
  const std::string c = froude::test::source_path("cases/towing-rig-2d.yaml");
  const fs::path ref = run_dir("rig-ref"), cut = run_dir("rig-cut");
  const std::vector<std::string> common = {"--dp", "0.04", "--checkpoint-wall-minutes", "0"};
  auto args = [&](const fs::path& o, const char* end, bool resume) {
    std::vector<std::string> a = {FROUDE_BINARY, "run", c, "-o", o.string(), "--end-time", end};
    a.insert(a.end(), common.begin(), common.end());
    if (resume) a.push_back("--resume");
    return a;
  };
  ASSERT_EQ(run_process(args(ref, "0.3", false)).exit_code, 0);
  ASSERT_EQ(run_process(args(cut, "0.15", false)).exit_code, 0);
  const auto r = run_process(args(cut, "0.3", true));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"bodies/hull.csv", "joints/rig.csv", "gauges/level_bow.csv"})
    EXPECT_TRUE(read_file((ref / f).string()) == read_file((cut / f).string())) << f;
  const Table rig = read_csv((ref / "joints/rig.csv").string());
  EXPECT_EQ(rig.columns, (std::vector<std::string>{"time_s", "fx_N", "fy_N", "fz_N", "mx_Nm", "my_Nm", "mz_Nm"}));
  // The hull heaves down from its release height and trims by the stern (its CoG is aft of the
  // middle; pitch about +y is bow down, so stern down is negative).
  const Table hull = read_csv((ref / "bodies/hull.csv").string());
  EXPECT_LT(hull.column("z_m").back(), 0.66 - 0.005);
  EXPECT_LT(hull.column("pitch_deg").back(), -0.05);
}
