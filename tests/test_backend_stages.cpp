// The backend interface's stages (backends/backend.hpp), called directly on both backends from
// one store: what each stage promises, independent of Simulation's step sequence. The CPU backend
// and the device engine's OpenMP build sum neighbours in a different order, so values are held to
// float rounding of their scale (5e-4, as tests/test_device_backend.cpp), counts exactly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <unordered_map>
#include <vector>

#include "froude/backends/cpu/cpu_backend.hpp"
#include "froude/backends/device/device_engine.hpp"
#include "device_test_support.hpp"

using namespace froude;
using namespace froude::test;

namespace {

CellGrid grid_of(const BuiltCase& b) {
  const Domain& d = b.domain;
  return CellGrid::make(b.physics.dim, d.lo, d.hi, b.physics.min_cell_side(), d.periodic, d.mirror_lo, d.mirror_hi);
}

std::unique_ptr<Backend> make_backend(const BuiltCase& b, BackendKind kind) {
  const CellGrid g = grid_of(b);
  if (kind == BackendKind::device)
    return device::make_backend(b.physics, g, b.physics.min_cell_side() - b.physics.support(), b.particles, {},
                                device::DeviceSystem::openmp);
  return std::make_unique<cpu::CpuBackend>(b.physics, g, b.particles, VerletHistory{});
}

double max_abs(const std::vector<float>& v) {
  double m = 0;
  for (float x : v) m = std::max(m, double(std::fabs(x)));
  return m;
}

// Largest difference of a per-particle array between two backends, particles matched by id.
template <class T>
double largest_difference(const HostArrays& a, const std::vector<T>& va, const HostArrays& b, const std::vector<T>& vb) {
  std::unordered_map<std::uint32_t, std::size_t> at;
  for (std::size_t i = 0; i < b.store->size(); ++i) at[b.store->id[i]] = i;
  double d = 0;
  for (std::size_t i = 0; i < a.store->size(); ++i) d = std::max(d, std::fabs(double(va[i]) - double(vb[at.at(a.store->id[i])])));
  return d;
}

const char* kDamBreak = R"(dimensions: 2
dp: 0.02
domain: {min: [-0.1, -0.1], max: [1.1, 0.8]}
geometry:
  - wall: {min: [0, 0], max: [1.0, 0.7], faces: [bottom, left, right], layers: 2}
  - fluid: {min: [0, 0], max: [0.4, 0.5], velocity: [1, 0]}
)";

} // namespace

// The first stages of a Symplectic step on both: the same pair pass (forces, density rates, pair
// count), the same dt reductions, the same predicted state.
TEST(BackendStages, BothBackendsRunTheSameStages) {
  const BuiltCase b = from_text(kDamBreak);
  auto cpu = make_backend(b, BackendKind::cpu);
  auto dev = make_backend(b, BackendKind::device);
  EXPECT_STREQ(cpu->name(), "cpu");
  EXPECT_STREQ(dev->name(), "device");
  std::vector<PassStats> st;
  for (Backend* e : {cpu.get(), dev.get()}) {
    EXPECT_FALSE(e->flag_particles(nullptr));
    EXPECT_EQ(e->sort_fluid(false), 0u);
    st.push_back(e->pair_pass(nullptr));
  }
  EXPECT_GT(st[0].pairs, 0u);
  EXPECT_EQ(st[0].pairs, st[1].pairs);
  EXPECT_GE(st[0].lanes, st[0].pairs);
  EXPECT_EQ(st[1].lanes, st[1].pairs); // no SIMD lanes on the device
  const HostArrays hc = cpu->host_arrays(), hd = dev->host_arrays();
  ASSERT_EQ(hc.store->size(), hd.store->size());
  const double as = std::max({max_abs(*hc.ax), max_abs(*hc.az), 1e-9}), rs = std::max(max_abs(*hc.drho), 1e-9);
  EXPECT_LT(largest_difference(hc, *hc.ax, hd, *hd.ax) / as, 5e-4);
  EXPECT_LT(largest_difference(hc, *hc.az, hd, *hd.az) / as, 5e-4);
  EXPECT_LT(largest_difference(hc, *hc.drho, hd, *hd.drho) / rs, 5e-4);
  EXPECT_NEAR(cpu->max_force_squared(), dev->max_force_squared(), 1e-3 * cpu->max_force_squared());
  EXPECT_NEAR(st[0].max_visc_dt, st[1].max_visc_dt, 1e-3 * std::max(st[0].max_visc_dt, 1e-6f));

  const double dt = 1e-4;
  for (Backend* e : {cpu.get(), dev.get()}) {
    e->save_start();
    e->update(UpdateStage::symplectic_predict, dt);
  }
  const HostArrays pc = cpu->host_arrays(), pd = dev->host_arrays();
  const double dp = b.physics.dp;
  EXPECT_LT(largest_difference(pc, pc.store->z, pd, pd.store->z) / dp, 1e-5);
  EXPECT_LT(largest_difference(pc, pc.store->vz, pd, pd.store->vz), 1e-6 + 5e-4 * as * dt);
  EXPECT_LT(largest_difference(pc, pc.store->x, pd, pd.store->x) / dp, 1e-5);
  EXPECT_NEAR(cpu->max_fluid_speed(), dev->max_fluid_speed(), 1e-5);
  EXPECT_GT(cpu->max_fluid_speed(), 0.f);
}

