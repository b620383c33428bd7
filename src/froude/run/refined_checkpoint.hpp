#pragma once
// A refined run's checkpoints (docs/running-long-jobs.md): one HDF5 file per checkpoint,
// DIR/checkpoints/checkpoint_<coarsest step>.h5, of format "froude-refined-checkpoint": the case,
// every level's simulation state under levelK/ (as a run's checkpoint holds its one), the
// coupling's state (levels/refined_simulation.hpp: RefinedState) and the output schedule with each
// snapshot's level. Written atomically, checked by a checksum when read.
#include <optional>
#include <string>
#include <vector>

#include "froude/levels/refined_simulation.hpp"
#include "froude/run/checkpoint.hpp"

namespace froude {

struct RefinedCheckpoint {
  CheckpointData run;                // the path, version, case source and output schedule (no particles)
  std::vector<CheckpointData> levels; // each level's clock, particles, Verlet history and bodies
  RefinedState state;
  double fluid_mass_start = 0; // kg: the run's fluid at t = 0 (summary.json's fluid_mass_start_kg)
};

// A level as a checkpoint writes it: its particles where they are (no copy), its clock with the
// whole run's counters, Verlet's history and the bodies' state.
struct LevelState {
  const ParticleStore* particles = nullptr;
  SimulationClock clock;
  VerletHistory history;
  std::vector<double> body_state;
};
// A whole-domain run's levels as they are.
std::vector<LevelState> level_states(const RefinedSimulation& r);
// A partitioned run's levels gathered (PartitionedLevels::whole_levels).
std::vector<LevelState> level_states(const std::vector<LevelStart>& whole);

// The checkpoint of coarsest step `step`. Throws io::OutputError.
std::string write_refined_checkpoint(const CheckpointFolder& folder, const CaseSource& source,
                                     const std::vector<LevelState>& levels, const RefinedState& state,
                                     std::int64_t step, const RunSchedule& schedule, double fluid_mass_start);
// Throws io::ArchiveError for anything that does not check out.
RefinedCheckpoint read_refined_checkpoint(const std::string& path);
// The newest checkpoint in the folder that reads back; one that does not adds a line to
// `warnings` and is renamed NAME.h5.corrupt.
std::optional<RefinedCheckpoint> load_newest_refined_checkpoint(const CheckpointFolder& folder,
                                                                std::vector<std::string>& warnings);

} // namespace froude
