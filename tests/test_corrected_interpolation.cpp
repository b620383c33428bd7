// The first-order corrected interpolation at many points at once (boundaries/
// corrected_interpolation.hpp: the points taken cell by cell, the neighbours' moments summed in
// vector lanes) against the neighbour-by-neighbour form the device's buffer stage adds
// (sph::CorrectedSums::add over the one point-radius query): a 3-D block of water that has moved
// for a while, with a periodic seam in x and a mirror plane at y = 0, sampled at random points,
// on the plane and at the seam. The two differ only by the order of the sums: the values agree to
// 1e-9 of their scale, the neighbour counts and the first-order flags exactly.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "froude/boundaries/corrected_interpolation.hpp"
#include "froude/neighbours/near_point.hpp"
#include "froude/sph/kernels.hpp"
#include "test_support.hpp"

using namespace froude;

namespace {

sph::CorrectedSample one_by_one(const Simulation& sim, const double p[3], double det) {
  const ParticleStore& s = sim.particles();
  const PhysicsParams& prm = sim.params();
  return sph::with_kernel(prm.kernel, prm.dim, prm.h, [&](const auto& kern) {
    sph::CorrectedSums sums(prm.dim);
    for_each_near_point(sim.grid(), sim.fluid_cells().begin.data(), s.boundary_count(), s.x.data(), s.y.data(),
                        s.z.data(), p, prm.support(), [&](std::size_t j, const double* d, double r2, const CellImage& im) {
      if (s.kind[j] != std::uint8_t(ParticleKind::fluid)) return;
      const double r[3] = {-d[0], -d[1], -d[2]};
      const double dist = std::sqrt(r2), vol = prm.mass_fluid / double(s.rho[j]);
      const double f[sph::kSampleFields] = {im.sign[0] * s.vx[j], im.sign[1] * s.vy[j], im.sign[2] * s.vz[j], s.rho[j]};
      sums.add(r, double(kern.w(float(dist))) * vol, dist > 0 ? double(kern.grad_factor(float(dist))) * vol : 0.0, f);
    });
    return sums.solve(det);
  });
}

} // namespace

TEST(CorrectedInterpolation, ManyPointsAtOnceMatchTheNeighbourByNeighbourSums) {
  const BuiltCase b = build_case(parse_case(R"(dimensions: 3
dp: 0.025
domain: {min: [0, 0, -0.1], max: [0.5, 0.25, 0.4]}
periodic: [x]
symmetry: [ymin]
physics: {reference_speed: 2}
geometry:
  - wall: {min: [0, -0.25, 0], max: [0.5, 0.25, 0.4], faces: [bottom, back], layers: 3}
  - fluid: {min: [0, -0.25, 0], max: [0.25, 0.25, 0.2]}
)",
                                            "many.yaml"));
  Simulation sim(b.physics, b.particles, b.domain);
  for (int k = 0; k < 60; ++k) sim.step(); // the column slumps: velocities everywhere, disordered positions
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<std::array<double, 3>> points;
  for (int q = 0; q < 400; ++q) points.push_back({0.5 * u(rng), 0.25 * u(rng), 0.25 * u(rng)});
  for (double z : {0.02, 0.1, 0.19}) {
    points.push_back({0.3, 0.0, z});       // on the mirror plane
    points.push_back({0.0, 0.1, z});       // at the seam
    points.push_back({0.5 - 1e-9, 0.1, z}); // and just before it
  }
  const double det = 1e-3;
  const std::vector<sph::CorrectedSample> many =
      corrected_interpolation(sim.particles(), sim.grid(), sim.fluid_cells(), sim.params(), points, det);
  ASSERT_EQ(many.size(), points.size());
  const double scale[sph::kSampleFields] = {1.0, 1.0, 1.0, 1000.0};
  int first_order = 0, empty = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const sph::CorrectedSample want = one_by_one(sim, points[i].data(), det);
    const sph::CorrectedSample& got = many[i];
    ASSERT_EQ(got.neighbours, want.neighbours) << "point " << i;
    ASSERT_EQ(got.first_order, want.first_order) << "point " << i;
    for (int q = 0; q < sph::kSampleFields; ++q) {
      EXPECT_NEAR(got.value[q], want.value[q], 1e-9 * scale[q]) << "point " << i << " field " << q;
      for (int a = 0; a < 3; ++a) EXPECT_NEAR(got.gradient[q][a], want.gradient[q][a], 1e-7 * scale[q]);
    }
    EXPECT_NEAR(got.kernel_sum, want.kernel_sum, 1e-12);
    // One point alone is the same as among the others, to the last bit.
    const sph::CorrectedSample alone = corrected_interpolation(sim.particles(), sim.grid(), sim.fluid_cells(),
                                                               sim.params(), points[i].data(), det);
    EXPECT_EQ(alone.value[0], got.value[0]);
    EXPECT_EQ(alone.value[3], got.value[3]);
    first_order += got.first_order ? 1 : 0;
    empty += got.neighbours == 0 ? 1 : 0;
  }
  // The points reach into the water, its surface and the air above it.
  EXPECT_GT(first_order, 100);
  EXPECT_GT(empty, 20);
}
