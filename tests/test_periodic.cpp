// Periodic boundaries: a uniform lattice that fills a fully periodic domain has no edges, so
// every particle must see exactly the neighbours of an infinite lattice, feel no force and keep
// its density; a uniform current through the seams stays uniform. Plus the case checks.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>

#include "froude/io/input_error.hpp"
#include "test_support.hpp"

using namespace froude;

namespace {

// A block of fluid filling a domain periodic along every axis, no gravity, h = 2.1 dp (so no
// lattice distance falls on the support radius 4.2 dp).
std::string periodic_block(int dim, double size, double vx, double dp) {
  const std::string p = dim == 2 ? "[0, 0]" : "[0, 0, 0]";
  const std::string q = dim == 2 ? fmt::format("[{0}, {0}]", size) : fmt::format("[{0}, {0}, {0}]", size);
  return fmt::format(R"(dimensions: {}
dp: {}
domain: {{min: {}, max: {}}}
periodic: {}
physics: {{gravity: {}, h_over_dp: 2.1, reference_speed: 2.0, hydrostatic_fluid: false}}
geometry:
  - fluid: {{min: {}, max: {}, velocity: {}}}
)",
                     dim, dp, p, q, dim == 2 ? "[x, z]" : "[x, y, z]", p, p, q,
                     dim == 2 ? fmt::format("[{}, 0]", vx) : fmt::format("[{}, 0, 0]", vx));
}

// Lattice neighbours within the support of an infinite lattice (offsets i, j, k != 0).
std::uint64_t lattice_neighbours(int dim, double support_over_dp) {
  std::uint64_t n = 0;
  const int r = int(support_over_dp) + 1;
  for (int i = -r; i <= r; ++i)
    for (int j = -r; j <= r; ++j)
      for (int k = dim == 3 ? -r : 0; k <= (dim == 3 ? r : 0); ++k)
        if ((i || j || k) && i * i + j * j + k * k < support_over_dp * support_over_dp) ++n;
  return n;
}

} // namespace

class PeriodicBlock : public ::testing::TestWithParam<int> {};

TEST_P(PeriodicBlock, EveryParticleSeesAnInfiniteLattice) {
  const int dim = GetParam();
  const BuiltCase b = build_case(parse_case(periodic_block(dim, dim == 2 ? 0.2 : 0.3, 0.0, dim == 2 ? 0.01 : 0.02), "block.yaml"));
  Simulation sim(b.physics, b.particles, b.domain);
  const std::size_t n = sim.particles().size();
  ASSERT_EQ(n, dim == 2 ? 400u : 3375u); // [lo, hi) per axis: no duplicate row at the seam
  sim.step();
  // Two force passes (Symplectic) over n particles, each with the full lattice neighbourhood.
  EXPECT_EQ(sim.interactions(), 2 * n * lattice_neighbours(dim, 4.2));
  const ParticleStore& s = sim.particles();
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_LT(std::fabs(s.vx[i]) + std::fabs(s.vy[i]) + std::fabs(s.vz[i]), 1e-5) << "particle " << s.id[i];
    ASSERT_NEAR(s.rho[i], 1000.f, 1e-3) << "particle " << s.id[i];
  }
}

TEST_P(PeriodicBlock, UniformCurrentCrossesTheSeams) {
  const int dim = GetParam();
  // 2 m/s for 0.06 s (2-D) or 0.03 s (3-D, slower): 0.12 or 0.06 m of travel, so the particles
  // of that last stretch cross x = size.
  const double size = dim == 2 ? 0.2 : 0.3;
  const BuiltCase b = build_case(parse_case(periodic_block(dim, size, 2.0, dim == 2 ? 0.01 : 0.02), "block.yaml"));
  Simulation sim(b.physics, b.particles, b.domain);
  const std::size_t n = sim.particles().size();
  while (sim.time() < (dim == 2 ? 0.06 : 0.03)) sim.step();
  const ParticleStore& s = sim.particles();
  ASSERT_EQ(s.size(), n);
  EXPECT_EQ(sim.excluded(), 0u);
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_NEAR(s.vx[i], 2.0f, 1e-4) << "particle " << s.id[i];
    ASSERT_LT(std::fabs(s.vz[i]), 1e-4) << "particle " << s.id[i];
    ASSERT_GE(s.x[i], 0.0);
    ASSERT_LT(s.x[i], size);
  }
}

INSTANTIATE_TEST_SUITE_P(Dims, PeriodicBlock, ::testing::Values(2, 3));

TEST(Periodic, CaseChecks) {
  const std::string fluid = "geometry:\n  - fluid: {min: [0, 0], max: [0.2, 0.2]}\n";
  auto message = [&](const std::string& yaml) {
    try {
      build_case(parse_case(yaml, "p.yaml"));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("dp: 0.02\nperiodic: [x]\n" + fluid).find("key 'periodic': expected a 'domain' too"),
            std::string::npos);
  EXPECT_NE(message("dp: 0.02\ndomain: {min: [0, -1], max: [0.205, 1]}\nperiodic: [x]\n" + fluid)
                .find("must be a whole number of particle spacings"),
            std::string::npos);
  EXPECT_NE(message("dp: 0.02\ndomain: {min: [0, -1], max: [0.1, 1]}\nperiodic: [x]\n"
                    "geometry:\n  - fluid: {min: [0, 0], max: [0.1, 0.2]}\n")
                .find("must be at least three neighbour cells"),
            std::string::npos);
  EXPECT_NE(message("dp: 0.02\ndomain: {min: [0, -1], max: [0.2, 1]}\nperiodic: [y]\n" + fluid)
                .find("expected axes among x, z"),
            std::string::npos);
}
