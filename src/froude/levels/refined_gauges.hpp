#pragma once
// A gauge's sample in a refined run: a point gauge on the finest level whose box holds its point
// (a level gauge's line on the finest level whose box holds the surface the coarsest level reads);
// a bound over the fluid (max velocity) the largest over
// the levels; a sum over the fluid (the surge front) from every level's contribution, as a
// partitioned run combines its ranks'.
#include <functional>
#include <vector>

#include "froude/gauges/gauges.hpp"
#include "froude/levels/refined_simulation.hpp"

namespace froude {

// How a gauge reads one level: the whole level's sample and its contributions to a gathered
// gauge (a partitioned run's reader takes them across the ranks).
struct LevelReader {
  std::function<double(const Gauge&, std::size_t level)> sample;
  std::function<std::vector<double>(const Gauge&, std::size_t level)> contributions;
};

// A whole-domain run's: each level as this process holds it.
double sample_refined(const Gauge& g, const RefinedSimulation& r);
double sample_refined(const Gauge& g, const RefinedSimulation& r, const LevelReader& read);

} // namespace froude
