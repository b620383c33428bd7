#include "froude/levels/refined_gauges.hpp"

#include <algorithm>
#include <cmath>

namespace froude {

double sample_refined(const Gauge& g, const RefinedSimulation& r) {
  const LevelReader own{[&](const Gauge& gg, std::size_t k) { return gg.sample(r.level(k)); },
                        [&](const Gauge& gg, std::size_t k) { return gg.contribution(r.level(k)); }};
  return sample_refined(g, r, own);
}

double sample_refined(const Gauge& g, const RefinedSimulation& r, const LevelReader& read) {
  switch (g.scope()) {
    case GaugeScope::maximum: {
      double v = read.sample(g, 0);
      for (std::size_t k = 1; k < r.level_count(); ++k) v = std::max(v, read.sample(g, k));
      return v;
    }
    case GaugeScope::gathered: {
      std::vector<double> all;
      for (std::size_t k = 0; k < r.level_count(); ++k) {
        const std::vector<double> part = read.contributions(g, k);
        all.insert(all.end(), part.begin(), part.end());
      }
      return g.combine(std::move(all));
    }
    case GaugeScope::point: break;
  }
  double p[3];
  if (!g.anchor(p)) return read.sample(g, 0);
  if (!std::isnan(p[2])) return read.sample(g, r.finest_level_at(p));
  // A vertical line: where the coarsest level puts the surface (its passive particles count), then
  // the reading of the finest level there (its buffer shell carries the column into its box).
  p[2] = read.sample(g, 0);
  const std::size_t k = r.finest_level_at(p);
  return k == 0 ? p[2] : read.sample(g, k);
}

} // namespace froude
