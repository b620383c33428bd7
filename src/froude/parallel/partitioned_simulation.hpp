#pragma once
// One rank's part of a run cut into slabs: its sub-domain's Simulation, the link to the other
// ranks, and what the run control asks of the whole (the global counters, the owned particles
// for output and checkpoints, load balance). With one rank it is a plain simulation of the whole
// domain with a link that never sends anything.
#include <memory>
#include <vector>

#include "froude/parallel/comm.hpp"
#include "froude/parallel/partition.hpp"
#include "froude/parallel/slab_link.hpp"
#include "froude/parallel/slabs.hpp"
#include "froude/solver/simulation.hpp"

namespace froude::parallel {

// When to move the cuts: after the first `first_check` steps (the initial cut balances particle
// counts, which is only a guess of the cost), then every `check_every` steps, the ranks compare
// the time they spent computing (not waiting) since the last check; above `threshold` (largest
// over mean) the cuts move so that each rank's share of the measured cost is even.
struct BalancePolicy {
  std::int64_t check_every = 200; // <= 0: never
  double threshold = 1.05;
  std::int64_t first_check = 20;
};

// Where a run continues from (a checkpoint's counters, Verlet's history, the bodies' state);
// empty: a fresh start.
struct RunState {
  SimulationClock clock;
  VerletHistory history;
  std::vector<double> body_state;
};

// One rank's load, for summary.json.
struct RankLoad {
  double owned = 0, ghosts = 0;     // particles
  double compute_s = 0, comm_s = 0; // wall time in the step loop, and its part inside communication
  double halo_bytes = 0, messages = 0;
};

// What every rank starts from: the whole run's counters on rank 0 only, so that sums over ranks
// stay the whole run's.
SimulationClock share_of(const SimulationClock& c, int rank);
// A sub-domain's clock with the whole run's counters (excluded particles, pairs, the open
// boundaries' counts), and the particles the ranks own (collective).
SimulationClock whole_clock(Comm& comm, const Simulation& sim);
std::uint64_t owned_count(Comm& comm, const Simulation& sim);
// The whole domain's cells for a case's physics (every rank uses the same).
CellGrid grid_of(const PhysicsParams& prm, const Domain& d);
// The halo columns a store's boundary model needs (collective: mDBC's ghost reach over all ranks).
int halo_of(Comm& comm, const PhysicsParams& prm, const ParticleStore& s, const CellGrid& grid);
// The column ranges no cut may split: each open boundary's zone with the fluid its buffer reads
// stays whole on one rank. Throws std::invalid_argument for a zone that does not face along x.
std::vector<std::pair<int, int>> zone_columns(const std::vector<OpenBoundarySpec>& zones, const PhysicsParams& prm,
                                              const CellGrid& grid);

class PartitionedSimulation {
public:
  // Every rank passes the whole store (a fresh case, or a checkpoint merged); each keeps its slab.
  // Slabs: balanced by particle count when null. Throws std::invalid_argument for what a
  // partitioned run cannot take (an open boundary not facing along x; fewer cell columns than
  // ranks). Either backend runs a sub-domain.
  // Open boundaries must face along x: each zone, with the fluid its buffer reads, stays whole on
  // one rank (the cuts go round it).
  PartitionedSimulation(Comm& comm, const PhysicsParams& prm, const ParticleStore& whole, const Domain& domain,
                        const BodySystemSpec* bodies = nullptr, std::vector<OpenBoundarySpec> zones = {},
                        const RunState& state = {}, const Slabs* slabs = nullptr, BalancePolicy policy = {});
  // From each rank's own particles (a checkpoint's part per rank): moved to the new slabs.
  static PartitionedSimulation from_parts(Comm& comm, const PhysicsParams& prm, const ParticleStore& mine,
                                          const Domain& domain, const BodySystemSpec* bodies,
                                          std::vector<OpenBoundarySpec> zones, const RunState& state,
                                          BalancePolicy policy = {});

  void step();
  Simulation& sim() { return *sim_; }
  const Simulation& sim() const { return *sim_; }
  Comm& comm() const { return *comm_; }
  const Slabs& slabs() const { return link_->slabs(); }
  const SlabLink& link() const { return *link_; }

  // The clock of the whole run: excluded particles and pair counts summed over ranks (collective).
  SimulationClock global_clock() const;
  std::uint64_t global_count() const; // owned particles over all ranks (collective)
  // This rank's particles without its ghosts, and their Verlet history.
  ParticleSet owned() const;
  // Moves the cuts (collective): the particles go to their new owners and each rank's simulation
  // is rebuilt from them, as a resume would; the results are unchanged.
  void repartition(const Slabs& slabs);
  int rebalances() const { return rebalances_; }
  std::vector<RankLoad> loads() const; // every rank's (collective)

private:
  PartitionedSimulation(Comm& comm, BalancePolicy policy) : comm_(&comm), policy_(policy) {}
  void build(const PhysicsParams& prm, ParticleSet part, const Domain& domain, const SimulationClock& clock,
             const std::vector<double>& body_state, const Slabs& slabs);
  void balance_if_due();
  Slabs with_halo(Slabs s) const; // at least the halo this run needs

  Comm* comm_;
  BalancePolicy policy_;
  CellGrid grid_;
  BodySystemSpec bodies_; // the case's floating bodies (none: empty)
  std::vector<OpenBoundarySpec> zones_;
  std::vector<std::pair<int, int>> keep_whole_; // column ranges of the zones, never cut
  int halo_ = 1; // halo columns the boundary model needs (halo_columns_for)
  void set_zones(std::vector<OpenBoundarySpec> zones, const PhysicsParams& prm);
  std::unique_ptr<SlabLink> link_;
  std::unique_ptr<Simulation> sim_;
  double compute_s_ = 0, window_compute_s_ = 0, comm_s_ = 0;
  std::int64_t window_steps_ = 0;
  int rebalances_ = 0;
  int rebalance_checks_ = 0;
};

} // namespace froude::parallel
