// Micro-benchmarks of the two hot spots: one force pass (all pair terms) and the cell sort, on the
// 2-D and 3-D DualSPHysics benchmark twins. Run: build/bench/froude_microbench
#include <benchmark/benchmark.h>

#include <string>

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

// The counting sort of the fluid by cell alone.
void BM_CellSort(benchmark::State& state) {
  froude::BuiltCase b = built(kCases[state.range(0)]);
  froude::Simulation sim(b.physics, std::move(b.particles), b.domain);
  const auto& s = sim.particles();
  const std::size_t nb = s.boundary_count();
  froude::CellSorter sorter;
  froude::CellRanges ranges;
  for (auto _ : state) {
    sorter.sort(sim.grid(), s.x.data() + nb, s.y.data() + nb, s.z.data() + nb, s.fluid_count(), nullptr, ranges);
    benchmark::DoNotOptimize(ranges.begin.data());
  }
  state.SetItemsProcessed(state.iterations() * std::int64_t(s.fluid_count()));
}
BENCHMARK(BM_CellSort)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond)->UseRealTime();

} // namespace

BENCHMARK_MAIN();
