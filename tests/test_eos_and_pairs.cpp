// Equation of state round trip and the antisymmetry of the pair forces.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "froude/setup/case_builder.hpp"
#include "froude/setup/case_reader.hpp"
#include "froude/solver/simulation.hpp"
#include "froude/sph/eos.hpp"

using namespace froude;

TEST(Eos, TaitRoundTrip) {
  const auto eos = sph::TaitEos::make(1000.0, 30.0, 7.0);
  EXPECT_FLOAT_EQ(eos.pressure(1000.f), 0.f);
  for (double p : {-1e4, 0.0, 1e3, 2.5e4, 1e5}) {
    const double rho = eos.density(p);
    EXPECT_NEAR(double(eos.pressure(float(rho))), p, 1e-4 * std::max(1.0, std::fabs(eos.b * 1e-2)))
        << "p = " << p;
  }
  // B = c0^2 rho0 / gamma, so dP/drho at rho0 is c0^2.
  const float d = 0.01f;
  EXPECT_NEAR((eos.pressure(1000.f + d) - eos.pressure(1000.f - d)) / (2 * d), 900.0, 2.0);
}

namespace {

// An isolated block of fluid (no walls, no gravity) with random velocities and densities.
Simulation isolated_block(int dim, const std::string& kernel, const std::string& viscosity) {
  const std::string yaml = fmt::format(R"(
dimensions: {0}
dp: 0.01
physics: {{kernel: {1}, viscosity: {2}, alpha: 0.1, nu: 1e-3, gravity: {3}, reference_speed: 1.0,
          hydrostatic_fluid: false, fixed_dt: 1e-5}}
geometry:
  - fluid: {{min: {4}, max: {5}}}
)", dim, kernel, viscosity, dim == 2 ? "[0, 0]" : "[0, 0, 0]", dim == 2 ? "[0, 0]" : "[0, 0, 0]",
                                       dim == 2 ? "[0.2, 0.15]" : "[0.08, 0.07, 0.06]");
  BuiltCase b = build_case(parse_case(yaml, "block.yaml"));
  std::mt19937 rng(42);
  std::uniform_real_distribution<float> u(-1.f, 1.f);
  auto& s = b.particles;
  for (std::size_t i = 0; i < s.size(); ++i) {
    s.vx[i] = u(rng);
    s.vz[i] = u(rng);
    if (dim == 3) s.vy[i] = u(rng);
    s.rho[i] = 1000.f + 5.f * u(rng);
    s.x[i] += 0.002 * u(rng);
    s.z[i] += 0.002 * u(rng);
  }
  return Simulation(b.physics, std::move(b.particles), b.domain);
}

} // namespace

TEST(PairForces, IsolatedBlockConservesMomentum) {
  for (int dim : {2, 3})
    for (const char* kernel : {"wendland", "cubic"})
      for (const char* visc : {"artificial", "laminar"}) {
        Simulation sim = isolated_block(dim, kernel, visc);
        auto momentum = [&](double out[3]) {
          const auto& s = sim.particles();
          out[0] = out[1] = out[2] = 0;
          double scale = 0;
          for (std::size_t i = 0; i < s.size(); ++i) {
            out[0] += s.vx[i]; out[1] += s.vy[i]; out[2] += s.vz[i];
            scale += std::fabs(s.vx[i]) + std::fabs(s.vy[i]) + std::fabs(s.vz[i]);
          }
          return scale;
        };
        double p0[3], p1[3];
        const double scale = momentum(p0);
        // 20 steps with pressure forces of O(c0^2 drho / rho / h) ~ 1e3 m/s^2: each step changes
        // the velocities by ~1e-2 m/s per particle, yet the sum must not move beyond round-off.
        for (int k = 0; k < 20; ++k) sim.step();
        momentum(p1);
        for (int a = 0; a < 3; ++a)
          EXPECT_NEAR(p1[a], p0[a], 2e-6 * scale) << dim << "-D " << kernel << " " << visc << " axis " << a;
      }
}
