#pragma once
// A refined run cut into slabs, one per rank: every level is cut at the same planes across x (to
// the nearest of its own cell boundaries), each level's Simulation is a sub-domain with a link of
// its own, and RefinedSimulation couples the levels on each rank as in a whole-domain run (its
// collectives go through the levels' links). Each level's halo holds, besides what its own pair
// terms need, every particle that a finer level's buffer particles (ghosts included) or its own
// passive particles read across a cut, so the run is the whole-domain run to the last bit.
#include <memory>
#include <vector>

#include "froude/levels/refined_simulation.hpp"
#include "froude/parallel/comm.hpp"
#include "froude/parallel/partition.hpp"
#include "froude/parallel/slab_link.hpp"

namespace froude {

class PartitionedLevels {
public:
  // Every rank passes the levels build_levels made (the whole domain's, moved out); each keeps
  // its slabs of them, cut where the levels' particles, weighted by their steps per coarsest step,
  // balance. Throws std::invalid_argument for what a partitioned run cannot take (an open
  // boundary not facing along x; fewer cell columns than ranks).
  PartitionedLevels(parallel::Comm& comm, BuiltLevels& built);
  // The levels a checkpoint holds (each the whole level, on every rank; the counters of their
  // clocks the whole run's) and the coupling's state (RefinedSimulation::state, the whole run's),
  // cut for this rank count whatever the run that wrote them ran on.
  PartitionedLevels(parallel::Comm& comm, const BuiltLevels& built, std::vector<LevelStart> starts,
                    const RefinedState& state);
  PartitionedLevels(const PartitionedLevels&) = delete;
  PartitionedLevels& operator=(const PartitionedLevels&) = delete;

  RefinedSimulation& sim() { return *sim_; }
  const RefinedSimulation& sim() const { return *sim_; }
  const parallel::Slabs& slabs(std::size_t k) const { return links_[k]->slabs(); }
  // Level k's particles this rank owns (no ghosts), and their Verlet history.
  parallel::ParticleSet owned(std::size_t k) const;
  // Every level whole, on every rank, as a checkpoint holds it: the particles of all ranks (walls
  // first, each range in id order), the clock with the whole run's counters, the bodies' state
  // (collective; with state(), what the restoring constructor takes).
  std::vector<LevelStart> whole_levels() const;

private:
  std::vector<std::unique_ptr<parallel::SlabLink>> links_; // per level; the simulations point at them
  std::unique_ptr<RefinedSimulation> sim_;
};

// Each level's slabs: the coarsest level's cuts (from its column loads) carried to every level's
// own columns, and halos wide enough for the coupling (levels/partitioned_levels.cpp says why).
// halos: each level's own need (halo_columns_for).
std::vector<parallel::Slabs> level_slabs(const parallel::Slabs& coarsest, const std::vector<CellGrid>& grids,
                                         const std::vector<double>& supports, std::vector<int> halos);

} // namespace froude
