// The interaction loops are compiled once per instruction set and run on any number of threads;
// these tests hold them to one answer. References: the portable (generic) copy of the same loops,
// and the same run repeated ("bitwise-reproducible results for a fixed thread count").
#include <gtest/gtest.h>
#include <omp.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "froude/backends/cpu/cpu_backend.hpp"
#include "froude/backends/cpu/interactions.hpp"
#include "froude/setup/case_builder.hpp"
#include "froude/setup/case_reader.hpp"
#include "froude/solver/simulation.hpp"

using namespace froude;

namespace {

BuiltCase built(const std::string& rel) {
  return build_case(read_case(std::string(FROUDE_SOURCE_DIR) + "/" + rel));
}

Simulation make_sim(BuiltCase& b) {
  return Simulation(b.physics, b.particles, b.domain, b.open_boundaries, b.bodies.bodies.empty() ? nullptr : &b.bodies);
}

struct Pass {
  std::vector<float> ax, ay, az, drho;
  cpu::InteractionStats stats;
};

// One pass of the pair interactions over the state a simulation has reached, on one instruction set.
Pass interactions(Simulation& sim, cpu::Isa isa) {
  const std::size_t n = sim.particles().size();
  Pass r{std::vector<float>(n), std::vector<float>(n), std::vector<float>(n), std::vector<float>(n), {}};
  r.stats = dynamic_cast<froude::cpu::CpuBackend&>(sim.backend()).pair_pass(isa, {r.ax.data(), r.ay.data(), r.az.data(), r.drho.data()});
  return r;
}

double max_abs(const std::vector<float>& v) {
  double m = 0;
  for (float x : v) m = std::max(m, double(std::fabs(x)));
  return m;
}

double max_diff(const std::vector<float>& a, const std::vector<float>& b) {
  double m = 0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, double(std::fabs(a[i] - b[i])));
  return m;
}

template <class T>
bool same_bytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

} // namespace

// Every compiled path against the portable one, on cases that switch on each template variant:
// plain DBC walls with Fourtakas diffusion (2-D and 3-D dam breaks), laminar viscosity with the
// Morris no-slip (Poiseuille), normal-only wall viscosity with periodic seams and open boundaries
// (channel), and floating-body particles (box). The paths differ only by rounding: fused
// multiply-adds and float sums of ~50-100 terms that cancel to the result. Tolerance 5e-4 of each
// field's scale (measured: at most 5e-5, on the floating box's body particles, whose sums are the
// least cancelled); the density rate's scale is at least rho0 v_max / h, the size of a single
// continuity term, because in a shear flow (Poiseuille) the rates cancel to almost nothing.
// Lattice pairs sit exactly at the support radius (2h = 2 sqrt(2) dp in 2-D), where one rounding
// decides in or out; the kernel gradient vanishes there, so only the count moves (measured
// 0.4 %, tolerance 1 %).
TEST(InteractionPaths, EveryInstructionSetMatchesThePortableLoops) {
  const cpu::Isa best = cpu::detect_isa();
  for (const char* rel : {"cases/bench/dambreak-2d-dsph.yaml", "cases/dambreak-3d.yaml", "cases/poiseuille-2d.yaml",
                          "cases/channel-2d.yaml", "cases/floating-box-2d.yaml"}) {
    BuiltCase b = built(rel);
    Simulation sim = make_sim(b);
    for (int k = 0; k < 3; ++k) sim.step(); // sorted, with motion and density variation
    const Pass ref = interactions(sim, cpu::Isa::generic);
    const auto& s = sim.particles();
    double vmax = 0;
    for (std::size_t i = 0; i < s.size(); ++i)
      vmax = std::max(vmax, std::sqrt(double(s.vx[i]) * s.vx[i] + double(s.vy[i]) * s.vy[i] + double(s.vz[i]) * s.vz[i]));
    const double rho_rate_scale = std::max(max_abs(ref.drho), sim.params().eos.rho0 * vmax / sim.params().h);
    const double accel_scale = std::max({max_abs(ref.ax), max_abs(ref.ay), max_abs(ref.az)});
    for (cpu::Isa isa : {cpu::Isa::avx2, cpu::Isa::avx512}) {
      if (int(isa) > int(best)) continue; // this processor lacks it: the dispatcher never picks it
      const Pass p = interactions(sim, isa);
      SCOPED_TRACE(std::string(rel) + " " + cpu::isa_name(isa));
      EXPECT_NEAR(double(p.stats.pairs), double(ref.stats.pairs), 0.01 * double(ref.stats.pairs));
      EXPECT_NEAR(p.stats.max_visc_dt, ref.stats.max_visc_dt, 1e-5 * ref.stats.max_visc_dt);
      const double ea = std::max({max_diff(p.ax, ref.ax), max_diff(p.ay, ref.ay), max_diff(p.az, ref.az)}) / accel_scale;
      const double er = max_diff(p.drho, ref.drho) / rho_rate_scale;
      EXPECT_LT(ea, 5e-4);
      EXPECT_LT(er, 5e-4);
      std::printf("%-34s %-7s acceleration %.1e, density rate %.1e of scale; pairs %+.2f %%\n", rel,
                  cpu::isa_name(isa), ea, er, 100.0 * (double(p.stats.pairs) / double(ref.stats.pairs) - 1.0));
    }
  }
}

