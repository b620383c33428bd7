#include "froude/run/across_ranks.hpp"

namespace froude {

double sample_across_ranks(const Gauge& g, parallel::PartitionedSimulation& part) {
  parallel::Comm& comm = part.comm();
  const Simulation& sim = part.sim();
  switch (g.scope()) {
  case GaugeScope::maximum: return comm.max(g.sample(sim));
  case GaugeScope::gathered: {
    const std::vector<double> mine = g.contribution(sim);
    parallel::Bytes b(mine.size() * sizeof(double));
    if (!mine.empty()) std::memcpy(b.data(), mine.data(), b.size());
    std::vector<double> all;
    for (const parallel::Bytes& part_b : comm.all_gather(b)) {
      const std::size_t n = part_b.size() / sizeof(double), at = all.size();
      all.resize(at + n);
      if (n) std::memcpy(all.data() + at, part_b.data(), part_b.size());
    }
    return g.combine(std::move(all));
  }
  case GaugeScope::point: break;
  }
  // The owner of the anchor's column has every neighbour of the point (its ghosts): its sample is
  // the whole domain's, and a sum with zeros from the others keeps it exact.
  const int owner = part.slabs().owner(sim.grid().coord(0, g.anchor_x()));
  double v[1] = {comm.rank() == owner ? g.sample(sim) : 0.0};
  comm.sum(v);
  return v[0];
}

} // namespace froude
