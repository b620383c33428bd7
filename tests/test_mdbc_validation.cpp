// The first rungs of the mDBC validation ladder (docs/validation.md "Modified dynamic boundaries"):
// still water in the 2-D tank holds the hydrostatic pressure on its walls, and the 2-D floating box
// floats at its analytic draft with no body offset calibration (DBC needs its particles one dp
// inside the surface for that; mDBC's sit dp/2 inside, as the fluid does). The 3-D box is measured
// by tools/run_mdbc_validation.sh (90 s: outside CI's budget).
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "froude/gauges/gauges.hpp"
#include "process.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace froude;
using test::mean_between;

namespace {

// Column `name` of a CSV file.
std::vector<double> csv_column(const fs::path& path, const std::string& name) {
  std::istringstream in(test::read_file(path.string()));
  std::string line;
  std::getline(in, line);
  std::stringstream h(line);
  int col = -1, k = 0;
  for (std::string c; std::getline(h, c, ','); ++k)
    if (c == name) col = k;
  std::vector<double> v;
  while (std::getline(in, line)) {
    std::stringstream r(line);
    std::string c;
    for (int i = 0; i <= col; ++i) std::getline(r, c, ',');
    v.push_back(std::stod(c));
  }
  return v;
}

} // namespace

// cases/still-water-2d.yaml (dp = 0.01 m, H = 0.5 m) with mDBC, averaged over 1.2-1.5 s: the
// pressure on the walls' interface (the boundary particles of the first layer, less rho0 g d along
// their normal) within 1 % of rho0 g (level - z) on the floor (0.25 < x < 0.75) and on both side
// walls (0.05 < z < 0.45, as a share of the floor's pressure); the fluid's pressure 0.05 m above the
// floor within 1 %; the fastest particle below 2.5e-3 sqrt(g H) at the end.
TEST(MdbcStillWater, WallPressureIsHydrostatic) {
  const CaseConfig c = test::load_case("cases/still-water-2d.yaml", {"physics.boundary=mdbc"});
  BuiltCase b = build_case(c);
  const double g = 9.81, rho0 = 1000, d = 0.5 * c.dp;
  Simulation sim(b.physics, std::move(b.particles), b.domain);
  const double gauge[3] = {0.5, 0, 0.05};
  double floor_sum = 0, side_err = 0, p_sum = 0, level_sum = 0, next = 1.2;
  int samples = 0;
  while (sim.time() < 1.5) {
    sim.step();
    if (sim.time() < next) continue;
    next += 0.01;
    const ParticleStore& s = sim.particles();
    const std::vector<float> p = sim.pressures();
    const double level = water_level(sim, 0.5, 0, 0.0, 0.8, 0.005);
    double fsum = 0, worst = 0;
    int fn = 0;
    for (std::size_t i = 0; i < s.boundary_count(); ++i) {
      if (std::fabs(s.wall_dist[i] - d) > 1e-6) continue; // the first layer, off the corners
      const double interface = p[i] - rho0 * g * d * double(s.wall_nz[i]); // p falls by rho g d up to the interface
      if (s.wall_nz[i] > 0.99f && s.x[i] > 0.25 && s.x[i] < 0.75) { fsum += interface; ++fn; }
      if (std::fabs(s.wall_nx[i]) > 0.99f && s.z[i] > 0.05 && s.z[i] < 0.45)
        worst = std::max(worst, std::fabs(interface - rho0 * g * (level - s.z[i])));
    }
    ASSERT_GT(fn, 40);
    floor_sum += fsum / fn / (rho0 * g * level);
    side_err = std::max(side_err, worst / (rho0 * g * level));
    p_sum += sample_point(sim, gauge).pressure / (rho0 * g * (level - gauge[2]));
    level_sum += level;
    ++samples;
  }
  ASSERT_GE(samples, 25);
  const double floor_ratio = floor_sum / samples, gauge_ratio = p_sum / samples;
  std::printf("mDBC still water: level %.5f m, floor interface p / rho0 g level %.5f, worst side wall error %.4f of "
              "the floor's, fluid at z = 0.05 m / hydrostatic %.5f\n",
              level_sum / samples, floor_ratio, side_err, gauge_ratio);
  EXPECT_NEAR(level_sum / samples, 0.5, 0.5 * c.dp);
  EXPECT_NEAR(floor_ratio, 1.0, 0.01);
  EXPECT_LT(side_err, 0.01);
  EXPECT_NEAR(gauge_ratio, 1.0, 0.01);
  const ParticleStore& s = sim.particles();
  double vmax = 0;
  for (std::size_t i = s.fluid_begin(); i < s.size(); ++i) vmax = std::max(vmax, double(std::hypot(s.vx[i], s.vz[i])));
  std::printf("mDBC still water: fastest particle %.5f m/s = %.2e sqrt(g H)\n", vmax, vmax / std::sqrt(g * 0.5));
  EXPECT_LT(vmax, 2.5e-3 * std::sqrt(g * 0.5)); // DBC: 0.4e-3 (docs/validation.md)
}

