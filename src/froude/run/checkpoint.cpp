#include "froude/run/checkpoint.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "froude/io/hdf5_archive.hpp"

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
// reading (Ar = Hdf5Reader). Texts made of lines travel as one text each.
template <class Ar, class Store, class Clock, class History, class Schedule, class Bodies>
void visit_state(Ar& ar, Store& s, Clock& c, History& h, Schedule& sc, Bodies& bodies, std::string& overrides,
                 std::string& files) {
  ar.scalar("clock/time", c.time);
  ar.scalar("clock/dt", c.dt);
  ar.scalar("clock/steps", c.steps);
  ar.scalar("clock/dt_clamped", c.dt_clamped);
  ar.scalar("clock/excluded", c.excluded);
  ar.scalar("clock/interactions", c.interactions);
  ar.scalar("open_boundaries/next_id", c.open_boundaries.next_id);
  ar.scalar("open_boundaries/particles_in", c.open_boundaries.particles_in);
  ar.scalar("open_boundaries/particles_out", c.open_boundaries.particles_out);
  ar.scalar("open_boundaries/removed", c.open_boundaries.removed);
  for_each_field(s, [&](const FieldInfo& f, auto& v) {
    if (f.saved) ar.array(std::string("particles/") + f.name, v);
  });
  ar.array("bodies/state", bodies);
  ar.array("verlet/vx", h.vx);
  ar.array("verlet/vy", h.vy);
  ar.array("verlet/vz", h.vz);
  ar.array("verlet/rho", h.rho);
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
  visit_state(w, store, clock, history, schedule, bodies, overrides, files);
  w.scalar("checksum", w.checksum().value());
  w.close();
}

} // namespace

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
  std::uint64_t nb = 0;
  r.scalar("particles/boundary_count", nb);
  std::string overrides, files;
  visit_state(r, d.particles, d.clock, d.history, d.schedule, d.body_state, overrides, files);
  const std::uint64_t computed = r.checksum().value();
  std::uint64_t stored = 0;
  r.scalar("checksum", stored);
  if (computed != stored) throw io::ArchiveError(fmt::format("{}: checksum mismatch (corrupt file)", path));
  d.source.overrides = split_lines(overrides);
  d.schedule.snapshot_files = split_lines(files);
  if (d.schedule.snapshot_files.size() != d.schedule.snapshot_times.size() ||
      d.schedule.csv_bytes.size() != d.schedule.next_sample.size())
    throw io::ArchiveError(fmt::format("{}: inconsistent output schedule", path));
  try {
    d.particles.set_boundary_count(std::size_t(nb));
  } catch (const std::invalid_argument& e) {
    throw io::ArchiveError(fmt::format("{}: {}", path, e.what()));
  }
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

std::string CheckpointFolder::write(const CaseSource& source, const Simulation& sim, const RunSchedule& schedule) const {
  fs::create_directories(dir_);
  const std::string path = (fs::path(dir_) / fmt::format("checkpoint_{:012d}.h5", sim.steps())).string();
  write_checkpoint(path, source, sim, schedule);
  prune();
  return path;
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