// Each particle's sums are formed by one thread in a fixed order, whatever the schedule, so a
// run is bitwise the same when repeated with the same thread count, and also across thread counts.
TEST(InteractionPaths, RunsAreBitwiseReproducible) {
  const int threads_before = omp_get_max_threads();
  auto run = [](int threads) {
    omp_set_num_threads(threads);
    BuiltCase b = built("cases/bench/dambreak-2d-dsph.yaml");
    Simulation sim = make_sim(b);
    for (int k = 0; k < 40; ++k) sim.step();
    return sim.particles();
  };
  const ParticleStore a = run(2), b = run(2), c = run(1);
  omp_set_num_threads(threads_before);
  for (const ParticleStore* other : {&b, &c}) {
    EXPECT_TRUE(same_bytes(a.x, other->x));
    EXPECT_TRUE(same_bytes(a.z, other->z));
    EXPECT_TRUE(same_bytes(a.vx, other->vx));
    EXPECT_TRUE(same_bytes(a.vz, other->vz));
    EXPECT_TRUE(same_bytes(a.rho, other->rho));
    EXPECT_TRUE(same_bytes(a.id, other->id));
  }
}

// The neighbour search and the chunk skipping drop nothing: the pairs the loops count equal a
// brute-force count over all particle pairs (double precision) on a jittered block with walls,
// where no pair sits within rounding of the support radius (tolerance 2 pairs of 3e4-1.4e5;
// measured: equal).
TEST(InteractionPaths, PairCountMatchesBruteForce) {
  for (int dim : {2, 3}) {
    const std::string yaml = fmt::format(R"(
dimensions: {0}
dp: 0.01
physics: {{gravity: {1}, reference_speed: 1.0, hydrostatic_fluid: false, fixed_dt: 1e-5}}
geometry:
  - wall: {{min: {2}, max: {3}, faces: [left, bottom], layers: 2}}
  - fluid: {{min: {2}, max: {4}}}
)", dim, dim == 2 ? "[0, 0]" : "[0, 0, 0]", dim == 2 ? "[0, 0]" : "[0, 0, 0]",
                                         dim == 2 ? "[0.4, 0.3]" : "[0.12, 0.1, 0.1]",
                                         dim == 2 ? "[0.3, 0.2]" : "[0.1, 0.08, 0.08]");
    BuiltCase b = build_case(parse_case(yaml, "block.yaml"));
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-0.3, 0.3);
    auto& st = b.particles;
    for (std::size_t i = st.boundary_count(); i < st.size(); ++i) {
      st.x[i] += 0.01 * u(rng);
      st.z[i] += 0.01 * u(rng);
      if (dim == 3) st.y[i] += 0.01 * u(rng);
    }
    Simulation sim = make_sim(b);
    sim.step();
    const Pass p = interactions(sim, cpu::detect_isa());
    // The loops count, per fluid particle, its fluid and wall neighbours, and per wall particle
    // its fluid neighbours (DBC): ordered fluid-fluid pairs plus each fluid-wall pair twice.
    const auto& s = sim.particles();
    const double r2max = 4.0 * sim.params().h * sim.params().h;
    const std::size_t nb = s.boundary_count();
    auto within = [&](std::size_t i, std::size_t j) {
      const double dx = s.x[i] - s.x[j], dy = dim == 3 ? s.y[i] - s.y[j] : 0.0, dz = s.z[i] - s.z[j];
      return dx * dx + dy * dy + dz * dz < r2max;
    };
    std::uint64_t fluid_fluid = 0, fluid_wall = 0;
    for (std::size_t c = nb; c < s.size(); ++c) {
      for (std::size_t a = nb; a < s.size(); ++a) fluid_fluid += a != c && within(a, c) ? 1 : 0;
      for (std::size_t a = 0; a < nb; ++a) fluid_wall += within(a, c) ? 1 : 0;
    }
    const std::uint64_t expected = fluid_fluid + 2 * fluid_wall;
    EXPECT_NEAR(double(p.stats.pairs), double(expected), 2.0) << dim << "-D";
    std::printf("%d-D: %llu pairs counted by the loops, %llu by brute force\n", dim,
                static_cast<unsigned long long>(p.stats.pairs), static_cast<unsigned long long>(expected));
  }
}
