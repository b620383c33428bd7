// `froude tow` with the half tank (tank.symmetry) against the whole tank on the tiny tow
// (tests/data/tow/tiny.yaml), the half tank's surface analysis with and without the mirror images
// in its snapshots, and the tow on the device backend against the CPU backend: a validation (six
// tows, about 75 s), so that the sanitizer stage, which runs the unit and integration labels, does
// not repeat it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include "process.hpp"
#include "test_support.hpp"
#include "tow_test_support.hpp"

namespace fs = std::filesystem;
using namespace froude::test; // tow_test_dir, tiny_tow_args, first_row, read_file, run_process

// The half tank (tank.symmetry, the default) against the whole one (resistance within 2 %,
// trim within 0.1 deg, heave within 0.05 dp, half the particles). The whole tank is the half's exact
// mirror twin, so they agree to round-off (measured: resistance to 1e-5, trim 1e-5 deg).
TEST(TowChain, HalfTankMatchesTheWholeTank) {
  const fs::path half = tow_test_dir("half"), whole = tow_test_dir("whole");
  ASSERT_EQ(run_process(tiny_tow_args(half)).exit_code, 0);
  ASSERT_EQ(run_process(tiny_tow_args(whole, {"--set", "tank.symmetry=false"})).exit_code, 0);
  auto a = first_row(read_file((half / "results.csv").string()));
  auto b = first_row(read_file((whole / "results.csv").string()));
  const double Ra = std::stod(a["resistance_N"]), Rb = std::stod(b["resistance_N"]);
  EXPECT_NEAR(Ra, Rb, 0.02 * Rb);
  EXPECT_NEAR(std::stod(a["trim_deg"]), std::stod(b["trim_deg"]), 0.1);
  EXPECT_NEAR(std::stod(a["heave_m"]), std::stod(b["heave_m"]), 0.05 * 0.04);
  EXPECT_NEAR(std::stod(a["wetted_area_m2"]), std::stod(b["wetted_area_m2"]), 0.02 * std::stod(b["wetted_area_m2"]));
  const double na = std::stod(a["particles"]), nb = std::stod(b["particles"]);
  EXPECT_NEAR(na / nb, 0.5, 0.01);
  // The snapshots show the whole (output.mirror): the first one holds the whole tank's particles.
  auto points = [](const fs::path& f) {
    const std::string v = read_file(f.string()), key = "NumberOfPoints=\"";
    const auto k = v.find(key);
    return k == std::string::npos ? -1L : std::stol(v.substr(k + key.size()));
  };
  const long pa = points(half / "runs/V2.0000-dp0.04/snapshots/particles_00000.vtp");
  EXPECT_GT(pa, 0);
  EXPECT_EQ(pa, points(whole / "runs/V2.0000-dp0.04/snapshots/particles_00000.vtp"));
  fs::remove_all(half);
  fs::remove_all(whole);
}


// The half tank's surface analysis (wetted lengths, stagnation line, spray) reads the whole
// problem whether the snapshots hold the mirror images (tank.mirror_output, the default) or not:
// without them it reflects the fluid across the centre plane itself. The flow is the same run, so
// the two agree to the snapshots' float rounding of the images' positions (tolerance 1e-4 of
// each value, or 1e-6 absolute where it is zero).
TEST(TowChain, SurfaceAnalysisIsTheSameWithAndWithoutMirrorOutput) {
  const fs::path with = tow_test_dir("mirrored"), without = tow_test_dir("unmirrored");
  ASSERT_EQ(run_process(tiny_tow_args(with)).exit_code, 0);
  ASSERT_EQ(run_process(tiny_tow_args(without, {"--set", "tank.mirror_output=false"})).exit_code, 0);
  auto a = first_row(read_file((with / "results.csv").string()));
  auto b = first_row(read_file((without / "results.csv").string()));
  EXPECT_EQ(a["resistance_N"], b["resistance_N"]); // the same flow
  for (const char* col : {"keel_wetted_length_m", "chine_wetted_length_m", "lambda", "stagnation_angle_deg",
                          "whisker_spray_area_m2", "spray_mass_kg", "spray_mass_flux_kgps"}) {
    ASSERT_FALSE(a[col].empty()) << col;
    const double va = std::stod(a[col]), vb = std::stod(b[col]);
    EXPECT_NEAR(va, vb, std::max(1e-6, 1e-4 * std::fabs(va))) << col;
  }
  EXPECT_GT(std::stod(a["keel_wetted_length_m"]), 0.0);
  // The snapshots differ: without the images they hold the half tank's particles only.
  EXPECT_LT(fs::file_size(without / "runs/V2.0000-dp0.04/snapshots/particles_00000.vtp"),
            fs::file_size(with / "runs/V2.0000-dp0.04/snapshots/particles_00000.vtp"));
  fs::remove_all(with);
  fs::remove_all(without);
}

// The whole tow on the device backend (its OpenMP build here: the hull on the rig, the inlet and
// outlet, the mirror planes, mDBC, the hydrostatic test and the resistance run) against the CPU
// backend's tow. Tolerances of the issue: resistance within 0.5 %, trim within 0.02 deg, heave
// within 0.05 dp. Measured: resistance 1.7884 N on both, trim 2.35099 / 2.35100 deg, heave
// 2.49693 / 2.49692 mm. The device's OpenMP build takes about 4 times the CPU's wall time here.
TEST(TowChain, TinyTowOnTheDeviceMatchesTheCpuBackend) {
  const fs::path cpu = tow_test_dir("cpu_backend"), dev = tow_test_dir("device_backend");
  ASSERT_EQ(run_process(tiny_tow_args(cpu)).exit_code, 0);
  const auto r = run_process(tiny_tow_args(dev, {"--backend", "device"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string summary = read_file((dev / "runs/V2.0000-dp0.04/summary.json").string());
  EXPECT_NE(summary.find("\"backend\": \"device\""), std::string::npos);
  // The steps make no copy of the device's state; output and gauges do, at their intervals
  // (measured: 61 copies in 402 steps, the gauges' 0.01 s).
  auto number = [&](const std::string& key) {
    const auto at = summary.find("\"" + key + "\": ");
    return at == std::string::npos ? -1.0 : std::stod(summary.substr(at + key.size() + 4));
  };
  EXPECT_GT(number("host_copies"), 0.0);
  EXPECT_LT(number("host_copies"), 0.25 * number("steps"));
  auto a = first_row(read_file((cpu / "results.csv").string()));
  auto b = first_row(read_file((dev / "results.csv").string()));
  ASSERT_EQ(b["status"], "finished");
  const double Ra = std::stod(a["resistance_N"]);
  EXPECT_NEAR(std::stod(b["resistance_N"]), Ra, 0.005 * Ra);
  EXPECT_NEAR(std::stod(b["trim_deg"]), std::stod(a["trim_deg"]), 0.02);
  EXPECT_NEAR(std::stod(b["heave_m"]), std::stod(a["heave_m"]), 0.05 * 0.04);
  auto ha = first_row(read_file((cpu / "hydrostatic.csv").string()));
  auto hb = first_row(read_file((dev / "hydrostatic.csv").string()));
  EXPECT_NEAR(std::stod(hb["sinkage_m"]), std::stod(ha["sinkage_m"]), 0.05 * 0.04);
  fs::remove_all(cpu);
  fs::remove_all(dev);
}