// The guard flags what left the domain and what an open boundary removed; the sort drops both and
// counts as lost only the particle that left (the zone counts its own).
TEST(BackendStages, SortDropsTheFlaggedAndCountsWhatIsLost) {
  BuiltCase b = from_text(kDamBreak);
  ParticleStore& s = b.particles;
  const std::size_t nb = s.boundary_count(), nf = s.fluid_count();
  s.x[nb + 5] = 5.0; // outside the domain
  for (BackendKind kind : {BackendKind::cpu, BackendKind::device}) {
    auto e = make_backend(b, kind);
    EXPECT_FALSE(e->flag_particles(nullptr)) << e->name(); // leaving the domain does not stop a run
    EXPECT_EQ(e->sort_fluid(false), 1u) << e->name();
    EXPECT_EQ(e->host_arrays().store->fluid_count(), nf - 1) << e->name();
  }
  auto cpu = make_backend(b, BackendKind::cpu);
  std::vector<std::uint8_t> removed(nf, 0);
  removed[0] = removed[1] = removed[2] = 1;
  EXPECT_FALSE(cpu->flag_particles(removed.data()));
  EXPECT_EQ(cpu->sort_fluid(false), 1u);
  EXPECT_EQ(cpu->host_arrays().store->fluid_count(), nf - 4);
}

// A density past the guard's limits stops the run on both backends.
TEST(BackendStages, GuardStopsOnBoth) {
  BuiltCase b = from_text(kDamBreak);
  b.particles.rho[b.particles.boundary_count() + 7] = 2.0f * b.physics.rho_max;
  for (BackendKind kind : {BackendKind::cpu, BackendKind::device}) {
    auto e = make_backend(b, kind);
    EXPECT_TRUE(e->flag_particles(nullptr)) << e->name();
  }
}

// The device's host copy follows the stages: refreshed after a stage ran, not before.
TEST(BackendStages, DeviceHostCopyFollowsTheStages) {
  const BuiltCase b = from_text(kDamBreak);
  auto dev = make_backend(b, BackendKind::device);
  dev->flag_particles(nullptr);
  dev->sort_fluid(false);
  dev->pair_pass(nullptr);
  dev->save_start();
  const std::vector<double> x_before = dev->host_arrays().store->x; // a copy taken between stages
  const double dt = 1e-3;
  dev->update(UpdateStage::symplectic_predict, dt);
  const HostArrays h = dev->host_arrays();
  const std::vector<double>& x_after = h.store->x;
  ASSERT_EQ(x_before.size(), x_after.size());
  // The predictor carries the water (at 1 m/s) half a step: 0.5 dt v0 = 0.5 mm, the walls stay.
  for (std::size_t i = 0; i < x_after.size(); ++i)
    ASSERT_NEAR(x_after[i] - x_before[i], i < h.store->boundary_count() ? 0.0 : 0.5 * dt, 1e-7) << i;
  EXPECT_EQ(dev->host_arrays().store->x, x_after); // no stage since: the same copy
}
