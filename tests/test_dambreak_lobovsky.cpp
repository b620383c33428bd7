// 2-D dam break of Lobovsky et al. (2014) (cases/dambreak-lobovsky-2d.yaml): column L0 = 0.6 m,
// H = 0.3 m. The surge front, as X = (x_front - L0) / H against T = t sqrt(g / H), must lie within
// 10 % on average of the ETSIN experiment (tests/data/dambreak-front, see its SOURCE.md) over
// 1 <= T <= 2.5, at dp = H/30 and H/60. Converged SPH is known to run about 9 % ahead of it.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>

#include "froude/gauges/gauges.hpp"
#include "test_support.hpp"

using namespace froude;

namespace {

double mean_front_error(double dp) {
  const CaseConfig c = test::load_case("cases/dambreak-lobovsky-2d.yaml", {fmt::format("dp={}", dp)});
  BuiltCase b = build_case(c);
  const double H = 0.3, L0 = 0.6, g = 9.81;
  EXPECT_NEAR(b.fluid.height(), H, 1e-9);
  EXPECT_NEAR(b.fluid.x_max, L0, 1e-9);
  const auto etsin = test::read_table(test::source_path("tests/data/dambreak-front/lobovsky-2014-etsin-H03.dat"));
  const double z_floor = b.fluid.z_floor, x_wall = b.fluid.x_min;
  Simulation sim(b.physics, std::move(b.particles), b.domain);
  const double t_scale = std::sqrt(H / g);
  double err_sum = 0;
  int n = 0;
  double next_T = 1.0;
  while (next_T <= 2.5 + 1e-9) {
    sim.step();
    const double T = sim.time() / t_scale;
    if (T < next_T) continue;
    const double X = (surge_front(sim, z_floor, 0.5 * H, 3 * dp) - x_wall - L0) / H;
    const double X_ref = test::interpolate(etsin, T);
    err_sum += std::fabs(X - X_ref) / X_ref;
    ++n;
    next_T += 0.05;
  }
  EXPECT_EQ(sim.excluded(), 0u);
  return err_sum / n;
}

} // namespace

TEST(DamBreakLobovsky, FrontAgainstEtsinAtHOver30) {
  const double e = mean_front_error(0.3 / 30);
  std::printf("Lobovsky dam break, dp = H/30: mean |X - X_ETSIN| / X_ETSIN = %.2f %%\n", 100 * e);
  EXPECT_LT(e, 0.10);
}

TEST(DamBreakLobovsky, FrontAgainstEtsinAtHOver60) {
  const double e = mean_front_error(0.3 / 60);
  std::printf("Lobovsky dam break, dp = H/60: mean |X - X_ETSIN| / X_ETSIN = %.2f %%\n", 100 * e);
  EXPECT_LT(e, 0.10);
}
