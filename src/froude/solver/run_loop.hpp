#pragma once
// Run control: builds the simulation from a case, steps it to the end time, samples gauges and
// writes snapshots on their own schedules, and reports. A run stops at the first step whose time
// reaches the end time; output times never change the sequence of steps.
#include <cstdint>
#include <string>

#include "froude/io/summary_json.hpp"
#include "froude/setup/case_config.hpp"

namespace froude {

struct RunOptions {
  std::string output_dir = "out";
  bool write_output = true;   // false: no folder, no files (benchmarks)
  std::int64_t max_steps = -1; // stop after this many steps (benchmarks); < 0: run to end_time
  int threads = 0;            // 0: OpenMP default
};

struct RunReport {
  std::string status;         // "finished"
  std::size_t particles = 0, fluid_particles = 0, boundary_particles = 0;
  std::int64_t steps = 0;
  double sim_time_s = 0, wall_time_s = 0, step_loop_s = 0, setup_s = 0, output_s = 0;
  double particle_steps_per_s = 0, steps_per_s = 0, interactions_per_s = 0;
  double bytes_per_particle = 0;
  double neighbour_s = 0, forces_s = 0, integration_s = 0, other_s = 0;
  std::size_t excluded = 0;
  std::int64_t dt_clamped_steps = 0;
  double c0 = 0, h = 0, dt_last = 0;
  int threads = 1;
  io::JsonSummary summary() const;
};

// Throws InputError for a case that cannot be built (before any output is created).
RunReport run_case(const CaseConfig& c, const RunOptions& o);

} // namespace froude
