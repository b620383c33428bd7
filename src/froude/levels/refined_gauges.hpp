#pragma once
// A gauge's sample in a refined run: a point gauge on the finest level whose box holds its point
// (a level gauge's line on the finest level whose box holds the surface the coarsest level reads);
// a bound over the fluid (max velocity) the largest over
// the levels; a sum over the fluid (the surge front) from every level's contribution, as a
// partitioned run combines its ranks'.
#include "froude/gauges/gauges.hpp"
#include "froude/levels/refined_simulation.hpp"

namespace froude {

double sample_refined(const Gauge& g, const RefinedSimulation& r);

} // namespace froude
