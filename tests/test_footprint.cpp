// The wetted footprint and the surface pressure integral of a body (solver/body_loads.hpp), the
// start attitude and settling check of the towing tank (towtank/). Reference for the footprint:
// a box 0.2 m square held with its bottom 0.08 m below still water (hydrostatic initial state):
// wetted surface = bottom + sides below the waterline = 0.04 + 4 x 0.2 x 0.08 = 0.104 m^2,
// buoyancy -sum p n dA = rho g V = 1000 x 9.81 x 0.2 x 0.2 x 0.08 = 31.39 N (Archimedes).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "froude/solver/body_loads.hpp"
#include "froude/towtank/tow_statistics.hpp"
#include "test_support.hpp"

using namespace froude;

namespace {

std::string box_in_water(const std::string& boundary) {
  return "dimensions: 3\ndp: 0.02\nphysics: {coefsound: 20, hydrostatic_walls: true, boundary: " + boundary +
         "}\n"
         "geometry:\n"
         "  - fluid: {min: [0, 0, 0], max: [0.6, 0.6, 0.2]}\n"
         "  - wall: {min: [0, 0, 0], max: [0.6, 0.6, 0.4], faces: [left, right, front, back, bottom], layers: 4}\n"
         "bodies:\n  - name: box\n    box: {min: [0.2, 0.2, 0.12], max: [0.4, 0.4, 0.32]}\n    density: 400\n";
}

} // namespace

class Footprint : public ::testing::TestWithParam<std::string> {};

// At rest in hydrostatic water, before any step: the footprint is the submerged surface and the
// surface pressure integral is the buoyancy, whatever the boundary model (both read the fluid only).
TEST_P(Footprint, IsTheSubmergedSurfaceAndCarriesTheBuoyancy) {
  BuiltCase b = build_case(parse_case(box_in_water(GetParam()), "box.yaml"));
  Simulation sim(b.physics, b.particles, b.domain, {}, &b.bodies);
  const BodyLoads L = body_loads(sim, 0);
  std::printf("footprint %s: area %.5f m2 (0.104), -sum p n dA = [%.4f, %.4f, %.4f] N (0, 0, 31.39), length %.4f m\n",
              GetParam().c_str(), L.wetted_area, L.surface_force[0], L.surface_force[1], L.surface_force[2], L.wetted_length);
  // Half a sample row (dp/4 = 5 mm) along the 0.8 m waterline is 4 % of the area.
  EXPECT_NEAR(L.wetted_area, 0.104, 0.04 * 0.104);
  EXPECT_NEAR(L.surface_force[2], 31.39, 0.02 * 31.39);
  EXPECT_NEAR(L.surface_force[0], 0.0, 0.005 * 31.39);
  EXPECT_NEAR(L.surface_force[1], 0.0, 0.005 * 31.39);
  EXPECT_NEAR(L.wetted_length, 0.2, 0.02); // the bottom's extent along x, within a sample spacing
}

INSTANTIATE_TEST_SUITE_P(BoundaryModels, Footprint, ::testing::Values("dbc", "mdbc"));

// A point is wetted where fluid fills enough of its support and carries pressure onto it.
TEST(FootprintSum, NeedsFluidAndPositivePressure) {
  FootprintSum dry;
  dry.add(0.5 * kFootprintFraction, 1000.0);
  EXPECT_FALSE(dry.wet()); // too little fluid around
  FootprintSum above;
  above.add(0.3, -50.0);
  EXPECT_FALSE(above.wet()); // the pressure carried to it is below ambient: above the surface
  FootprintSum wet;
  wet.add(0.2, 100.0);
  wet.add(0.1, 400.0);
  EXPECT_TRUE(wet.wet());
  EXPECT_DOUBLE_EQ(wet.pressure(), 200.0);
}

// Settling: a decaying oscillation about 10 settles when its 0.25 s block means stay within the band.
TEST(Settling, IsWhenTheBlockMeansStayInTheBand) {
  std::vector<double> t, v;
  for (int i = 0; i <= 5000; ++i) {
    t.push_back(0.001 * i);
    v.push_back(10.0 + 5.0 * std::exp(-t.back() / 0.5)); // within 0.5 of 10 from t = 0.5 ln 10 = 1.15 s
  }
  const double ts = settling_time(t, v, 10.0, 0.5);
  // The block [1.0, 1.25) is 10 (e^-2 - e^-2.5) = 0.532 off (out), [1.25, 1.5) 0.323 (in).
  EXPECT_NEAR(ts, 1.25, 2e-3);
  EXPECT_NEAR(settling_time(t, v, 10.0, 10.0), 0.0, 1e-12); // every block in: from the start
  // Still moving at the end (a drift): the last time.
  std::vector<double> ramp(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) ramp[i] = t[i];
  EXPECT_NEAR(settling_time(t, ramp, 2.5, 0.1), 5.0, 1e-9);
}
