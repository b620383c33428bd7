// Free-surface detection (gauges/free_surface.hpp) on particle sets whose surface
// particles are known by construction: a lattice block in space (its outer layer), a block in a
// tank (its top layer only: fluid against walls is not surface), a lattice sphere (its outer shell)
// and a sloped surface (the top particle of every column).
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <string>
#include <vector>

#include <unistd.h>

#include <filesystem>

#include "froude/gauges/free_surface.hpp"
#include "froude/io/vtp_reader.hpp"
#include "froude/run/run_loop.hpp"
#include "test_support.hpp"

using namespace froude;

namespace {

// A built case whose physics (h = 2 dp, Wendland) and domain the particle sets below borrow.
BuiltCase physics_case(int dim, double dp, const std::string& walls = "") {
  const std::string pt = dim == 3 ? "[-1, -1, -1]" : "[-1, -1]", qt = dim == 3 ? "[1, 1, 1]" : "[1, 1]";
  const std::string box = dim == 3 ? "{min: [0, 0, 0], max: [0.2, 0.2, 0.2]}" : "{min: [0, 0], max: [0.2, 0.2]}";
  return build_case(parse_case(fmt::format("dimensions: {}\ndp: {}\ndomain: {{min: {}, max: {}}}\n"
                                           "physics: {{h_over_dp: 2.0, hydrostatic_fluid: false}}\ngeometry:\n"
                                           "  - fluid: {}\n{}",
                                           dim, dp, pt, qt, box, walls),
                               "fs.yaml"));
}

ParticleRecord fluid_at(double x, double y, double z) {
  ParticleRecord r;
  r.x = x; r.y = y; r.z = z;
  r.rho = 1000.f;
  return r;
}

// Lattice indices of a fluid particle (cell-centred lattice, spacing dp).
long idx(double v, double dp) { return std::lround(v / dp - 0.5); }

} // namespace

TEST(FreeSurface, BlockInSpaceIsItsOuterLayer) {
  const double dp = 0.02;
  const int n = 10; // the case's 0.2 m block
  BuiltCase b = physics_case(3, dp);
  Simulation sim(b.physics, b.particles, b.domain);
  const FreeSurface f = detect_free_surface(sim);
  const ParticleStore& s = sim.particles();
  ASSERT_EQ(s.fluid_count(), std::size_t(n * n * n));
  std::size_t outer = 0;
  for (std::size_t i = s.boundary_count(); i < s.size(); ++i) {
    long depth = n;
    for (double v : {s.x[i], s.y[i], s.z[i]}) depth = std::min({depth, idx(v, dp), long(n - 1) - idx(v, dp)});
    if (depth == 0) {
      ++outer;
      EXPECT_EQ(f.flag[i], 1) << "outer particle " << s.x[i] << " " << s.y[i] << " " << s.z[i];
    } else {
      EXPECT_EQ(f.flag[i], 0) << "inner particle (depth " << depth << ") " << s.x[i] << " " << s.y[i] << " " << s.z[i];
    }
  }
  EXPECT_EQ(f.count, outer);
  EXPECT_EQ(outer, std::size_t(n * n * n - (n - 2) * (n - 2) * (n - 2)));
}

// Filled to the brim: a wall rising above the water would hide the contact-line particle beside it
// (the wall above lies in its cone), as it hides it from the air.
TEST(FreeSurface, WaterInATankIsItsTopLayer) {
  const double dp = 0.01;
  BuiltCase b = physics_case(2, dp, "  - wall: {min: [0, 0], max: [0.2, 0.2], faces: [left, right, bottom], layers: 3}\n");
  Simulation sim(b.physics, b.particles, b.domain);
  const FreeSurface f = detect_free_surface(sim);
  const ParticleStore& s = sim.particles();
  std::size_t top = 0;
  for (std::size_t i = s.boundary_count(); i < s.size(); ++i) {
    const bool is_top = idx(s.z[i], dp) == 19;
    top += is_top;
    EXPECT_EQ(f.flag[i], is_top ? 1 : 0) << s.x[i] << " " << s.z[i];
  }
  EXPECT_EQ(top, 20u);
  EXPECT_EQ(f.count, top);
  for (std::size_t i = 0; i < s.boundary_count(); ++i) EXPECT_EQ(f.flag[i], 0); // walls are never flagged
}

