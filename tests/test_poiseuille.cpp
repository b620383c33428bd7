// Poiseuille flow started from rest (cases/poiseuille-2d.yaml, Morris, Fox and Zhu 1997): periodic
// in x, laminar viscosity, walls with the Morris no-slip. The velocity of every fluid particle is
// compared with the series solution during the start-up and with the parabola at steady state
// (max |u - u_exact| <= 0.02 u_max at steady state).
#include <gtest/gtest.h>

#include <cmath>

#include "test_support.hpp"

using namespace froude;

namespace {

constexpr double kF = 2e-4, kNu = 1e-6, kL = 1e-3, kUmax = kF * kL * kL / (8 * kNu);

// Morris et al. (1997) eq. 21: the parabola minus the decaying odd sine modes.
double u_exact(double z, double t) {
  const double pi = std::acos(-1.0);
  double u = kF / (2 * kNu) * z * (kL - z);
  for (int n = 0; n < 200; ++n) {
    const double m = 2 * n + 1;
    u -= 4 * kF * kL * kL / (kNu * pi * pi * pi * m * m * m) * std::sin(pi * z * m / kL) *
         std::exp(-m * m * pi * pi * kNu * t / (kL * kL));
  }
  return u;
}

double max_error(const Simulation& sim) {
  const ParticleStore& s = sim.particles();
  double e = 0;
  for (std::size_t i = s.fluid_begin(); i < s.size(); ++i)
    e = std::max(e, std::fabs(double(s.vx[i]) - u_exact(s.z[i], sim.time())));
  return e / kUmax;
}

} // namespace

TEST(Poiseuille, StartUpAndSteadyProfile) {
  const BuiltCase b = build_case(test::load_case("cases/poiseuille-2d.yaml"));
  ASSERT_NEAR(b.physics.eos.c0, std::sqrt(kF * kL / 0.01), 1e-9); // Morris' criterion
  Simulation sim(b.physics, b.particles, b.domain);
  const std::size_t n0 = sim.particles().size();
  for (double t : {0.0225, 0.045, 0.1125, 0.225}) {
    while (sim.time() < t) sim.step();
    const double e = max_error(sim);
    std::printf("t = %.4f s: max |u - u_series| = %.4f u_max\n", sim.time(), e);
    EXPECT_LT(e, 0.03) << "start-up at t = " << sim.time();
  }
  while (sim.time() < 1.0) sim.step(); // 10 decay times of the slowest mode: steady
  const double e = max_error(sim);
  std::printf("steady (t = %.3f s): max |u - u_exact| = %.4f u_max\n", sim.time(), e);
  EXPECT_LE(e, 0.02); // 2 % of u_max at steady state
  EXPECT_EQ(sim.particles().size(), n0); // nothing left through the periodic seam
  EXPECT_EQ(sim.excluded(), 0u);
}
