#pragma once
// Checkpoints: the full state of a run in one HDF5 file (particles in their current order, the
// simulation's counters, Verlet's history, the output schedule and the case it came from),
// written atomically and checked with a checksum when read. See docs/running-long-jobs.md.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "froude/particles/particle_store.hpp"
#include "froude/solver/simulation.hpp"

namespace froude {
namespace io {
class Hdf5Writer;
class Hdf5Reader;
} // namespace io

// Where the output schedule of a run stands; restoring it makes a resumed run write exactly the
// rows and snapshots an uninterrupted run would.
struct RunSchedule {
  std::vector<double> next_sample;          // per CSV series: next sampling time
  std::int64_t next_snapshot = 1;           // index of the next snapshot time (x output_interval)
  std::vector<double> snapshot_times;       // snapshots written so far (the .pvd entries)
  std::vector<std::string> snapshot_files;
  std::vector<std::uint64_t> csv_bytes;     // per CSV series (gauges, bodies, joints): its length
  std::vector<int> snapshot_parts;          // per snapshot file: its part (a refined run's level; only
                                            // its checkpoints hold them, the others' are all 0)
};

// The case a run was started from: its text and command-line overrides, stored in every
// checkpoint so a resume can check it continues the same case.
struct CaseSource {
  std::string file;
  std::string text;
  std::vector<std::string> overrides;
};

struct CheckpointData {
  std::string path;
  std::string froude_version;
  CaseSource source;
  SimulationClock clock;
  ParticleStore particles;
  VerletHistory history;
  RunSchedule schedule;
  std::vector<double> body_state; // FloatingBodies::saved_state, empty without bodies
  // A partitioned run's checkpoint: this file is the index and holds no particles; they are in
  // `parts` files, one per rank that wrote it (partitioned_checkpoint.hpp). 0: all are here.
  std::uint32_t parts = 0;
};

// The checkpoints of one run, DIR/checkpoints/checkpoint_<step>.h5, newest last (the newest that
// reads back: load_newest_checkpoint in partitioned_checkpoint.hpp).
class CheckpointFolder {
public:
  CheckpointFolder(std::string dir, int keep) : dir_(std::move(dir)), keep_(keep) {}

  // Writes a checkpoint atomically and removes all but the newest `keep`. Returns its path;
  // throws io::OutputError.
  std::string write(const CaseSource& source, const Simulation& sim, const RunSchedule& schedule) const;
  std::vector<std::string> list() const; // oldest first
  std::string path_for(std::int64_t step) const; // DIR/checkpoint_<step>.h5
  const std::string& dir() const { return dir_; }
  // Removes all but the newest `keep` (with a partitioned checkpoint's folder of parts).
  void prune() const;
  // A checkpoint that did not read back: renamed PATH.corrupt (kept for inspection, no longer
  // counted among the newest), and the warning that says it was skipped (`error`: why) and renamed.
  static void set_aside(const std::string& path);
  static std::string skipped(const std::string& path, const std::string& error, bool renamed);

private:
  std::string dir_;
  int keep_;
};

// The pieces of a checkpoint file for other layouts of it (a refined run's: run/refined_checkpoint.hpp),
// in the order they must be read: a simulation's state under the prefix `at` ("level1/"), the
// output schedule with the case's overrides, and the checksum of everything before it (its
// reader throws io::ArchiveError where it does not match).
void write_simulation_state(io::Hdf5Writer& w, const std::string& at, const Simulation& sim);
// The same from its parts (a partitioned run's level gathered).
void write_simulation_state(io::Hdf5Writer& w, const std::string& at, const ParticleStore& s,
                            const SimulationClock& clock, const VerletHistory& history, const std::vector<double>& bodies);
void read_simulation_state(io::Hdf5Reader& r, const std::string& at, CheckpointData& into);
void write_schedule(io::Hdf5Writer& w, const CaseSource& source, const RunSchedule& schedule);
void read_schedule(io::Hdf5Reader& r, CheckpointData& into);
void check_sum(io::Hdf5Reader& r, const std::string& path);

// The version of froude that checkpoints record (the build's FROUDE_VERSION).
const char* froude_version();

// A resume continues the same case: only the end time and the backend may differ (InputError
// naming the case file otherwise).
void check_same_case(const CaseSource& now, const CheckpointData& checkpoint);

// One file; read_checkpoint throws io::ArchiveError for anything that does not check out.
void write_checkpoint(const std::string& path, const CaseSource& source, const Simulation& sim,
                      const RunSchedule& schedule);
// The same from its parts: `d.path` and `d.froude_version` are not used.
void write_checkpoint(const std::string& path, const CheckpointData& d);
CheckpointData read_checkpoint(const std::string& path);

} // namespace froude
