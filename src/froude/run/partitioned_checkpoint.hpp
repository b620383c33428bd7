#pragma once
// Checkpoints of a partitioned run: every rank writes its own particles, in parallel, to
// checkpoints/checkpoint_<step>.parts/rank_<k>.h5; once all parts are on disk rank 0 writes the
// index checkpoint_<step>.h5 (the run's clock, output schedule and case, `parts` = the rank
// count, no particles). A checkpoint without its index does not exist, so a crash while the parts
// are written leaves the previous one in force. Resuming reads whole or partitioned checkpoints on
// any number of ranks (docs/running-long-jobs.md).
#include <optional>
#include <string>
#include <vector>

#include "froude/parallel/comm.hpp"
#include "froude/parallel/partitioned_simulation.hpp"
#include "froude/run/checkpoint.hpp"

namespace froude {

// Collective. Returns the index's path; throws io::OutputError on every rank when any rank failed.
std::string write_partitioned_checkpoint(const CheckpointFolder& folder, parallel::PartitionedSimulation& part,
                                         const CaseSource& source, const RunSchedule& schedule);

struct LoadedCheckpoint {
  CheckpointData data;
  // True: data.particles is this rank's share of a partitioned checkpoint's parts (the ranks
  // together hold every particle once); false: every rank holds all the particles.
  bool share = false;
};

// The newest checkpoint that reads back whole on every rank (collective); one that does not adds
// a line to `warnings` and, with rename_corrupt (a run's own folder), is renamed NAME.h5.corrupt
// by rank 0. On one rank the parts of a partitioned checkpoint are merged.
std::optional<LoadedCheckpoint> load_newest_checkpoint(const CheckpointFolder& folder, parallel::Comm& comm,
                                                       std::vector<std::string>& warnings, bool rename_corrupt = true);

} // namespace froude
