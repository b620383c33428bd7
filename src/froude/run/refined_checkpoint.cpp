#include "froude/run/refined_checkpoint.hpp"

#include <fmt/format.h>

#include <filesystem>

#include "froude/io/hdf5_archive.hpp"

namespace froude {
namespace {

namespace fs = std::filesystem;
constexpr std::uint32_t kFormatVersion = 1;
constexpr const char* kFormatName = "froude-refined-checkpoint";

std::string level_at(std::size_t k) { return fmt::format("level{}/", k); }

// The coupling's state, one list of fields for writing and reading (St = const or not).
template <class Ar, class St>
void visit_coupling(Ar& ar, St& st, std::size_t levels) {
  for (std::size_t k = 0; k < levels; ++k) {
    const std::string at = level_at(k) + "coupling/";
    ar.array(at + "within", st.within[k]);
    ar.array(at + "samples", st.samples[k]);
    ar.array(at + "found", st.found[k]);
    ar.array(at + "sample_epochs", st.sample_epochs[k]);
  }
  ar.array("coupling/epochs", st.epochs);
  ar.array("coupling/next_ids", st.next_ids);
  ar.array("coupling/counts", st.counts);
  ar.array("coupling/particle_steps", st.particle_steps);
  ar.array("coupling/dt_limits", st.dt_limits);
}

} // namespace

std::vector<LevelState> level_states(const RefinedSimulation& r) {
  std::vector<LevelState> out;
  for (std::size_t k = 0; k < r.level_count(); ++k) {
    const Simulation& s = r.level(k);
    out.push_back({&s.particles(), s.clock(), s.verlet_history(),
                   s.bodies() ? s.bodies()->saved_state() : std::vector<double>{}});
  }
  return out;
}

std::vector<LevelState> level_states(const std::vector<LevelStart>& whole) {
  std::vector<LevelState> out;
  for (const LevelStart& l : whole) out.push_back({&l.particles, l.clock, l.history, l.body_state});
  return out;
}

std::string write_refined_checkpoint(const CheckpointFolder& folder, const CaseSource& source,
                                     const std::vector<LevelState>& levels, const RefinedState& st,
                                     std::int64_t step, const RunSchedule& schedule, double fluid_mass_start) {
  fs::create_directories(folder.dir());
  const std::string path = folder.path_for(step);
  {
    io::Hdf5Writer w(path);
    w.text("format", kFormatName);
    w.scalar("format_version", kFormatVersion);
    w.text("froude_version", froude_version());
    w.text("case/file", source.file);
    w.text("case/text", source.text);
    const std::uint32_t n = std::uint32_t(levels.size());
    w.scalar("levels", n);
    w.scalar("fluid_mass_start", fluid_mass_start);
    for (std::size_t k = 0; k < n; ++k) {
      const LevelState& l = levels[k];
      write_simulation_state(w, level_at(k), *l.particles, l.clock, l.history, l.body_state);
    }
    visit_coupling(w, st, n);
    write_schedule(w, source, schedule);
    const std::vector<std::uint32_t> parts(schedule.snapshot_parts.begin(), schedule.snapshot_parts.end());
    w.array("schedule/snapshot_parts", parts);
    w.scalar("checksum", w.checksum().value());
    w.close();
  }
  folder.prune();
  return path;
}

RefinedCheckpoint read_refined_checkpoint(const std::string& path) {
  io::Hdf5Reader r(path);
  RefinedCheckpoint c;
  c.run.path = path;
  std::string format;
  std::uint32_t version = 0, n = 0;
  r.text("format", format);
  r.scalar("format_version", version);
  if (format != kFormatName || version != kFormatVersion)
    throw io::ArchiveError(fmt::format("{}: not a refined run's checkpoint of format {} (found '{}' version {})", path,
                                       kFormatVersion, format, version));
  r.text("froude_version", c.run.froude_version);
  r.text("case/file", c.run.source.file);
  r.text("case/text", c.run.source.text);
  r.scalar("levels", n);
  r.scalar("fluid_mass_start", c.fluid_mass_start);
  if (n < 2 || n > 4) throw io::ArchiveError(fmt::format("{}: {} levels", path, n));
  c.levels.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    c.levels[k].path = path;
    read_simulation_state(r, level_at(k), c.levels[k]);
  }
  RefinedState& st = c.state;
  st.within.resize(n);
  st.samples.resize(n);
  st.found.resize(n);
  st.sample_epochs.resize(n);
  visit_coupling(r, st, n);
  read_schedule(r, c.run);
  std::vector<std::uint32_t> parts;
  r.array("schedule/snapshot_parts", parts);
  if (parts.size() != c.run.schedule.snapshot_files.size())
    throw io::ArchiveError(fmt::format("{}: inconsistent output schedule", path));
  c.run.schedule.snapshot_parts.assign(parts.begin(), parts.end());
  check_sum(r, path);
  return c;
}

std::optional<RefinedCheckpoint> load_newest_refined_checkpoint(const CheckpointFolder& folder,
                                                                std::vector<std::string>& warnings) {
  const std::vector<std::string> all = folder.list();
  for (auto it = all.rbegin(); it != all.rend(); ++it) {
    try {
      return read_refined_checkpoint(*it);
    } catch (const io::ArchiveError& e) {
      CheckpointFolder::set_aside(*it);
      warnings.push_back(CheckpointFolder::skipped(*it, e.what(), true));
    }
  }
  return std::nullopt;
}

} // namespace froude
