// Still water in a 2-D tank (cases/still-water-2d.yaml, dp = 0.01 = H/50): the bottom pressure
// matches hydrostatics, rho0 g (H_s - z), within 2 % (H_s measured by a level gauge), and after
// settling no particle drifts more than 0.1 dp per second of simulated time on average.
#include <gtest/gtest.h>

#include <cmath>
#include <unordered_map>

#include "froude/gauges/gauges.hpp"
#include "test_support.hpp"

using namespace froude;

TEST(StillWater, HydrostaticPressureAndRest) {
  const CaseConfig c = test::load_case("cases/still-water-2d.yaml");
  ASSERT_LE(c.dp, 0.5 / 50);
  BuiltCase b = build_case(c);
  const double g = 9.81, rho0 = 1000;
  Simulation sim(b.physics, std::move(b.particles), b.domain);
  const double gauge[3] = {0.5, 0, 0.05};
  const double t_settle = 1.0, t_avg0 = 1.2, t_end = 1.5;
  std::unordered_map<std::uint32_t, std::pair<double, double>> at_settle;
  double p_sum = 0, level_sum = 0, next_sample = t_avg0;
  int samples = 0;
  while (sim.time() < t_end) {
    sim.step();
    const auto& s = sim.particles();
    if (at_settle.empty() && sim.time() >= t_settle)
      for (std::size_t i = s.fluid_begin(); i < s.size(); ++i) at_settle[s.id[i]] = {s.x[i], s.z[i]};
    if (sim.time() >= next_sample) { // every 2 ms, as a gauge with interval 0.002 would
      next_sample += 0.002;
      p_sum += sample_point(sim, gauge).pressure;
      level_sum += water_level(sim, 0.5, 0, 0.0, 0.8, 0.005);
      ++samples;
    }
  }
  ASSERT_GT(samples, 100);
  EXPECT_EQ(sim.excluded(), 0u);
  const double p_mean = p_sum / samples, level = level_sum / samples;
  const double p_ref = rho0 * g * (level - gauge[2]);
  std::printf("still water: level %.5f m, p_bottom %.1f Pa, hydrostatic %.1f Pa, error %.3f %%\n", level, p_mean,
              p_ref, 100 * (p_mean - p_ref) / p_ref);
  EXPECT_NEAR(level, 0.5, 0.01);
  EXPECT_NEAR(p_mean, p_ref, 0.02 * p_ref);

  const auto& s = sim.particles();
  double worst = 0;
  for (std::size_t i = s.fluid_begin(); i < s.size(); ++i) {
    const auto& p0 = at_settle.at(s.id[i]);
    worst = std::max(worst, std::hypot(s.x[i] - p0.first, s.z[i] - p0.second));
  }
  const double rate = worst / (sim.time() - t_settle) / c.dp; // dp per second
  std::printf("still water: largest drift after settling %.4f dp/s\n", rate);
  EXPECT_LT(rate, 0.1);
}
