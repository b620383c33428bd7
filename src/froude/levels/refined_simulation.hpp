#pragma once
// Variable resolution: nested levels, each a Simulation of its own (its dp, smoothing length, mass
// and time step), coupled by adaptive particle refinement (Chiron et al. 2018, J. Comput. Phys.
// 354; Barcarolo et al. 2014, J. Comput. Phys. 273). The coarser level covers the finer one's box
// with passive particles, moved and given velocity and density by the first-order corrected
// interpolation (Liu and Liu 2006) of the finer level's fluid, so that its fluid around the box
// sees a whole neighbourhood; the finer level has a buffer shell round its box whose particles
// take the coarser level's values; a coarser particle coming into the shell spawns ratio^dim
// daughters of its mass, and finer particles beyond the shell are removed. Each level takes
// steps of its own CFL dt: the finer levels sub-step inside a coarser step to its end, their
// buffers interpolated in time between the coarser step's two states (DualSPHysics' VRes gives
// every level the finest dt).
#include <cstdint>
#include <optional>
#include <vector>

#include "froude/levels/level_builder.hpp"
#include "froude/solver/simulation.hpp"

namespace froude {

// What crossed a level's interface with its coarser level (per level; zeros for the coarsest).
struct LevelCounts {
  std::uint64_t spawned = 0;     // daughters created from coarser particles entering the shell
  std::uint64_t removed = 0;     // particles that left the shell outwards
  std::uint64_t dry_removed = 0; // buffer particles with no coarser fluid around them
  std::uint64_t entered = 0;     // buffer particles that became fluid
  std::uint64_t left = 0;        // fluid that became buffer
};

// The coupling's own state between two coarsest steps, per level (what a checkpoint holds beyond
// each level's Simulation, so that a resumed run goes on bit for bit): who is within the finer
// level, the buffer particles' samples (per id: 8 floats a then b, found_a | found_b << 1, the
// coarser step they were taken for), the sampling epochs, the next daughter ids, the counts
// (spawned, removed, dry_removed, entered, left), particle-steps and each level's dt limit.
struct RefinedState {
  std::vector<std::vector<std::uint8_t>> within, found;
  std::vector<std::vector<float>> samples;
  std::vector<std::vector<std::int64_t>> sample_epochs;
  std::vector<std::int64_t> epochs;
  std::vector<std::uint32_t> next_ids;
  std::vector<std::uint64_t> counts, particle_steps;
  std::vector<double> dt_limits;
};

class RefinedSimulation {
public:
  // levels: coarsest first, built by build_levels (their particles' kinds as it set them).
  RefinedSimulation(std::vector<Simulation> levels, const BuiltLevels& built);
  // Levels restored from a checkpoint (Simulation's restoring constructor) and the coupling's state.
  RefinedSimulation(std::vector<Simulation> levels, const BuiltLevels& built, const RefinedState& state);
  // (Collective on several ranks: every rank gets the whole run's.)
  RefinedState state() const;

  // One step of the coarsest level, the finer levels sub-stepping to its end, then the following
  // boxes moved with their bodies (for the next step's coupling). If a level goes
  // unstable, or a floating body comes nearer its box's faces than level_builder allows (the
  // coarser level would see it), instability() is set and no level may be stepped again.
  void step();
  const std::optional<Instability>& instability() const { return instability_; }

  double time() const { return levels_.front().time(); }
  std::size_t level_count() const { return levels_.size(); }
  const Simulation& level(std::size_t k) const { return levels_[k]; }
  const sph::LevelRegion& region(std::size_t k) const { return regions_[k - 1]; } // k >= 1, where it is now
  // Whether level k's following box was stopped short of its body by the box around it (k >= 1).
  bool box_held(std::size_t k) const { return held_[k - 1] != 0; }
  const LevelCounts& counts(std::size_t k) const { return counts_[k]; }
  // The finest level whose box holds p (0 where none does): where gauges and probes read the flow.
  std::size_t finest_level_at(const double p[3]) const;
  // Particles times steps over every level (the work a uniform run at the finest dp does with its
  // particle count times its steps).
  std::uint64_t particle_steps() const;
  std::uint64_t particle_steps(std::size_t k) const { return particle_steps_[k]; }
  // The fluid's mass: every level's particles of kind fluid (no buffer or passive particle).
  // On several ranks (levels with links: levels/partitioned_levels.hpp) the counts, particle-steps
  // and this are the whole run's, and this is collective.
  double fluid_mass() const;

private:
  struct Span; // the coarser level's step
  // A buffer particle's samples of the coarser level at the start (a) and end (b) of its step.
  struct BufferSample {
    float a[4] = {0, 0, 0, 0}, b[4] = {0, 0, 0, 0};
    bool found_a = false, found_b = false;
    std::int64_t epoch = -1; // the coarser step they were taken for
  };
  void check_levels() const;
  void check_bodies_in_box();
  void move_boxes();
  void advance(std::size_t k, double until, const Span* coarser);
  void refresh_samples(std::size_t j);
  // The coarser particles that came into a shell this coupling (this rank's), and their ids.
  struct Mothers {
    std::vector<ParticleRecord> records;
    std::vector<std::uint32_t> ids;
  };
  void couple(std::size_t k, const Span* coarser, bool spawn);
  void spawn_daughters(std::size_t k, const Mothers& mothers);
  std::vector<std::vector<double>> from_every_rank(const std::vector<double>& mine) const;
  std::vector<double> sum_over_ranks(std::vector<double> v) const;
  double sum_over_ranks(double v) const;
  double max_over_ranks(double v) const;
  void share_within(std::size_t k, const std::vector<double>& changed);
  void merge_samples(std::size_t k, RefinedState& st) const;

  std::vector<Simulation> levels_;
  std::vector<sph::LevelRegion> regions_; // regions_[k - 1]: level k's, where it is now
  std::vector<sph::LevelRegion> base_regions_; // as built (a following box moves from there)
  std::vector<LevelFollow> follows_;
  sph::LevelRegion domain_region_;             // the coarsest level's (what the first box keeps inside)
  std::vector<std::uint8_t> held_;             // per region: box_held
  std::vector<int> ratios_;
  std::vector<double> det_;
  std::vector<std::vector<std::uint8_t>> within_; // per level k but the finest, by id: within level k + 1
  std::vector<std::vector<BufferSample>> samples_; // per level but the coarsest, by id
  std::vector<std::int64_t> epoch_;               // per level: the coarser steps its samples were taken for
  std::vector<std::uint32_t> next_id_;            // per level: the id of the next daughter
  std::vector<LevelCounts> counts_;
  std::vector<std::uint64_t> particle_steps_;
  std::optional<Instability> instability_;
};

// The levels of a case with refinement boxes, built and coupled; or coupled from levels built
// already (their particles are moved out).
RefinedSimulation make_refined_simulation(const CaseConfig& c);
RefinedSimulation make_refined_simulation(BuiltLevels& built);

// A level as a checkpoint left it (moved into its Simulation).
struct LevelStart {
  ParticleStore particles;
  SimulationClock clock;
  VerletHistory history;
  std::vector<double> body_state; // the finest level's bodies' (FloatingBodies::saved_state)
};
// The levels restored (their physics, domains, zones and bodies from `built`, the case's) and
// coupled with the checkpoint's state.
RefinedSimulation make_refined_simulation(const BuiltLevels& built, std::vector<LevelStart> starts,
                                          const RefinedState& state);

} // namespace froude
