#pragma once
// A simulation: the particle store, the neighbour structure and the integrator state, advanced
// one time step at a time. No global state: two simulations can live side by side.
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "froude/backends/backend.hpp"
#include "froude/sph/mdbc_terms.hpp"
#include "froude/boundaries/open_boundary.hpp"
#include "froude/neighbours/cell_grid.hpp"
#include "froude/neighbours/domain.hpp"
#include "froude/particles/particle_store.hpp"
#include "froude/solver/floating_bodies.hpp"
#include "froude/solver/subdomain_link.hpp"
#include "froude/sph/physics_params.hpp"

namespace froude {
class MdbcBoundaries;

// Wall-clock seconds spent in each phase of the step loop.
struct PhaseTimes {
  double neighbour_search = 0;
  double forces = 0;
  double integration = 0;
};

// The counters a checkpoint carries besides the particles (everything else is rebuilt).
struct SimulationClock {
  double time = 0;
  double dt = 0;                 // last step's dt
  std::int64_t steps = 0;
  std::int64_t dt_clamped = 0;
  std::uint64_t excluded = 0;
  std::uint64_t interactions = 0;
  OpenBoundaryCounters open_boundaries; // ids and in/out counts of the open boundaries
};

// What stopped a run that went unstable: the first offending particle (lowest index) or, for a
// time step below dtmin, the particle with the largest acceleration.
struct Instability {
  // `what` on the sub-domains of a partitioned run that did not find it themselves.
  static constexpr const char* elsewhere = "instability in another sub-domain";
  std::string what;              // "non-finite value", "density outside limits", "time step below dtmin"
  std::string detail;            // the value(s) involved
  std::int64_t step = 0;         // the step that produced it (1-based)
  double time = 0;               // simulated time the step reached (its start, if it was not taken)
  std::uint32_t id = 0;
  double position[3] = {0, 0, 0}; // where the particle is (or started the step, if not finite)
};

// The step sequence over one backend (backends/backend.hpp): the CPU loops or the device engine,
// as PhysicsParams::backend says. The features between the stages (floating bodies, open
// boundaries, mDBC, a partitioned run's link) work on the backend's host arrays.
class Simulation {
public:
  // zones: the open boundaries (their counters are taken from `clock` when resuming); bodies:
  // the floating bodies, whose particles the store marks (ParticleStore::body).
  Simulation(const PhysicsParams& prm, ParticleStore store, const Domain& domain,
             std::vector<OpenBoundarySpec> zones = {}, const BodySystemSpec* bodies = nullptr);
  // Continues from a checkpoint: the store in the order it was saved (body particles with their
  // body coordinates), its counters and the bodies' state (FloatingBodies::saved_state).
  // With a link (not owned; it must outlive the simulation) the simulation is one sub-domain of a
  // partitioned run: the store holds the particles it owns and its ghosts (ParticleStore::ghost;
  // std::invalid_argument where it does not mark them); floating bodies, open boundaries, either
  // backend and a refinement level's coupling (edit_fluid refreshes the ghosts) all work there.
  Simulation(const PhysicsParams& prm, ParticleStore store, const Domain& domain, const SimulationClock& clock,
             VerletHistory history, std::vector<OpenBoundarySpec> zones = {}, const BodySystemSpec* bodies = nullptr,
             const std::vector<double>& body_state = {}, SubdomainLink* link = nullptr);
  ~Simulation();
  Simulation(Simulation&&) noexcept;
  Simulation& operator=(Simulation&&) noexcept;

  // One time step. If the step goes unstable (see PhysicsParams guards), instability() is set
  // and the simulation must not be stepped again.
  void step();
  // One step that ends no later than `until` (s): where the own dt would pass it, the remaining
  // time is split into equal steps no longer than dt, so that the last one lands on it (a
  // refinement level's sub-steps inside its coarser level's step).
  void step_until(double until);
  const std::optional<Instability>& instability() const { return instability_; }
  // Between steps, something outside the step sequence (a refinement level's coupling) edits the
  // fluid range on the host: kinds and values changed, particles appended after the fluid,
  // remove[i - boundary_count()] set for those to drop (remove grows with the appended ones).
  // The edit returns whether it appended or removed any (then the fluid is sorted again at once).
  // A particle it makes of kind level_leaving is held and dropped at the next step's sort.
  using FluidEdit = std::function<bool(ParticleStore&, std::vector<std::uint8_t>& remove)>;
  void edit_fluid(const FluidEdit& edit);
  SimulationClock clock() const;
  VerletHistory verlet_history() const; // empty for Symplectic

