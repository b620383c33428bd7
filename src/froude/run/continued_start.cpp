#include "froude/run/continued_start.hpp"

#include <fmt/format.h>

#include <filesystem>

#include "froude/io/input_error.hpp"
#include "froude/run/partitioned_checkpoint.hpp"

namespace froude {
namespace {

namespace fs = std::filesystem;

// The contact distance of the flow to continue; a share's body particles gathered from every rank
// (the nearest fluid to a body particle may be another rank's).
double gathered_contact(const ParticleStore& previous, bool share, parallel::Comm& comm, double dp) {
  std::vector<std::array<double, 3>> points = body_points(previous);
  if (!share) return contact_distance(previous, points, dp);
  parallel::Bytes mine;
  for (const auto& p : points)
    for (double v : p) parallel::put(mine, v);
  points.clear();
  for (const parallel::Bytes& b : comm.all_gather(mine))
    for (std::size_t at = 0; at < b.size();) {
      std::array<double, 3> p;
      for (double& v : p) v = parallel::get<double>(b, at);
      points.push_back(p);
    }
  return comm.min(contact_distance(previous, points, dp));
}

} // namespace

ContinuedStart start_continued_flow(const CaseConfig& c, const ParticleStore& built, parallel::Comm& comm,
                                    std::vector<std::string>& warnings) {
  const CheckpointFolder from((fs::path(c.continue_from) / "checkpoints").string(), c.checkpoints.keep);
  // The same on every rank; another run's folder is left as it is.
  std::vector<std::string> skipped;
  std::optional<LoadedCheckpoint> ck = load_newest_checkpoint(from, comm, skipped, false);
  if (!ck)
    throw InputError(fmt::format("{}: key 'continue_from': no checkpoint in {} reads back (expected the folder of a "
                                 "run that wrote checkpoints{}{})", c.file, from.dir(), skipped.empty() ? "" : "; ",
                                 fmt::join(skipped, "; ")));
  warnings.insert(warnings.end(), skipped.begin(), skipped.end());
  if (!(ck->data.clock.time < c.end_time))
    throw InputError(fmt::format("{}: key 'end_time': a time after that of the flow it continues ({:.6g} s, {})",
                                 c.file, ck->data.clock.time, ck->data.path));
  ContinuedStart out;
  out.share = ck->share;
  const double contact = gathered_contact(ck->data.particles, out.share, comm, c.dp);
  out.flow = continue_flow(c, built, ck->data, !out.share || comm.rank() == 0, contact);
  // Every fixed wall of the checkpoint is one of this case's, and all of them are there (walls
  // that match only in part are another tank); summed over the ranks' shares.
  const ContinuedFlow& f = out.flow;
  std::uint64_t n[4] = {f.fixed_walls, f.foreign_walls, f.removed, f.ids_exhausted ? 1u : 0u};
  if (out.share)
    for (auto& v : n) v = comm.sum(v);
  const std::size_t here = fixed_wall_count(built);
  if (n[0] != here || n[1] > 0)
    throw InputError(fmt::format("{}: key 'continue_from': the fixed walls of the run in {} ({} particles, {} not "
                                 "this case's) differ from this case's ({}); continue a run of the same tank and dp",
                                 c.file, c.continue_from, n[0] + n[1], n[1], here));
  if (n[3] > 0)
    throw InputError(fmt::format("{}: key 'continue_from': the run in {} made more particles than 32-bit ids number",
                                 c.file, c.continue_from));
  out.note = fmt::format("continues the flow of {} from t = {:.6g} s (step {}), the bodies where this case puts them; "
                         "{} fluid particles they now cover removed (inside them or nearer than {:.3g} dp to their "
                         "particles)", c.continue_from, f.clock.time, f.clock.steps, n[2], f.contact / c.dp);
  return out;
}

} // namespace froude
