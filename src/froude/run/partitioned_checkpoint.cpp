#include "froude/run/partitioned_checkpoint.hpp"

#include <fmt/format.h>

#include <filesystem>

#include "froude/io/hdf5_archive.hpp"
#include "froude/io/output_error.hpp"
#include "froude/parallel/particle_records.hpp"
#include "froude/run/across_ranks.hpp"

namespace froude {
namespace {

namespace fs = std::filesystem;

std::string parts_dir(const std::string& index) { return fs::path(index).replace_extension(".parts").string(); }
std::string part_path(const std::string& index, int k) {
  return (fs::path(parts_dir(index)) / fmt::format("rank_{:05d}.h5", k)).string();
}

// The particles of several parts as one store (walls, then fluid, each in id order).
CheckpointData merged(std::vector<CheckpointData> parts) {
  CheckpointData out = std::move(parts.front());
  if (parts.size() == 1) return out;
  const bool surfaces = !out.particles.wall_nx.empty(), history = !out.history.vx.empty();
  parallel::StoreAssembler a(surfaces, history, out.particles.has_bodies());
  auto take = [&](const CheckpointData& d) {
    parallel::Bytes b;
    for (std::size_t i = 0; i < d.particles.size(); ++i) parallel::StoreAssembler::put(b, d.particles, d.history, i, false);
    a.take(b);
  };
  take(out);
  for (std::size_t k = 1; k < parts.size(); ++k) take(parts[k]);
  parallel::ParticleSet s = a.assemble();
  out.particles = std::move(s.store);
  out.particles.ghost.clear();
  out.history = std::move(s.history);
  return out;
}

// This rank's share of the parts of index `ix` (all of them on one rank); throws io::ArchiveError.
CheckpointData read_share(const CheckpointData& ix, parallel::Comm& comm) {
  std::vector<CheckpointData> mine;
  for (std::uint32_t k = std::uint32_t(comm.rank()); k < ix.parts; k += std::uint32_t(comm.size()))
    mine.push_back(read_checkpoint(part_path(ix.path, int(k))));
  if (mine.empty()) { // more ranks than parts: this one starts with none
    CheckpointData none = ix;
    none.particles = ParticleStore();
    return none;
  }
  CheckpointData out = merged(std::move(mine));
  out.clock = ix.clock;
  out.schedule = ix.schedule;
  out.source = ix.source;
  out.path = ix.path;
  return out;
}

} // namespace

std::string write_partitioned_checkpoint(const CheckpointFolder& folder, parallel::PartitionedSimulation& part,
                                         const CaseSource& source, const RunSchedule& schedule) {
  parallel::Comm& comm = part.comm();
  CheckpointData d;
  d.source = source;
  d.clock = part.global_clock();
  d.schedule = schedule;
  if (part.sim().bodies()) d.body_state = part.sim().bodies()->saved_state(); // the same on every rank
  const std::string index = (fs::path(folder.dir()) / fmt::format("checkpoint_{:012d}.h5", d.clock.steps)).string();
  agree_on_output(comm, [&] {
    std::error_code ec;
    fs::create_directories(parts_dir(index), ec);
    // A part carries no output schedule: the index holds the run's (rank 0's: the CSVs are its
    // files; another rank's lists no CSV lengths, and its part did not read back).
    CheckpointData p;
    p.source = d.source;
    p.clock = d.clock;
    p.body_state = d.body_state;
    parallel::ParticleSet mine = part.owned();
    p.particles = std::move(mine.store);
    p.history = std::move(mine.history);
    write_checkpoint(part_path(index, comm.rank()), p);
  });
  // Every part is on disk: the index makes the checkpoint exist.
  agree_on_output(comm, [&] {
    if (comm.rank() != 0) return;
    CheckpointData ix = d;
    ix.particles = ParticleStore();
    ix.history = {};
    ix.parts = std::uint32_t(comm.size());
    write_checkpoint(index, ix);
    folder.prune();
  });
  return index;
}

std::optional<LoadedCheckpoint> load_newest_checkpoint(const CheckpointFolder& folder, parallel::Comm& comm,
                                                       std::vector<std::string>& warnings, bool rename_corrupt) {
  const auto all = folder.list();
  for (auto it = all.rbegin(); it != all.rend(); ++it) {
    LoadedCheckpoint out;
    std::string error;
    try {
      out.data = read_checkpoint(*it);
      if (out.data.parts > 0) {
        out.data = read_share(out.data, comm);
        out.share = comm.size() > 1;
      }
    } catch (const io::ArchiveError& e) {
      error = e.what();
    }
    // Every rank must take the same checkpoint.
    if (comm.max(error.empty() ? 0.0 : 1.0) == 0) return out;
    if (error.empty()) error = fmt::format("{}: a part did not read back on another rank", *it);
    comm.barrier();
    if (comm.rank() == 0 && rename_corrupt) CheckpointFolder::set_aside(*it);
    warnings.push_back(CheckpointFolder::skipped(*it, error, rename_corrupt));
  }
  return std::nullopt;
}

} // namespace froude
