#include "froude/parallel/partitioned_simulation.hpp"

#include <chrono>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace froude::parallel {
namespace {

using Clock = std::chrono::steady_clock;

} // namespace

SimulationClock share_of(const SimulationClock& c, int rank) {
  SimulationClock s = c;
  if (rank != 0) {
    s.excluded = 0;
    s.interactions = 0;
    s.open_boundaries.particles_in = s.open_boundaries.particles_out = s.open_boundaries.removed = 0;
  }
  return s;
}

CellGrid grid_of(const PhysicsParams& prm, const Domain& d) {
  return CellGrid::make(prm.dim, d.lo, d.hi, prm.min_cell_side(), d.periodic, d.mirror_lo, d.mirror_hi);
}

// mDBC's ghost nodes lie up to twice the largest interface distance from their particles.
int halo_of(Comm& comm, const PhysicsParams& prm, const ParticleStore& s, const CellGrid& grid) {
  double reach = 0;
  for (std::size_t i = 0; i < s.wall_dist.size(); ++i) reach = std::max(reach, 2.0 * std::fabs(double(s.wall_dist[i])));
  return halo_columns_for(prm.boundary == BoundaryModel::mdbc, comm.max(reach), prm.support(), grid.cell[0]);
}

// Each zone's columns from three supports behind its threshold to three supports (plus its
// velocity smoothing) inside: its buffer (at most a support or `layers` dp deep), the ghost nodes
// mirrored into the fluid and the fluid around them, and the line its level is measured on.
std::vector<std::pair<int, int>> zone_columns(const std::vector<OpenBoundarySpec>& zones, const PhysicsParams& prm,
                                              const CellGrid& grid) {
  std::vector<std::pair<int, int>> out;
  for (const OpenBoundarySpec& z : zones) {
    if (std::fabs(std::fabs(z.normal[0]) - 1.0) > 1e-9)
      throw std::invalid_argument("open boundary '" + z.name + "' does not face along x: on several ranks every "
                                  "zone must (the slabs are cut along x)");
    const double depth = std::max(3.0 * prm.support(), (z.layers + 1) * prm.dp);
    const double reach = depth + 3.0 * prm.support() + z.smoothing;
    const double behind = z.point[0] - depth * z.normal[0], inside = z.point[0] + reach * z.normal[0];
    out.emplace_back(grid.coord(0, std::min(behind, inside)), grid.coord(0, std::max(behind, inside)));
  }
  return out;
}

PartitionedSimulation::PartitionedSimulation(Comm& comm, const PhysicsParams& prm, const ParticleStore& whole,
                                             const Domain& domain, const BodySystemSpec* bodies,
                                             std::vector<OpenBoundarySpec> zones, const RunState& state,
                                             const Slabs* slabs, BalancePolicy policy)
    : comm_(&comm), policy_(policy) {
  grid_ = grid_of(prm, domain);
  if (bodies) bodies_ = *bodies;
  set_zones(std::move(zones), prm);
  halo_ = halo_of(comm, prm, whole, grid_);
  const Slabs s = with_halo(
      slabs ? *slabs : balance_slabs(column_loads(whole, grid_), comm.size(), grid_.periodic[0], keep_whole_));
  SimulationClock c = state.clock;
  if (c.steps == 0 && c.open_boundaries.next_id == 0) c.open_boundaries.next_id = whole.size();
  build(prm, cut_store(whole, state.history, s, grid_, comm.rank()), domain, c, state.body_state, s);
}

PartitionedSimulation PartitionedSimulation::from_parts(Comm& comm, const PhysicsParams& prm,
                                                        const ParticleStore& mine, const Domain& domain,
                                                        const BodySystemSpec* bodies,
                                                        std::vector<OpenBoundarySpec> zones, const RunState& state,
                                                        BalancePolicy policy) {
  PartitionedSimulation p(comm, policy);
  p.grid_ = grid_of(prm, domain);
  if (bodies) p.bodies_ = *bodies;
  p.set_zones(std::move(zones), prm);
  p.halo_ = halo_of(comm, prm, mine, p.grid_);
  std::vector<double> load = column_loads(mine, p.grid_);
  comm.sum(load);
  const Slabs s = p.with_halo(balance_slabs(load, comm.size(), p.grid_.periodic[0], p.keep_whole_));
  p.build(prm, distribute(comm, mine, state.history, s, p.grid_), domain, state.clock, state.body_state, s);
  return p;
}

void PartitionedSimulation::build(const PhysicsParams& prm, ParticleSet part, const Domain& domain,
                                  const SimulationClock& clock, const std::vector<double>& body_state,
                                  const Slabs& slabs) {
  sim_.reset(); // the old simulation refers to the old link
  link_ = std::make_unique<SlabLink>(*comm_, slabs, grid_);
  sim_ = std::make_unique<Simulation>(prm, std::move(part.store), domain, share_of(clock, comm_->rank()),
                                      std::move(part.history), zones_, bodies_.bodies.empty() ? nullptr : &bodies_,
                                      body_state, link_.get());
}

