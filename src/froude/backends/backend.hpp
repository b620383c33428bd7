#pragma once
// The backend interface: the stages of a time step over the particle state a backend holds. The
// step sequence (which stage when, the time step, the clock, the instability reports) is
// Simulation's and is written once; a backend only runs stages. Two backends implement it: the
// CPU loops (backends/cpu/cpu_backend.hpp) and the device engine (backends/device/, one Thrust
// source for CUDA and for CPU threads). The features that run on the host between stages
// (the bodies' multibody step, open boundaries, mDBC, the links of a partitioned run) work between
// stages: the bodies through their load and motion stages, the rest on host_arrays(), handing
// back what they wrote with take_host.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "froude/neighbours/cell_grid.hpp"
#include "froude/particles/particle_store.hpp"
#include "froude/particles/rigid_motion.hpp"
#include "froude/sph/buffer_zone.hpp"
#include "froude/sph/mdbc_terms.hpp"

namespace froude {

// Per boundary particle: the velocity the fluid's continuity and viscous terms see (mDBC sets it
// from the ghost nodes; empty with DBC, where a wall particle's own velocity is used).
struct BoundaryVelocities {
  std::vector<float> vx, vy, vz;
};

// Verlet's previous-step velocity and density, in particle order (empty for Symplectic, which
// carries nothing from one step to the next, and before Verlet's first step).
struct VerletHistory {
  std::vector<float> vx, vy, vz, rho;
  // Throws std::invalid_argument unless it is empty or holds n particles in every array.
  void check(std::size_t n) const {
    if (vx.empty()) return;
    if (vx.size() != n || vy.size() != n || vz.size() != n || rho.size() != n)
      throw std::invalid_argument("Verlet history does not match the particle count");
  }
};

// What one pair pass found.
struct PassStats {
  float max_visc_dt = 0.f;   // max_ab |h v_ab . r_ab| / (r^2 + eta^2)   (seed eq. 10)
  std::uint64_t pairs = 0;   // neighbour interactions evaluated (within the support)
  std::uint64_t lanes = 0;   // candidates evaluated (SIMD lanes and padding; = pairs on the device)
};

// The integrator's update stages (sph/integrator_updates.hpp).
enum class UpdateStage { symplectic_predict, symplectic_correct, verlet, verlet_euler };

// The host's view of everything a backend keeps per particle, in particle order (walls first).
// On the CPU these are the arrays the stages run on; on the device a copy refreshed on request.
struct HostArrays {
  ParticleStore* store = nullptr;
  CellRanges* fluid_cells = nullptr;           // ranges offset from the walls' count
  const CellRanges* wall_cells = nullptr;      // ranges offset from 0
  std::vector<std::uint8_t>* exclude = nullptr; // per fluid particle: the guard's flag (sph::GuardFlag)
  std::vector<double>*x0 = nullptr, *y0 = nullptr, *z0 = nullptr;              // Symplectic start of step
  std::vector<float>*vx0 = nullptr, *vy0 = nullptr, *vz0 = nullptr, *rho0 = nullptr; // and Verlet's previous step
  std::vector<float>*ax = nullptr, *ay = nullptr, *az = nullptr, *drho = nullptr;     // the last pair pass
  BoundaryVelocities* wall_v = nullptr;        // mDBC's boundary velocities, in wall order
};

// What a host feature changed in the host copy (host_arrays()) for the backend to take back: a
// bit set, so that the device copies only that (nothing to do on the CPU, where the copy is the
// state).
enum HostEdit : unsigned {
  fluid_values = 1u,   // the fluid's velocities, densities and kinds (open boundaries' buffers)
  fluid_appended = 2u, // particles appended after the fluid (an inlet's new particles, a neighbour's
                       // migrants and ghosts, with the start-of-step state the link carried), and kinds
  fluid_states = 4u,   // the fluid's positions, velocities and densities (ghosts refreshed by their owners)
  wall_values = 8u,    // the walls' densities and mDBC velocities (wall ghosts refreshed by their owners)
  marks = 16u,         // every particle's ghost mark and the fluid's guard flags (a partitioned run's exchange)
};

class Backend {
public:
  virtual ~Backend() = default;
  // "cpu" or "device"; the instruction set of the pair loops ("device" on the device); the
  // device's name (the GPU's, "openmp" for the CPU build; empty on the CPU backend).
  virtual const char* name() const = 0;
  virtual const char* instruction_set() const = 0;
  virtual std::string device_name() const = 0;

  // The host arrays, current: the device backend copies its state first when a stage has run
  // since the last copy (writing the copy changes nothing there).
  virtual HostArrays host_arrays() const = 0;

