// Micro-benchmarks of the hot spots on the 2-D and 3-D DualSPHysics benchmark twins: a whole step,
// one pass of the pair interactions per instruction set, the cell sort, the free-surface detection,
// and the two-thread ceiling
// of the machine itself. Run: build/bench/froude_microbench
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>
#include <string>
#include <vector>

#include "froude/backends/cpu/cpu_backend.hpp"
#include "froude/gauges/free_surface.hpp"
#include "froude/setup/case_builder.hpp"
#include "froude/setup/case_reader.hpp"
#include "froude/solver/simulation.hpp"

namespace {

froude::BuiltCase built(const std::string& rel) {
  return froude::build_case(froude::read_case(std::string(FROUDE_SOURCE_DIR) + "/" + rel));
}

const char* kCases[] = {"cases/bench/dambreak-2d-dsph.yaml", "cases/bench/dambreak-3d-dsph.yaml"};

// One Simulation step = two force passes (Symplectic) + integration + sort; reported per particle.
void BM_Step(benchmark::State& state) {
  froude::BuiltCase b = built(kCases[state.range(0)]);
  froude::Simulation sim(b.physics, std::move(b.particles), b.domain);
  for (auto _ : state) sim.step();
  state.SetItemsProcessed(state.iterations() * std::int64_t(sim.particles().size()));
  state.counters["interactions/step"] = double(sim.interactions()) / double(sim.steps());
}
BENCHMARK(BM_Step)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// The free-surface detection written into every snapshot: against BM_Step, its cost
// per snapshot in steps.
void BM_FreeSurface(benchmark::State& state) {
  froude::BuiltCase b = built(kCases[state.range(0)]);
  froude::Simulation sim(b.physics, std::move(b.particles), b.domain);
  sim.step(); // the first step's sort
  std::size_t flagged = 0;
  for (auto _ : state) flagged = froude::detect_free_surface(sim).count;
  state.SetItemsProcessed(state.iterations() * std::int64_t(sim.particles().size()));
  state.counters["flagged"] = double(flagged);
}
BENCHMARK(BM_FreeSurface)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// The counting sort of the fluid by cell; range(1) = 1: with each cell's particles in id order (what
// the step does, so that a run is the same on any rank count), from the step's order as between steps.
void BM_CellSort(benchmark::State& state) {
  froude::BuiltCase b = built(kCases[state.range(0)]);
  froude::Simulation sim(b.physics, std::move(b.particles), b.domain);
  const auto& s = sim.particles();
  const std::size_t nb = s.boundary_count();
  const std::uint32_t* ids = state.range(1) ? s.id.data() + nb : nullptr;
  state.SetLabel(ids ? "by cell, then id" : "by cell");
  froude::CellSorter sorter;
  froude::CellRanges ranges;
  for (auto _ : state) {
    sorter.sort(sim.grid(), s.x.data() + nb, s.y.data() + nb, s.z.data() + nb, s.fluid_count(), nullptr, ranges, ids);
    benchmark::DoNotOptimize(ranges.begin.data());
  }
  state.SetItemsProcessed(state.iterations() * std::int64_t(s.fluid_count()));
}
BENCHMARK(BM_CellSort)->ArgsProduct({{0, 1}, {0, 1}})->Unit(benchmark::kMicrosecond)->UseRealTime();

// One pass of the pair interactions (every pair term, fluid and walls) after a first step has
// sorted the particles; range(1) picks the instruction set (0 generic, 1 AVX2, 2 AVX-512), capped
// by what the processor has.
void BM_Interactions(benchmark::State& state) {
  froude::BuiltCase b = built(kCases[state.range(0)]);
  froude::Simulation sim(b.physics, std::move(b.particles), b.domain);
  sim.step();
  const auto isa = std::min(froude::cpu::Isa(state.range(1)), froude::cpu::detect_isa());
  state.SetLabel(froude::cpu::isa_name(isa));
  const std::size_t n = sim.particles().size();
  std::vector<float> ax(n), ay(n), az(n), drho(n);
  std::uint64_t pairs = 0;
  for (auto _ : state) {
    pairs += dynamic_cast<froude::cpu::CpuBackend&>(sim.backend()).pair_pass(isa, {ax.data(), ay.data(), az.data(), drho.data()}).pairs;
    benchmark::DoNotOptimize(ax.data());
  }
  state.SetItemsProcessed(state.iterations() * std::int64_t(n));
  state.counters["interactions/s"] = benchmark::Counter(double(pairs), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Interactions)->ArgsProduct({{0, 1}, {0, 1, 2}})->Unit(benchmark::kMillisecond)->UseRealTime();

// What two threads can gain on this machine at all, for the two kinds of work in a step. "latency":
// a dependent chain of divisions and square roots per element. "throughput": independent
// multiply-adds over an L1-resident array, vectorised, as in the pair loops; if the machine's two
// processors shared one core's arithmetic units (SMT siblings on the host), this one would not
// scale although the first does. range(0): threads; range(1): 0 latency, 1 throughput.
void BM_ParallelCeiling(benchmark::State& state) {
  const int threads = int(state.range(0));
  const bool throughput = state.range(1) == 1;
  constexpr std::size_t kPerThread = 2048;
  std::vector<float> v(kPerThread * 2, 1.5f);
  for (auto _ : state) {
#pragma omp parallel num_threads(threads)
    {
      const int t = omp_get_thread_num(), nt = omp_get_num_threads();
      // Each thread owns a contiguous share of the two slices, whatever the thread count.
      const std::size_t b = v.size() * std::size_t(t) / std::size_t(nt);
      const std::size_t e = v.size() * std::size_t(t + 1) / std::size_t(nt);
      float* __restrict x = v.data();
      if (throughput) {
        for (int k = 0; k < 512; ++k)
#pragma omp simd
          for (std::size_t i = b; i < e; ++i) x[i] = x[i] * 0.999f + 0.001f;
      } else {
        for (std::size_t i = b; i < e; ++i) {
          float y = x[i];
          for (int k = 0; k < 16; ++k) y = std::sqrt(y + 1.f / (y + 1.f));
          x[i] = y;
        }
      }
    }
    benchmark::DoNotOptimize(v.data());
  }
  state.SetLabel(throughput ? "throughput" : "latency");
  state.SetItemsProcessed(state.iterations() * std::int64_t(v.size()));
}
BENCHMARK(BM_ParallelCeiling)->ArgsProduct({{1, 2}, {0, 1}})->Unit(benchmark::kMicrosecond)->UseRealTime();

} // namespace

BENCHMARK_MAIN();
