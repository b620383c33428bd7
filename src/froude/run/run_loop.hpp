#pragma once
// Run control: builds the simulation from a case (or resumes it from a checkpoint), steps it to
// the end time, samples gauges, writes snapshots and checkpoints on their own schedules, stops
// cleanly on request, on an instability or when the disk is full, and reports. A run stops at
// the first step whose time reaches the end time; output and checkpoint times never change the
// sequence of steps.
#include <cstdint>
#include <functional>
#include <string>

#include "froude/io/summary_json.hpp"
#include "froude/parallel/comm.hpp"
#include "froude/setup/case_config.hpp"
#include "froude/run/checkpoint.hpp"

namespace froude {

struct RunOptions {
  std::string output_dir = "out";
  bool write_output = true;   // false: no folder, no files (benchmarks)
  std::int64_t max_steps = -1; // stop after this many steps (benchmarks); < 0: run to end_time
  int threads = 0;            // 0: OpenMP default
  bool resume = false;        // continue from the newest valid checkpoint in output_dir/checkpoints
  double checkpoint_every = -1; // simulated seconds; < 0: the case's checkpoints.every
  CaseSource source;          // stored in checkpoints; compared on resume
  // Polled after every step; a non-zero value (the signal number) stops the run with a checkpoint.
  std::function<int()> stop_requested;
  // Called after every step with the simulated time; when set, the run draws no progress line of
  // its own on a terminal (its caller does), and still logs periodic lines to run.log.
  std::function<void(double)> on_step;
  // The ranks of a partitioned run (not owned; null or one rank: the whole domain here). Every
  // rank calls run_case with the same case and options; rank 0 writes the log, the series, the
  // summary and the snapshots' .pvtp, every rank its own snapshot pieces and checkpoint part.
  parallel::Comm* comm = nullptr;
};

// How a run ended; the CLI's exit code follows it (docs/running-long-jobs.md).
enum class RunStatus { finished, interrupted, unstable, output_failed };
const char* status_name(RunStatus s);

struct RunReport {
  RunStatus status = RunStatus::finished;
  std::string message;        // why it stopped, if not finished
  std::size_t particles = 0, fluid_particles = 0, boundary_particles = 0;
  std::int64_t steps = 0;
  double sim_time_s = 0, wall_time_s = 0, step_loop_s = 0, setup_s = 0, output_s = 0;
  double particle_steps_per_s = 0, steps_per_s = 0, interactions_per_s = 0;
  double bytes_per_particle = 0;
  double lane_use = 0;          // pairs within the support / SIMD lanes evaluated
  double neighbour_s = 0, forces_s = 0, integration_s = 0, other_s = 0;
  std::size_t excluded = 0;
  bool open_boundaries = false;
  std::uint64_t particles_in = 0;      // entered the fluid domain through inlets (buffer -> fluid)
  std::uint64_t particles_out = 0;     // left it through outlets (fluid -> buffer)
  std::uint64_t particles_removed = 0; // removed by the open boundaries (past a buffer, backflow)
  std::int64_t dt_clamped_steps = 0;
  double c0 = 0, h = 0, dt_last = 0;
  int threads = 1;
  std::string instruction_set;  // the copy of the interaction loops that ran (generic, avx2, avx512; device)
  std::string backend = "cpu";  // cpu or device
  std::string device;           // the device backend's device: the GPU's name, or openmp (empty for cpu)
  double host_copies = 0;       // the device backend: copies of its state to the host (output, halos)
  double resumed_from_s = -1; // simulated time of the checkpoint it resumed from; < 0: fresh start
  std::string last_checkpoint;
  // Partitioned runs: per rank, owned and ghost particles, compute and communication time (s),
  // bytes and messages sent; how often the cuts moved.
  int ranks = 1;
  std::vector<double> rank_owned, rank_ghosts, rank_compute_s, rank_comm_s, rank_bytes, rank_messages;
  int rebalances = 0;
  io::JsonSummary summary() const;
};

// Throws InputError for a case that cannot be built, or a resume whose checkpoint belongs to
// another case (before any output is changed).
RunReport run_case(const CaseConfig& c, const RunOptions& o);

} // namespace froude
