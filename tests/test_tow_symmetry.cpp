// `froude tow` with the half tank (tank.symmetry) against the whole tank on the tiny tow
// (tests/data/tow/tiny.yaml), and the half tank's surface analysis with and without the mirror
// images in its snapshots: a validation (four tows, about 40 s), so that the sanitizer stage,
// which runs the unit and integration labels, does not repeat it.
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