  // Sorts the walls by cell (after floating bodies moved them), carrying their integrator state.
  virtual void sort_walls() = 0;
  // The guard: flags every fluid particle (and drops those in zone_remove, one byte per fluid
  // particle, null for none: a backend whose update_zones ran since uses its own flags); true when
  // a flagged particle must stop the run.
  virtual bool flag_particles(const std::uint8_t* zone_remove) = 0;
  // Every fluid particle kept at the next sort (a re-sort inside a step).
  virtual void keep_all() = 0;
  // Sorts the fluid by cell, dropping the flagged particles; carry_start also reorders the
  // Symplectic start-of-step state (Verlet's previous step always follows). Returns the particles
  // lost: dropped, less those an open boundary removed or another sub-domain took.
  virtual std::size_t sort_fluid(bool carry_start) = 0;
  // One pass of the pair terms over the current state into the force arrays. skip_column: per
  // cell column along x, 1 where the cells hold only ghosts of a partitioned run (null: none).
  virtual PassStats pair_pass(const std::uint8_t* skip_column) = 0;
  // The largest |a + g|^2 over the fluid this backend owns (not ghosts), of the last pass.
  virtual float max_force_squared() const = 0;
  // The largest fluid speed it owns.
  virtual float max_fluid_speed() const = 0;
  // Keeps the current state as the Symplectic start of step.
  virtual void save_start() = 0;
  // One update of the integrator over every particle with step dt (Verlet's first step takes the
  // current state as the previous one).
  virtual void update(UpdateStage stage, double dt) = 0;
  // Fluid that crossed a periodic face comes back through the other; fluid that crossed a mirror
  // plane comes back as its image.
  virtual void wrap_periodic() = 0;
  virtual void reflect_at_mirrors() = 0;
  // Floating bodies (the store marks their particles: ParticleStore::body). The fluid loads of the
  // last pair pass on this backend's body particles, summed per (cell, body) (ghosts are their
  // owners'); the body particles moved where the poses put them (their cells follow at
  // sort_walls); the largest body particle speed.
  virtual std::vector<BodyCellLoad> body_cell_loads(const std::vector<BodyLoadFrame>& frames) const = 0;
  virtual void move_bodies(const std::vector<RigidPose>& poses) = 0;
  virtual float max_body_speed() const = 0;
  // mDBC: every boundary particle's density and the velocity the pair terms see, from its ghost
  // node (sph::mdbc_from_ghost), with one frame per floating body (empty without); the counts of
  // what the ghosts found. False where the backend leaves it to the host's correction
  // (boundaries/mdbc.hpp, on host_arrays()): the CPU backend, whose arrays those are.
  virtual bool correct_boundaries(const std::vector<MdbcBodyFrame>& frames, MdbcCounts& counts) = 0;
  // Open boundaries' buffer particles move at the velocity their zone gives them: after a pair
  // pass, no net acceleration (the update adds gravity, so it is cancelled) and no density change.
  virtual void hold_buffers() = 0;
  // Open boundaries, where the backend runs them (false: the host does, on host_arrays(), as the
  // CPU backend leaves it): the fluid fraction (sum W V over the particles of kind fluid, images
  // included) at points (x, y, z triplets), for the zones' measured levels; every buffer particle
  // it owns set from its zone (zones[kind - 2]; sph::buffer_state), table: the profiles' pairs.
  virtual bool fluid_fractions(const std::vector<double>& points, std::vector<double>& fractions) = 0;
  virtual bool assign_buffers(const std::vector<sph::BufferZone>& zones, const std::vector<double>& table,
                              const sph::BufferConstants& constants) = 0;
  // After the particles moved (false: the host's OpenBoundaries::update_particles on
  // host_arrays()): every particle it owns stepped by sph::zone_step (kinds converted or released,
  // removals flagged for the next flag_particles), the releases' new buffer particles appended with
  // ids from next_id in their parents' (sorted cell, id) order, over every sub-domain through
  // `order` when given (collective: every sub-domain calls it once); what it did in counts.
  virtual bool update_zones(const std::vector<sph::BufferZone>& zones, double level_tolerance, std::uint64_t next_id,
                            const sph::CreationOrder& order, sph::ZoneCounts& counts) = 0;
  // Takes back what a host feature wrote into host_arrays() (HostEdit bits).
  virtual void take_host(unsigned edits) = 0;
  // The particles it owns (a partitioned run's ghosts not counted), without a host copy.
  virtual std::size_t owned_count() const = 0;
  // How often the state was copied to the host (host_arrays() after a stage ran; 0 on the CPU,
  // whose host arrays are the state).
  virtual std::uint64_t host_copies() const = 0;
  // Working memory per particle (the store, the integrator, the neighbour structure).
  virtual double bytes_per_particle() const = 0;
};

} // namespace froude