  double time() const { return time_; }
  std::int64_t steps() const { return steps_; }
  double last_dt() const { return dt_; }
  // The dt the last step's stability criteria gave (before a limit or step_until's split).
  double own_dt() const { return own_dt_; }
  // An upper bound on every following step's dt (infinite: none); a coarser refinement level takes
  // its finer level's dt times the ratio, so that the finer one sub-steps the ratio and no more.
  void set_dt_limit(double limit) { dt_limit_ = limit; }
  double dt_limit() const { return dt_limit_; }
  std::size_t excluded() const { return excluded_; }
  std::int64_t dt_clamped_steps() const { return dt_clamped_; }
  std::uint64_t interactions() const { return interactions_; }
  // Share of the SIMD lanes the interaction loops evaluated that held a pair within the support
  // (since this object was made): the rest is the cell blocks' corners and padding.
  double lane_use() const { return lanes_here_ > 0 ? double(pairs_here_) / double(lanes_here_) : 0.0; }
  const PhaseTimes& phase_times() const { return phase_; }
  const char* instruction_set() const { return backend_->instruction_set(); }
  // "cpu" or "device", and the device's name ("openmp" for the device backend's CPU build).
  const char* backend_name() const { return backend_->name(); }
  std::string device_name() const { return backend_->device_name(); }
  std::uint64_t host_copies() const { return backend_->host_copies(); }
  std::size_t owned_count() const { return backend_->owned_count(); } // no host copy
  // The backend the steps run on (tests and benchmarks reach the CPU backend's own pair pass
  // through it).
  Backend& backend() { return *backend_; }
  const Backend& backend() const { return *backend_; }

  const PhysicsParams& params() const { return prm_; }
  const Domain& domain() const { return domain_; }
  // With the device backend these copy the device's state to the host first (only when a step
  // has run since the last copy): output, gauges and checkpoints read the host copy.
  const ParticleStore& particles() const { return *host().store; }
  const CellGrid& grid() const { return grid_; }
  const CellRanges& fluid_cells() const { return *host().fluid_cells; }
  const CellRanges& wall_cells() const { return *host().wall_cells; }
  const OpenBoundaries& open_boundaries() const { return zones_; }
  // One sub-domain's link to the others (null: the whole domain).
  SubdomainLink* link() const { return link_; }
  const FloatingBodies* bodies() const { return bodies_.get(); }
  // mDBC: the ghost nodes of the last force pass (corrected, Shepard, dry), and the boundary
  // velocities the pair terms saw (empty with DBC).
  const MdbcCounts& mdbc_counts() const { return mdbc_counts_; }
  const BoundaryVelocities& boundary_velocities() const { return *host().wall_v; }
  // Pressure of every particle from its density (computed on demand, for output and gauges).
  std::vector<float> pressures() const;
  // Working memory per particle of the whole solver (store, integrator, neighbour structure).
  double bytes_per_particle() const;

private:
  HostArrays host() const { return backend_->host_arrays(); }
  void correct_boundaries();
  void compute_forces();
  double compute_dt() const;
  bool accept_dt(double& dt);
  void take_step();
  void symplectic_step();
  void verlet_step();
  void resort_inside_step();
  void after_step();
  void sort_fluid(bool carry_start);
  void update_open_boundaries();
  void assign_buffers();
  void flag_excluded();
  void report_first_flagged();
  void report_dt_below_min(double dt);
  double max_over_all(double v) const { return link_ ? link_->max_over_all(v) : v; }
  void agree_on_instability();
  void hand_over(bool carry_start);
  void refresh_ghosts();

  PhysicsParams prm_;
  Domain domain_;
  CellGrid grid_;
  double skin_ = 0;          // cell side minus kernel support
  std::unique_ptr<Backend> backend_;
  OpenBoundaries zones_;
  std::unique_ptr<FloatingBodies> bodies_;
  std::vector<std::uint8_t> zone_remove_; // per fluid particle: removed by an open boundary
  std::unique_ptr<MdbcBoundaries> mdbc_;  // mDBC's buffers (null with DBC)
  MdbcCounts mdbc_counts_;
  PassStats stats_;                       // of the last pair pass

  double time_ = 0;
  double dt_ = 0;
  std::int64_t steps_ = 0;
  std::int64_t dt_clamped_ = 0;
  std::size_t excluded_ = 0;
  std::uint64_t interactions_ = 0;
  std::uint64_t pairs_here_ = 0, lanes_here_ = 0; // not checkpointed: lane_use() of this run
  PhaseTimes phase_;
  std::optional<Instability> instability_;
  SubdomainLink* link_ = nullptr; // one sub-domain of a partitioned run (null: the whole domain)
  double until_ = INFINITY;       // step_until's end (infinite: a free step)
  double own_dt_ = 0;
  double dt_limit_ = INFINITY;
  bool edited_ = false;           // edit_fluid ran: the fluid range may hold buffer particles
};

} // namespace froude
