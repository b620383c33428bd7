#include "froude/run/checkpoint.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "froude/io/hdf5_archive.hpp"
#include "froude/io/input_error.hpp"

#ifndef FROUDE_VERSION
#define FROUDE_VERSION "unknown"
#endif

namespace froude {
namespace {

namespace fs = std::filesystem;
// 2: wall surfaces, open-boundary state; 3: floating bodies; 4: partitioned runs' parts
constexpr std::uint32_t kFormatVersion = 4;
constexpr const char* kFormatName = "froude-checkpoint";

std::string join_lines(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += x + '\n';
  return s;
}

std::vector<std::string> split_lines(const std::string& s) {
  std::vector<std::string> v;
  std::istringstream in(s);
  for (std::string line; std::getline(in, line);) v.push_back(line);
  return v;
}

// The one list of fields, in file order, for both writing (Ar = Hdf5Writer, const data) and
// reading (Ar = Hdf5Reader): a simulation's state under `at` ("" in a run's checkpoint, "levelK/"
// for a refined run's level), then the output schedule. Texts made of lines travel as one text each.
template <class Ar, class Store, class Clock, class History, class Bodies>
void visit_simulation(Ar& ar, const std::string& at, Store& s, Clock& c, History& h, Bodies& bodies) {
  ar.scalar(at + "clock/time", c.time);
  ar.scalar(at + "clock/dt", c.dt);
  ar.scalar(at + "clock/steps", c.steps);
  ar.scalar(at + "clock/dt_clamped", c.dt_clamped);
  ar.scalar(at + "clock/excluded", c.excluded);
  ar.scalar(at + "clock/interactions", c.interactions);
  ar.scalar(at + "open_boundaries/next_id", c.open_boundaries.next_id);
  ar.scalar(at + "open_boundaries/particles_in", c.open_boundaries.particles_in);
  ar.scalar(at + "open_boundaries/particles_out", c.open_boundaries.particles_out);
  ar.scalar(at + "open_boundaries/removed", c.open_boundaries.removed);
  for_each_field(s, [&](const FieldInfo& f, auto& v) {
    if (f.saved) ar.array(at + "particles/" + f.name, v);
  });
  ar.array(at + "bodies/state", bodies);
  ar.array(at + "verlet/vx", h.vx);
  ar.array(at + "verlet/vy", h.vy);
  ar.array(at + "verlet/vz", h.vz);
  ar.array(at + "verlet/rho", h.rho);
}

template <class Ar, class Schedule>
void visit_schedule(Ar& ar, Schedule& sc, std::string& overrides, std::string& files) {
  ar.array("schedule/next_sample", sc.next_sample);
  ar.scalar("schedule/next_snapshot", sc.next_snapshot);
  ar.array("schedule/snapshot_times", sc.snapshot_times);
  ar.text("schedule/snapshot_files", files);
  ar.array("schedule/csv_bytes", sc.csv_bytes);
  ar.text("case/overrides", overrides);
}

} // namespace

namespace {

// One writer for both entry points; the particles are written from where they are (no copy).
void write_fields(const std::string& path, const CaseSource& source, const ParticleStore& store,
                  const SimulationClock& clock, const VerletHistory& history, const RunSchedule& schedule,
                  const std::vector<double>& bodies, std::uint32_t parts) {
  io::Hdf5Writer w(path);
  w.text("format", kFormatName);
  w.scalar("format_version", kFormatVersion);
  w.scalar("parts", parts);
  w.text("froude_version", FROUDE_VERSION);
  w.text("case/file", source.file);
  w.text("case/text", source.text);
  const std::uint64_t nb = store.boundary_count();
  w.scalar("particles/boundary_count", nb);
  std::string overrides = join_lines(source.overrides), files = join_lines(schedule.snapshot_files);
  visit_simulation(w, "", store, clock, history, bodies);
  visit_schedule(w, schedule, overrides, files);
  w.scalar("checksum", w.checksum().value());
  w.close();
}

} // namespace

void check_sum(io::Hdf5Reader& r, const std::string& path) {
  const std::uint64_t computed = r.checksum().value();
  std::uint64_t stored = 0;
  r.scalar("checksum", stored);
  if (computed != stored) throw io::ArchiveError(fmt::format("{}: checksum mismatch (corrupt file)", path));
}

void write_simulation_state(io::Hdf5Writer& w, const std::string& at, const Simulation& sim) {
  write_simulation_state(w, at, sim.particles(), sim.clock(), sim.verlet_history(),
                         sim.bodies() ? sim.bodies()->saved_state() : std::vector<double>{});
}

void write_simulation_state(io::Hdf5Writer& w, const std::string& at, const ParticleStore& s,
                            const SimulationClock& clock, const VerletHistory& history, const std::vector<double>& bodies) {
  const std::uint64_t nb = s.boundary_count();
  w.scalar(at + "particles/boundary_count", nb);
  visit_simulation(w, at, s, clock, history, bodies);
}

void read_simulation_state(io::Hdf5Reader& r, const std::string& at, CheckpointData& d) {
  std::uint64_t nb = 0;
  r.scalar(at + "particles/boundary_count", nb);
  visit_simulation(r, at, d.particles, d.clock, d.history, d.body_state);
  try {
    d.particles.set_boundary_count(std::size_t(nb));
  } catch (const std::invalid_argument& e) {
    throw io::ArchiveError(fmt::format("{}: {}", d.path, e.what()));
  }
}

void write_schedule(io::Hdf5Writer& w, const CaseSource& source, const RunSchedule& schedule) {
  std::string overrides = join_lines(source.overrides), files = join_lines(schedule.snapshot_files);
  visit_schedule(w, schedule, overrides, files);
}

void read_schedule(io::Hdf5Reader& r, CheckpointData& d) {
  std::string overrides, files;
  visit_schedule(r, d.schedule, overrides, files);
  d.source.overrides = split_lines(overrides);
  d.schedule.snapshot_files = split_lines(files);
  if (d.schedule.snapshot_files.size() != d.schedule.snapshot_times.size() ||
      d.schedule.csv_bytes.size() != d.schedule.next_sample.size())
    throw io::ArchiveError(fmt::format("{}: inconsistent output schedule", d.path));
}

const char* froude_version() { return FROUDE_VERSION; }

void write_checkpoint(const std::string& path, const CheckpointData& d) {
  write_fields(path, d.source, d.particles, d.clock, d.history, d.schedule, d.body_state, d.parts);
}

void write_checkpoint(const std::string& path, const CaseSource& source, const Simulation& sim,
                      const RunSchedule& schedule) {
  const std::vector<double> bodies = sim.bodies() ? sim.bodies()->saved_state() : std::vector<double>{};
  write_fields(path, source, sim.particles(), sim.clock(), sim.verlet_history(), schedule, bodies, 0);
}

CheckpointData read_checkpoint(const std::string& path) {
  io::Hdf5Reader r(path);
  CheckpointData d;
  d.path = path;
  std::string format;
  std::uint32_t version = 0;
  r.text("format", format);
  r.scalar("format_version", version);
  // Format 3 is format 4 without partitioned runs: read on.
  if (format != kFormatName || (version != kFormatVersion && version != 3))
    throw io::ArchiveError(fmt::format("{}: not a froude checkpoint of format {} (found '{}' version {})", path,
                                       kFormatVersion, format, version));
  if (version >= 4) r.scalar("parts", d.parts);
  r.text("froude_version", d.froude_version);
  r.text("case/file", d.source.file);
  r.text("case/text", d.source.text);
  read_simulation_state(r, "", d);
  read_schedule(r, d);
  check_sum(r, path);
  return d;
}

std::vector<std::string> CheckpointFolder::list() const {
  std::vector<std::string> v;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir_, ec)) {
    const std::string name = e.path().filename().string();
    if (name.starts_with("checkpoint_") && name.ends_with(".h5")) v.push_back(e.path().string());
  }
  std::sort(v.begin(), v.end()); // names carry the zero-padded step count
  return v;
}

