#include "froude/parallel/partition.hpp"

#include <algorithm>

namespace froude::parallel {

std::vector<double> column_loads(const ParticleStore& s, const CellGrid& grid, double wall_weight) {
  std::vector<double> load(std::size_t(grid.n[0]), 0.0);
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.is_ghost(i)) continue;
    load[std::size_t(grid.coord(0, s.x[i]))] += i < s.boundary_count() ? wall_weight : 1.0;
  }
  return load;
}

ParticleSet cut_store(const ParticleStore& whole, const VerletHistory& history, const Slabs& slabs,
                      const CellGrid& grid, int rank) {
  StoreAssembler a(!whole.wall_nx.empty(), history.vx.size() == whole.size(), whole.has_bodies());
  const auto table = slabs.ghost_table();
  Bytes b;
  for (std::size_t i = 0; i < whole.size(); ++i) {
    const int col = grid.coord(0, whole.x[i]);
    const bool mine = slabs.owner(col) == rank;
    const auto& g = table[std::size_t(col)];
    const bool on_body = i < whole.boundary_count() && whole.has_bodies() && whole.body[i] != 0;
    const bool ghost = !mine && (on_body || std::find(g.begin(), g.end(), rank) != g.end());
    if (mine || ghost) StoreAssembler::put(b, whole, history, i, ghost);
  }
  a.take(b);
  return a.assemble();
}

ParticleSet distribute(Comm& comm, const ParticleStore& mine, const VerletHistory& history, const Slabs& slabs,
                       const CellGrid& grid) {
  const auto table = slabs.ghost_table();
  std::vector<Bytes> out(std::size_t(comm.size()));
  for (std::size_t i = 0; i < mine.size(); ++i) {
    if (mine.is_ghost(i)) continue;
    const int col = grid.coord(0, mine.x[i]), dest = slabs.owner(col);
    StoreAssembler::put(out[std::size_t(dest)], mine, history, i, false);
    const bool on_body = i < mine.boundary_count() && mine.has_bodies() && mine.body[i] != 0;
    if (on_body) { // on every rank
      for (int r = 0; r < comm.size(); ++r)
        if (r != dest) StoreAssembler::put(out[std::size_t(r)], mine, history, i, true);
      continue;
    }
    for (int r : table[std::size_t(col)]) StoreAssembler::put(out[std::size_t(r)], mine, history, i, true);
  }
  const std::vector<Bytes> in = comm.exchange(out);
  // Every rank must agree on whether the history travels (it does once Verlet has stepped; a rank
  // without particles has none to say so).
  const bool hist = comm.max(history.vx.empty() ? 0.0 : 1.0) > 0;
  const bool surfaces = comm.max(mine.wall_nx.empty() ? 0.0 : 1.0) > 0; // a rank may hold no walls
  const bool bodies = comm.max(mine.has_bodies() ? 1.0 : 0.0) > 0;
  StoreAssembler a(surfaces, hist, bodies);
  for (const Bytes& b : in) a.take(b);
  return a.assemble();
}

ParticleSet owned_part(const ParticleStore& s, const VerletHistory& history) {
  StoreAssembler a(!s.wall_nx.empty(), history.vx.size() == s.size(), s.has_bodies());
  Bytes b;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (!s.is_ghost(i)) StoreAssembler::put(b, s, history, i, false);
  a.take(b);
  ParticleSet out = a.assemble();
  out.store.ghost.clear();
  return out;
}

ParticleSet gather_all(Comm& comm, const ParticleStore& s, const VerletHistory& history) {
  Bytes b;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (!s.is_ghost(i)) StoreAssembler::put(b, s, history, i, false);
  StoreAssembler a(!s.wall_nx.empty(), history.vx.size() == s.size(), s.has_bodies());
  for (const Bytes& part : comm.all_gather(b)) a.take(part);
  ParticleSet out = a.assemble();
  out.store.ghost.clear();
  return out;
}

} // namespace froude::parallel