namespace {

// Runs a floating-box case with mDBC and returns (draft from the level gauges, fz / weight) over
// [t0, t1): draft = mean level - (mean CoG - half the box height).
std::pair<double, double> float_box(const std::string& file, double dp, double t1, double weight,
                                    const std::string& name, const std::string& layout = "lattice") {
  const fs::path out = fs::temp_directory_path() / fmt::format("froude_mdbc_{}_{}", ::getpid(), name);
  fs::remove_all(out);
  const auto r = test::run_process({FROUDE_BINARY, "run", test::source_path(file), "-o", out.string(), "--dp",
                                    fmt::format("{}", dp), "--end-time", fmt::format("{}", t1), "--set",
                                    "physics.boundary=mdbc", "--set", "bodies.0.layout=" + layout});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const auto t = csv_column(out / "bodies/box.csv", "time_s"), z = csv_column(out / "bodies/box.csv", "z_m");
  const auto fz = csv_column(out / "bodies/box.csv", "fz_N");
  const auto tl = csv_column(out / "gauges/level_left.csv", "time_s");
  const double level = 0.5 * (mean_between(tl, csv_column(out / "gauges/level_left.csv", "z_m"), 1, t1) +
                              mean_between(tl, csv_column(out / "gauges/level_right.csv", "z_m"), 1, t1));
  const double draft = level - (mean_between(t, z, 1, t1) - 0.1);
  fs::remove_all(out);
  return {draft, mean_between(t, fz, 1, t1) / weight};
}

} // namespace

// cases/floating-box-2d.yaml at dp = 0.025 m (M / (rho B) = 0.1 m): the draft within 0.1 dp, the
// mean fluid force within 1 % of the weight (40 kg x 9.81 per metre), over 1-4 s.
TEST(MdbcFloatingBox, TwoDimensionalDraftWithoutCalibration) {
  const double dp = 0.025;
  const auto [draft, load] = float_box("cases/floating-box-2d.yaml", dp, 4.0, 40 * 9.81, "2d");
  std::printf("mDBC floating box 2-D: draft %.5f m (%.3f dp off), fz / W %.4f\n", draft, (draft - 0.1) / dp, load);
  EXPECT_NEAR(draft, 0.1, 0.1 * dp);
  EXPECT_NEAR(load, 1.0, 0.01);
}

// The same box with its particles in layers along its surface (layout: conforming): the same
// tolerances (measured: draft 0.023 dp off, against 0.065 dp on the lattice).
TEST(MdbcFloatingBox, TwoDimensionalDraftConformingLayout) {
  const double dp = 0.025;
  const auto [draft, load] = float_box("cases/floating-box-2d.yaml", dp, 4.0, 40 * 9.81, "2d-conforming", "conforming");
  std::printf("mDBC floating box 2-D, conforming: draft %.5f m (%.3f dp off), fz / W %.4f\n", draft, (draft - 0.1) / dp, load);
  EXPECT_NEAR(draft, 0.1, 0.1 * dp);
  EXPECT_NEAR(load, 1.0, 0.01);
}