void PartitionedSimulation::set_zones(std::vector<OpenBoundarySpec> zones, const PhysicsParams& prm) {
  zones_ = std::move(zones);
  keep_whole_ = zone_columns(zones_, prm, grid_);
}

void PartitionedSimulation::step() {
  // Before the step, not after: what is read between steps (a body's last load, the joints'
  // reactions) then comes from a simulation that has run its force passes.
  balance_if_due();
  const double c0 = comm_->stats().seconds;
  const auto t0 = Clock::now();
  sim_->step();
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  const double waited = comm_->stats().seconds - c0;
  comm_s_ += waited;
  compute_s_ += wall - waited;
  window_compute_s_ += wall - waited;
  ++window_steps_;
}

void PartitionedSimulation::balance_if_due() {
  const std::int64_t due = rebalance_checks_ == 0 ? std::max<std::int64_t>(1, policy_.first_check) : policy_.check_every;
  if (comm_->size() == 1 || policy_.check_every <= 0 || window_steps_ < due) return;
  ++rebalance_checks_;
  std::vector<double> cost(std::size_t(comm_->size()), 0.0);
  cost[std::size_t(comm_->rank())] = window_compute_s_;
  comm_->sum(cost);
  window_compute_s_ = 0;
  window_steps_ = 0;
  if (imbalance(cost) <= policy_.threshold) return;
  // Each rank's measured cost per unit of load, spread over its columns: the new cuts even out
  // the cost as measured, not the particle count.
  const ParticleStore& s = sim_->particles();
  std::vector<double> load = column_loads(s, grid_);
  double mine = 0;
  for (double v : load) mine += v;
  const double per_unit = mine > 0 ? cost[std::size_t(comm_->rank())] / mine : 0.0;
  for (double& v : load) v *= per_unit;
  comm_->sum(load);
  repartition(balance_slabs(load, comm_->size(), grid_.periodic[0], keep_whole_));
}

Slabs PartitionedSimulation::with_halo(Slabs s) const {
  s.halo = std::max(s.halo, halo_);
  return s;
}

void PartitionedSimulation::repartition(const Slabs& given) {
  const Slabs slabs = with_halo(given);
  const SimulationClock clock = global_clock();
  const ParticleSet mine = owned();
  const PhysicsParams prm = sim_->params();
  const Domain domain = sim_->domain();
  const std::vector<double> body_state = sim_->bodies() ? sim_->bodies()->saved_state() : std::vector<double>{};
  build(prm, distribute(*comm_, mine.store, mine.history, slabs, grid_), domain, clock, body_state, slabs);
  ++rebalances_;
}

SimulationClock whole_clock(Comm& comm, const Simulation& sim) {
  SimulationClock c = sim.clock();
  OpenBoundaryCounters& ob = c.open_boundaries;
  double v[5] = {double(c.excluded), double(c.interactions), double(ob.particles_in), double(ob.particles_out),
                 double(ob.removed)};
  comm.sum(v);
  c.excluded = std::uint64_t(v[0]);
  c.interactions = std::uint64_t(v[1]);
  ob.particles_in = std::uint64_t(v[2]);
  ob.particles_out = std::uint64_t(v[3]);
  ob.removed = std::uint64_t(v[4]);
  if (sim.open_boundaries().empty()) ob.next_id = owned_count(comm, sim); // else the zones' counter, the same everywhere
  return c;
}

std::uint64_t owned_count(Comm& comm, const Simulation& sim) {
  const ParticleStore& s = sim.particles();
  std::uint64_t n = 0;
  for (std::size_t i = 0; i < s.size(); ++i) n += s.is_ghost(i) ? 0 : 1;
  return comm.sum(n);
}

SimulationClock PartitionedSimulation::global_clock() const { return whole_clock(*comm_, *sim_); }

std::uint64_t PartitionedSimulation::global_count() const { return owned_count(*comm_, *sim_); }

ParticleSet PartitionedSimulation::owned() const { return owned_part(sim_->particles(), sim_->verlet_history()); }

std::vector<RankLoad> PartitionedSimulation::loads() const {
  const ParticleStore& s = sim_->particles();
  const std::size_t P = std::size_t(comm_->size()), me = std::size_t(comm_->rank());
  constexpr std::size_t k = 6;
  std::vector<double> v(P * k, 0.0);
  double ghosts = 0;
  for (std::size_t i = 0; i < s.size(); ++i) ghosts += s.is_ghost(i) ? 1 : 0;
  v[me * k + 0] = double(s.size()) - ghosts;
  v[me * k + 1] = ghosts;
  v[me * k + 2] = compute_s_;
  v[me * k + 3] = comm_s_;
  v[me * k + 4] = double(comm_->stats().bytes);
  v[me * k + 5] = double(comm_->stats().messages);
  comm_->sum(v);
  std::vector<RankLoad> out(P);
  for (std::size_t r = 0; r < P; ++r)
    out[r] = {v[r * k], v[r * k + 1], v[r * k + 2], v[r * k + 3], v[r * k + 4], v[r * k + 5]};
  return out;
}

} // namespace froude::parallel
