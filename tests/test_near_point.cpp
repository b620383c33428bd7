// The one point-radius query (neighbours/near_point.hpp) against brute force: random particles in
// a domain with a periodic seam and mirror planes (some particles exactly on a plane), every
// neighbour of random points and of points on the planes and the seam found once per image, with
// the distance vector d = point - image and the image's velocity signs.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <tuple>
#include <vector>

#include "froude/neighbours/near_point.hpp"

namespace {

using froude::CellGrid;
using froude::CellImage;

struct Found {
  std::size_t j;
  double d[3];
  float sign[3];
  bool operator<(const Found& o) const {
    return std::tie(j, d[0], d[1], d[2]) < std::tie(o.j, o.d[0], o.d[1], o.d[2]);
  }
};

// Every image of particle (x, y, z) one reflection or one period away (the whole problem near the
// domain), the particle itself first; an image on its particle (a particle on the plane) is left out.
std::vector<std::pair<std::array<double, 3>, std::array<float, 3>>> images(const CellGrid& g, const double x[3]) {
  std::vector<std::pair<std::array<double, 3>, std::array<float, 3>>> out;
  std::vector<std::pair<double, float>> per_axis[3];
  for (int a = 0; a < 3; ++a) {
    per_axis[a].push_back({x[a], 1.f});
    if (g.periodic[a]) {
      per_axis[a].push_back({x[a] + g.period[a], 1.f});
      per_axis[a].push_back({x[a] - g.period[a], 1.f});
    }
    if (g.mirror_lo[a] && std::fabs(x[a] - g.plane_lo[a]) > 1e-12) per_axis[a].push_back({2 * g.plane_lo[a] - x[a], -1.f});
    if (g.mirror_hi[a] && std::fabs(x[a] - g.plane_hi[a]) > 1e-12) per_axis[a].push_back({2 * g.plane_hi[a] - x[a], -1.f});
  }
  for (const auto& [px, sx] : per_axis[0])
    for (const auto& [py, sy] : per_axis[1])
      for (const auto& [pz, sz] : per_axis[2]) out.push_back({{px, py, pz}, {sx, sy, sz}});
  return out;
}

void check(int dim, const double lo[3], const double hi[3], const bool periodic[3], const bool mlo[3], const bool mhi[3]) {
  const double radius = 0.1;
  const CellGrid g = CellGrid::make(dim, lo, hi, radius, periodic, mlo, mhi);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<double> x, y, z;
  for (int i = 0; i < 3000; ++i) {
    double p[3];
    for (int a = 0; a < 3; ++a) p[a] = lo[a] + u(rng) * (hi[a] - lo[a]);
    if (dim == 2) p[1] = 0;
    for (int a = 0; a < 3; ++a) // every tenth particle on a mirror plane
      if (i % 10 == a && mlo[a]) p[a] = lo[a];
    x.push_back(p[0]); y.push_back(p[1]); z.push_back(p[2]);
  }
  froude::CellSorter sorter;
  froude::CellRanges cells;
  sorter.sort(g, x.data(), y.data(), z.data(), x.size(), nullptr, cells);
  std::vector<double> xs, ys, zs;
  for (std::uint32_t k : sorter.permutation()) { xs.push_back(x[k]); ys.push_back(y[k]); zs.push_back(z[k]); }
  std::vector<std::array<double, 3>> queries;
  for (int q = 0; q < 300; ++q) {
    std::array<double, 3> p;
    for (int a = 0; a < 3; ++a) p[a] = lo[a] + u(rng) * (hi[a] - lo[a]);
    queries.push_back(p);
  }
  for (int a = 0; a < 3; ++a) { // points on every face: mirror planes and seams
    std::array<double, 3> p = {0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2])};
    p[a] = lo[a]; queries.push_back(p);
    p[a] = hi[a] - 1e-12; queries.push_back(p);
  }
  std::size_t total = 0;
  for (auto p : queries) {
    if (dim == 2) p[1] = 0;
    std::vector<Found> got, want;
    froude::for_each_near_point(g, cells.begin.data(), 0, xs.data(), ys.data(), zs.data(), p.data(), radius,
                                [&](std::size_t j, const double* d, double r2, const CellImage& im) {
      EXPECT_NEAR(r2, d[0] * d[0] + d[1] * d[1] + d[2] * d[2], 1e-15);
      got.push_back({j, {d[0], d[1], d[2]}, {im.sign[0], im.sign[1], im.sign[2]}});
    });
    for (std::size_t j = 0; j < xs.size(); ++j) {
      const double pj[3] = {xs[j], ys[j], zs[j]};
      for (const auto& [q, sg] : images(g, pj)) {
        const double d[3] = {p[0] - q[0], dim == 3 ? p[1] - q[1] : 0.0, p[2] - q[2]};
        if (d[0] * d[0] + d[1] * d[1] + d[2] * d[2] < radius * radius)
          want.push_back({j, {d[0], d[1], d[2]}, {sg[0], sg[1], sg[2]}});
      }
    }
    ASSERT_EQ(got.size(), want.size()) << "point " << p[0] << " " << p[1] << " " << p[2];
    std::sort(got.begin(), got.end());
    std::sort(want.begin(), want.end());
    for (std::size_t k = 0; k < got.size(); ++k) {
      ASSERT_EQ(got[k].j, want[k].j);
      for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(got[k].d[a], want[k].d[a], 1e-12);
        if (a != 1 || dim == 3) {
          EXPECT_EQ(got[k].sign[a], want[k].sign[a]);
        }
      }
    }
    total += got.size();
  }
  EXPECT_GT(total, 300u * 5u); // the queries found neighbours (about 20 each)
}

} // namespace

TEST(NearPoint, MatchesBruteForceWithASeamAndMirrorPlanes3d) {
  const double lo[3] = {0, 0, 0}, hi[3] = {1.0, 0.5, 0.4};
  const bool periodic[3] = {true, false, false}, mlo[3] = {false, true, false}, mhi[3] = {false, true, false};
  check(3, lo, hi, periodic, mlo, mhi);
}

TEST(NearPoint, MatchesBruteForceWithAMirrorPlane2d) {
  const double lo[3] = {0, -1, 0}, hi[3] = {1.0, 1, 0.5};
  const bool periodic[3] = {false, false, false}, mlo[3] = {true, false, false}, mhi[3] = {false, false, false};
  check(2, lo, hi, periodic, mlo, mhi);
}