TEST(FreeSurface, SphereIsItsOuterShell) {
  const double dp = 0.02, R = 10 * dp;
  BuiltCase b = physics_case(3, dp);
  std::vector<ParticleRecord> fluid;
  for (int i = -12; i < 12; ++i)
    for (int j = -12; j < 12; ++j)
      for (int k = -12; k < 12; ++k) {
        const double x = (i + 0.5) * dp, y = (j + 0.5) * dp, z = (k + 0.5) * dp;
        if (x * x + y * y + z * z < R * R) fluid.push_back(fluid_at(x, y, z));
      }
  Simulation sim(b.physics, ParticleStore({}, fluid, false), b.domain);
  const FreeSurface f = detect_free_surface(sim);
  const ParticleStore& s = sim.particles();
  std::size_t shell = 0, shell_found = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double r = std::sqrt(s.x[i] * s.x[i] + s.y[i] * s.y[i] + s.z[i] * s.z[i]);
    if (r < R - 2.0 * dp) {
      EXPECT_EQ(f.flag[i], 0) << "inner particle at r = " << r / dp << " dp";
    }
    // The outermost particles: no lattice site farther out along their radius lies in the sphere.
    const double o[3] = {s.x[i] * (1 + dp / r), s.y[i] * (1 + dp / r), s.z[i] * (1 + dp / r)};
    if (std::sqrt(o[0] * o[0] + o[1] * o[1] + o[2] * o[2]) >= R && r > R - 0.5 * dp) {
      ++shell;
      shell_found += f.flag[i];
    }
  }
  ASSERT_GT(shell, 500u);
  EXPECT_EQ(shell_found, shell) << "every particle within dp/2 of the sphere's surface is found";
}

TEST(FreeSurface, SlopedSurfaceIsTheTopOfEveryColumn) {
  const double dp = 0.01, slope = std::tan(20 * M_PI / 180);
  BuiltCase b = physics_case(3, dp);
  std::vector<ParticleRecord> fluid;
  const int n = 30;
  auto top = [&](double x) { return 0.1 + slope * x; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < 60; ++k) {
        const double x = (i + 0.5) * dp, y = (j + 0.5) * dp, z = (k + 0.5) * dp;
        if (z < top(x)) fluid.push_back(fluid_at(x, y, z));
      }
  Simulation sim(b.physics, ParticleStore({}, fluid, false), b.domain);
  const FreeSurface f = detect_free_surface(sim);
  const ParticleStore& s = sim.particles();
  const double margin = 2.5 * b.physics.support(); // away from the block's side faces and bottom
  std::size_t columns = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.x[i] < margin || s.x[i] > n * dp - margin || s.y[i] < margin || s.y[i] > n * dp - margin || s.z[i] < margin)
      continue;
    const bool column_top = s.z[i] + dp >= top(s.x[i]);
    const double depth = (top(s.x[i]) - s.z[i]) * std::cos(20 * M_PI / 180); // normal to the slope
    if (column_top) {
      ++columns;
      EXPECT_EQ(f.flag[i], 1) << "column top at " << s.x[i] << " " << s.y[i] << " " << s.z[i];
    } else if (depth > 2.0 * dp) {
      EXPECT_EQ(f.flag[i], 0) << "particle " << depth / dp << " dp deep";
    }
    if (f.flag[i]) {
      EXPECT_NEAR(f.nx[i], -std::sin(20 * M_PI / 180), 0.2); // the normal leans up the slope
    }
  }
  EXPECT_EQ(columns, 100u); // the 10 x 10 interior columns
}

// Snapshots carry the flag, and `output` cuts them down: only the free surface (the tank's top
// layer, 20 particles), or only a region of interest.
TEST(FreeSurface, SnapshotsCarryTheFlagAndCanBeCutDown) {
  namespace fs = std::filesystem;
  const std::string base = R"(dimensions: 2
dp: 0.01
end_time: 0.001
output_interval: 1.0
physics: {h_over_dp: 2.0}
geometry:
  - wall: {min: [0, 0], max: [0.2, 0.2], faces: [left, right, bottom], layers: 3}
  - fluid: {min: [0, 0], max: [0.2, 0.2]}
)";
  auto first_snapshot = [&](const std::string& output, const std::string& name) {
    RunOptions o;
    o.output_dir = (fs::temp_directory_path() / ("froude_fs_" + name + "_" + std::to_string(::getpid()))).string();
    fs::remove_all(o.output_dir);
    run_case(parse_case(base + output, name + ".yaml"), o);
    const io::VtpData d = io::read_vtp(o.output_dir + "/snapshots/particles_00000.vtp");
    fs::remove_all(o.output_dir);
    return d;
  };
  const io::VtpData all = first_snapshot("", "all");
  const auto& flag = all.at("free_surface", "all").values;
  std::size_t flagged = 0;
  for (double v : flag) flagged += v != 0;
  EXPECT_EQ(flagged, 20u);
  EXPECT_GT(all.points, 400u); // the 400 fluid particles and the walls
  const io::VtpData top = first_snapshot("output: {only: free_surface}\n", "top");
  EXPECT_EQ(top.points, 20u);
  for (double v : top.at("free_surface", "top").values) EXPECT_EQ(v, 1.0);
  const io::VtpData box = first_snapshot("output: {region: {min: [0.05, 0.05], max: [0.1, 0.1]}}\n", "box");
  EXPECT_EQ(box.points, 25u); // 5 x 5 fluid particles, no wall inside
  const auto& pos = box.at("position", "box").values;
  for (std::size_t i = 0; i < box.points; ++i) {
    EXPECT_GE(pos[3 * i], 0.05);
    EXPECT_LE(pos[3 * i], 0.1);
  }
}
