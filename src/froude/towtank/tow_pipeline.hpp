#pragma once
// `froude tow`: from a tow file to the resistance curve. One run folder per step under the output
// folder (DIR/runs/ID, each an ordinary case with its outputs and checkpoints): the SPH hydrostatic
// test per dp, then every speed x dp; a run that finished is never redone, an interrupted one
// resumes from its checkpoint, so the same command continues a stopped sweep. Then the analysis,
// the tables, the report and the plots (docs/towing-tank.md).
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "froude/parallel/comm.hpp"

namespace froude {

struct TowOptions {
  std::string tow_file;
  std::vector<std::string> overrides;    // --set
  std::string output_dir;                // default out/<tow name>
  int threads = 0;
  std::optional<double> only_speed, only_dp;
  bool plan = false;                     // print the runs, their size, time and disk; run nothing
  bool plots = true;
  std::function<int()> stop_requested;   // a non-zero signal number stops the sweep with a checkpoint
  // Under mpirun: every run of the sweep is partitioned over these ranks (not owned; null: one).
  // Rank 0 prints, writes the tow's files and the results; every rank runs every run.
  parallel::Comm* comm = nullptr;
};

// Exit code as for `froude run`: 0 done, 3 interrupted (resumable), 4 output failed, 5 a run went
// unstable (the sweep goes on; that run is reported). Throws InputError for bad input (nothing
// written).
int run_tow(const TowOptions& o);

} // namespace froude
