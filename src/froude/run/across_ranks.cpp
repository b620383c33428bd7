#include "froude/run/across_ranks.hpp"

namespace froude {

std::string message_of_finder(parallel::Comm& comm, bool found_here, const std::string& mine) {
  parallel::Bytes b;
  parallel::put(b, std::uint8_t(found_here));
  for (char ch : mine) parallel::put(b, ch);
  for (const parallel::Bytes& m : comm.all_gather(b)) {
    if (m.empty() || m[0] == std::byte{0}) continue;
    return std::string(reinterpret_cast<const char*>(m.data()) + 1, m.size() - 1);
  }
  return mine;
}

double sample_across_ranks(const Gauge& g, parallel::PartitionedSimulation& part) {
  return sample_across_ranks(g, part.comm(), part.sim(), part.slabs());
}

std::vector<double> contributions_across_ranks(const Gauge& g, parallel::Comm& comm, const Simulation& sim) {
  const std::vector<double> mine = g.contribution(sim);
  parallel::Bytes b(mine.size() * sizeof(double));
  if (!mine.empty()) std::memcpy(b.data(), mine.data(), b.size());
  std::vector<double> all;
  for (const parallel::Bytes& part_b : comm.all_gather(b)) {
    const std::size_t n = part_b.size() / sizeof(double), at = all.size();
    all.resize(at + n);
    if (n) std::memcpy(all.data() + at, part_b.data(), part_b.size());
  }
  return all;
}

double sample_across_ranks(const Gauge& g, parallel::Comm& comm, const Simulation& sim, const parallel::Slabs& slabs) {
  switch (g.scope()) {
  case GaugeScope::maximum: return comm.max(g.sample(sim));
  case GaugeScope::gathered: return g.combine(contributions_across_ranks(g, comm, sim));
  case GaugeScope::point: break;
  }
  // The owner of the anchor's column has every neighbour of the point (its ghosts): its sample is
  // the whole domain's, and a sum with zeros from the others keeps it exact.
  const int owner = slabs.owner(sim.grid().coord(0, g.anchor_x()));
  double v[1] = {comm.rank() == owner ? g.sample(sim) : 0.0};
  comm.sum(v);
  return v[0];
}

BodyLoads body_loads_across_ranks(parallel::PartitionedSimulation& part, std::size_t body) {
  return body_loads_across_ranks(part.comm(), part.sim(), part.slabs(), body);
}

BodyLoads body_loads_across_ranks(parallel::Comm& comm, const Simulation& sim, const parallel::Slabs& slabs,
                                  std::size_t body) {
  const int me = comm.rank();
  BodyLoads L = body_loads(sim, body, [&](const double p[3]) { return slabs.owner(sim.grid().coord(0, p[0])) == me; });
  double v[11] = {L.pressure[0],      L.pressure[1],      L.pressure[2],     L.viscous[0],
                  L.viscous[1],       L.viscous[2],       double(L.wetted_particles), L.wetted_area,
                  L.surface_force[0], L.surface_force[1], L.surface_force[2]};
  comm.sum(v);
  for (int a = 0; a < 3; ++a) { L.pressure[a] = v[a]; L.viscous[a] = v[3 + a]; L.surface_force[a] = v[8 + a]; }
  L.wetted_particles = std::size_t(v[6]);
  L.wetted_area = v[7];
  L.wetted_min = comm.min(L.wetted_min);
  L.wetted_max = comm.max(L.wetted_max);
  L.wetted_length = L.wetted_max >= L.wetted_min ? L.wetted_max - L.wetted_min : 0.0;
  return L;
}

} // namespace froude
