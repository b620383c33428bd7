#include "froude/levels/partitioned_levels.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "froude/parallel/partitioned_simulation.hpp"

namespace froude {

using parallel::Slabs;

// The halos, in each level's columns (D_k = halo_k * cell_k, e the largest gap between a level's
// cut and its coarser level's, at most one finer cell):
// - a finer level k (k >= 1) holds its own fluid past the cut by its kernel support and e, which
//   its coarser level's passive particles on this rank read: D_k >= support_k + cell_k;
// - a coarser level k holds its fluid past the cut by the finer level's halo, its own support and
//   e, which the finer level's buffer particles read, its ghosts among them (sampled here too, so
//   that a buffer particle crossing the cut brings its samples' history with it):
//   D_k >= D_{k+1} + support_k + cell_{k+1}.
std::vector<Slabs> level_slabs(const Slabs& coarsest, const std::vector<CellGrid>& grids,
                               const std::vector<double>& supports, std::vector<int> halos) {
  const std::size_t L = grids.size();
  const int P = coarsest.ranks();
  for (std::size_t k = 1; k < L; ++k)
    halos[k] = std::max(halos[k], int(std::ceil((supports[k] + grids[k].cell[0]) * grids[k].inv_cell[0] - 1e-9)));
  for (std::size_t k = L - 1; k-- > 0;) {
    const double need = halos[k + 1] * grids[k + 1].cell[0] + supports[k] + grids[k + 1].cell[0];
    halos[k] = std::max(halos[k], int(std::ceil(need * grids[k].inv_cell[0] - 1e-9)));
  }
  std::vector<Slabs> out(L);
  const CellGrid& g0 = grids[0];
  for (std::size_t k = 0; k < L; ++k) {
    const CellGrid& g = grids[k];
    Slabs& s = out[k];
    s.periodic = coarsest.periodic;
    s.halo = std::max(coarsest.halo, halos[k]);
    s.cut.assign(std::size_t(P) + 1, 0);
    s.cut[std::size_t(P)] = g.n[0];
    if (g.n[0] < P) throw std::invalid_argument("a refinement level has fewer cell columns than ranks");
    for (int r = 1; r < P; ++r) {
      const double x = g0.origin[0] + coarsest.cut[std::size_t(r)] * g0.cell[0];
      const int c = int(std::lround((x - g.origin[0]) * g.inv_cell[0]));
      // Every slab at least one column, in order.
      s.cut[std::size_t(r)] = std::clamp(c, s.cut[std::size_t(r) - 1] + 1, g.n[0] - (P - r));
    }
  }
  return out;
}

namespace {

// Every level's sub-domain of this rank, cut from the whole levels (a fresh case's or a
// checkpoint's), linked through `links`.
std::vector<Simulation> cut_levels(parallel::Comm& comm, const BuiltLevels& built, std::vector<LevelStart>& starts,
                                   std::vector<std::unique_ptr<parallel::SlabLink>>& links) {
  const std::size_t L = built.levels.size();
  if (starts.size() != L) throw std::invalid_argument("a checkpoint of another number of levels");
  std::vector<CellGrid> grids;
  std::vector<double> supports;
  std::vector<int> halos;
  for (std::size_t k = 0; k < L; ++k) {
    const BuiltCase& b = built.levels[k];
    grids.push_back(parallel::grid_of(b.physics, b.domain));
    supports.push_back(b.physics.support());
    halos.push_back(parallel::halo_of(comm, b.physics, starts[k].particles, grids.back()));
  }
  // The cost along x on the coarsest level's columns: each level's particles times its steps per
  // coarsest step (the ratios' product).
  const CellGrid& g0 = grids[0];
  std::vector<double> load(std::size_t(g0.n[0]), 0.0);
  double steps = 1;
  for (std::size_t k = 0; k < L; ++k) {
    if (k > 0) steps *= built.ratios[k - 1];
    const std::vector<double> l = parallel::column_loads(starts[k].particles, g0);
    for (std::size_t c = 0; c < load.size(); ++c) load[c] += steps * l[c];
  }
  const BuiltCase& coarse = built.levels[0];
  const Slabs cuts = parallel::balance_slabs(load, comm.size(), g0.periodic[0],
                                             parallel::zone_columns(coarse.open_boundaries, coarse.physics, g0));
  const std::vector<Slabs> slabs = level_slabs(cuts, grids, supports, halos);
  std::vector<Simulation> levels;
  for (std::size_t k = 0; k < L; ++k) {
    const BuiltCase& b = built.levels[k];
    LevelStart& start = starts[k];
    links.push_back(std::make_unique<parallel::SlabLink>(comm, slabs[k], grids[k]));
    parallel::ParticleSet part = parallel::cut_store(start.particles, start.history, slabs[k], grids[k], comm.rank());
    start.particles = ParticleStore{};
    levels.emplace_back(b.physics, std::move(part.store), b.domain, parallel::share_of(start.clock, comm.rank()),
                        std::move(part.history), b.open_boundaries, b.bodies.bodies.empty() ? nullptr : &b.bodies,
                        start.body_state, links.back().get());
  }
  return levels;
}

} // namespace

PartitionedLevels::PartitionedLevels(parallel::Comm& comm, BuiltLevels& built) {
  std::vector<LevelStart> starts;
  for (BuiltCase& b : built.levels) {
    SimulationClock clock;
    clock.open_boundaries.next_id = b.particles.size(); // the whole level's, as a whole-domain run numbers
    starts.push_back({std::move(b.particles), clock, {}, {}});
  }
  sim_ = std::make_unique<RefinedSimulation>(cut_levels(comm, built, starts, links_), built);
}

PartitionedLevels::PartitionedLevels(parallel::Comm& comm, const BuiltLevels& built, std::vector<LevelStart> starts,
                                     const RefinedState& state) {
  sim_ = std::make_unique<RefinedSimulation>(cut_levels(comm, built, starts, links_), built, state);
}

parallel::ParticleSet PartitionedLevels::owned(std::size_t k) const {
  const Simulation& s = sim_->level(k);
  return parallel::owned_part(s.particles(), s.verlet_history());
}

std::vector<LevelStart> PartitionedLevels::whole_levels() const {
  std::vector<LevelStart> out;
  for (std::size_t k = 0; k < sim_->level_count(); ++k) {
    const Simulation& s = sim_->level(k);
    parallel::Comm& comm = links_[k]->comm();
    parallel::ParticleSet all = parallel::gather_all(comm, s.particles(), s.verlet_history());
    out.push_back({std::move(all.store), parallel::whole_clock(comm, s), std::move(all.history),
                   s.bodies() ? s.bodies()->saved_state() : std::vector<double>{}});
  }
  return out;
}

} // namespace froude