void CheckpointFolder::set_aside(const std::string& path) {
  std::error_code ec;
  fs::rename(path, path + ".corrupt", ec);
}

std::string CheckpointFolder::skipped(const std::string& path, const std::string& error, bool renamed) {
  if (!renamed) return fmt::format("skipping checkpoint {}", error);
  return fmt::format("skipping checkpoint {} (renamed to {}.corrupt)", error, fs::path(path).filename().string());
}

std::string CheckpointFolder::write(const CaseSource& source, const Simulation& sim, const RunSchedule& schedule) const {
  fs::create_directories(dir_);
  const std::string path = path_for(sim.steps());
  write_checkpoint(path, source, sim, schedule);
  prune();
  return path;
}

namespace {

// The options a resumed run may change: the end time, and the backend (a checkpoint holds the
// host's state, which either backend takes; the two differ by float rounding, so a run resumed on
// the other backend is not bit for bit the uninterrupted one).
std::vector<std::string> fixed_options(const std::vector<std::string>& overrides) {
  std::vector<std::string> v;
  for (const auto& o : overrides)
    if (!o.starts_with("end_time=") && !o.starts_with("backend=")) v.push_back(o);
  return v;
}

} // namespace

void check_same_case(const CaseSource& now, const CheckpointData& ck) {
  if (now.text != ck.source.text)
    throw InputError(fmt::format("{}: differs from the case file the checkpoint {} was written from ({}); resume with "
                                 "the same case file (only --end-time and --backend may change)",
                                 now.file, ck.path, ck.source.file));
  if (fixed_options(now.overrides) != fixed_options(ck.source.overrides))
    throw InputError(fmt::format("{}: the --set/--dp options differ from those of the checkpoint {} ({}); resume with "
                                 "the same options (only --end-time and --backend may change)",
                                 now.file, ck.path, fmt::join(ck.source.overrides, " ")));
}

std::string CheckpointFolder::path_for(std::int64_t step) const {
  return (fs::path(dir_) / fmt::format("checkpoint_{:012d}.h5", step)).string();
}

void CheckpointFolder::prune() const {
  const auto all = list();
  for (std::size_t i = 0; i + std::size_t(keep_) < all.size(); ++i) {
    std::error_code ec;
    fs::remove(all[i], ec);
    fs::remove_all(fs::path(all[i]).replace_extension(".parts"), ec);
  }
}

} // namespace froude
