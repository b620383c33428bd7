#pragma once
// Everything a run writes into its folder: run.log, gauges/NAME.csv, bodies/NAME.csv,
// joints/NAME.csv, snapshots/ (.vtp + .pvd), checkpoints/ and, if the run goes unstable,
// instability/. Created only once the case has been built, so bad input never leaves a folder
// behind.
#include <memory>
#include <string>
#include <vector>

#include <spdlog/logger.h>

#include "froude/gauges/gauges.hpp"
#include "froude/io/csv_series.hpp"
#include "froude/io/vtp_writer.hpp"
#include "froude/run/checkpoint.hpp"
#include "froude/setup/case_config.hpp"
#include "froude/solver/simulation.hpp"

namespace froude {

// One CSV time series of a run: its path below the run folder ("gauges/h1.csv") and columns.
struct CsvFile {
  std::string path;
  std::vector<std::string> columns;
};

// What a snapshot holds (key `output` of a case).
struct SnapshotOptions {
  // With the images across the domain's mirror planes (one plane per axis, the lo face where both
  // are mirrors), so that a half domain shows the whole.
  bool mirror = false;
  // Only the particles inside this box (after mirroring), e.g. around a hull, so that a large
  // run's snapshots stay small.
  bool region = false;
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  // Only the fluid at the free surface, and the floating bodies' particles.
  bool free_surface_only = false;
  // Without the ghosts (a partitioned run's piece: each particle is written by its owner).
  bool owned_only = false;
  // A refinement level's snapshot: its index as the field `level` (-1: none, a uniform run).
  int level = -1;
};

// What the case's key `output` asks of its snapshots.
SnapshotOptions snapshot_options(const CaseConfig& c);

// Writes one snapshot of the simulation's particles (with their pressure and free-surface flag)
// as `o` says. Throws io::OutputError.
void write_snapshot_file(const std::string& path, const Simulation& sim, const SnapshotOptions& o);
// Snapshot k's piece from `rank` (of refinement level `level`; -1: a uniform run), and where
// snapshots go in a run folder.
std::string snapshot_piece_name(std::int64_t k, int rank, int level = -1);
std::string snapshot_path(const std::string& run_dir, const std::string& name);

class RunOutput {
public:
  // A fresh run: creates the folder, empties what an earlier run left in it.
  RunOutput(const std::string& dir, const std::vector<CsvFile>& files);
  // A resumed run: reopens the files and cuts them back to where `at` was recorded; removes
  // snapshots written after it.
  RunOutput(const std::string& dir, const std::vector<CsvFile>& files, const RunSchedule& at);

  spdlog::logger& log() { return *log_; }
  io::CsvSeries& csv(std::size_t i) { return *csv_[i]; }
  void snapshot(const Simulation& sim, const SnapshotOptions& o = {});
  // A snapshot file written by the caller (snapshots/NAME), as a part of the series' entry at `time`
  // (a refined run's levels).
  void add_snapshot(double time, const std::string& name, int part);
  // A partitioned run's snapshot k, written by `ranks` ranks in pieces: its .pvtp and .pvd entry
  // (of a refinement level: its part of the entry, the pieces' `level` field declared).
  void add_pieces(double time, std::int64_t k, int ranks, int level = -1);
  void flush();
  // Records the files' state (CSV lengths, snapshot list) into a schedule for a checkpoint;
  // flushes the CSVs first so what is recorded is on disk.
  void record(RunSchedule& s);
  // Writes the particles within `radius` of the instability's position to
  // instability/neighbourhood.vtp; returns the path.
  std::string write_neighbourhood(const Simulation& sim, const Instability& what, double radius);
  std::string checkpoint_dir() const;

private:
  void open_log(bool append);
  std::string dir_;
  std::unique_ptr<io::PvdSeries> pvd_;
  std::shared_ptr<spdlog::logger> log_;
  std::vector<std::unique_ptr<io::CsvSeries>> csv_;
};

} // namespace froude
