#include "froude/run/refined_run.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>

#include "froude/io/input_error.hpp"
#include "froude/io/output_error.hpp"
#include "froude/io/progress.hpp"
#include "froude/levels/partitioned_levels.hpp"
#include "froude/levels/refined_gauges.hpp"
#include "froude/levels/refined_simulation.hpp"
#include "froude/parallel/serial_comm.hpp"
#include "froude/run/across_ranks.hpp"
#include "froude/run/refined_checkpoint.hpp"
#include "froude/run/run_output.hpp"
#include "froude/run/time_series.hpp"

namespace froude {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
double next_multiple(double t, double interval) { return (std::floor(t / interval + 1e-9) + 1) * interval; }

void refuse(const CaseConfig& c) {
  auto no = [&](const char* what) {
    throw InputError(fmt::format("{}: key 'refinement': a refined run does not take {} yet", c.file, what));
  };
  if (!c.continue_from.empty()) no("a continued flow (key 'continue_from')");
}

// particles: each level's over every rank; mass: the fluid's at the end.
void report_levels(const RefinedSimulation& r, double mass0, double mass, const std::vector<double>& particles,
                   io::JsonSummary& j) {
  j.set("levels", double(r.level_count()));
  j.set("particle_steps", double(r.particle_steps()));
  j.set("fluid_mass_start_kg", mass0);
  j.set("fluid_mass_end_kg", mass);
  for (std::size_t l = 0; l < r.level_count(); ++l) {
    const Simulation& s = r.level(l);
    const std::string p = fmt::format("level{}_", l);
    j.set(p + "dp", s.params().dp);
    j.set(p + "h", s.params().h);
    j.set(p + "particles", particles[l]);
    j.set(p + "steps", double(s.steps()));
    j.set(p + "particle_steps", double(r.particle_steps(l)));
    if (l == 0) continue;
    const LevelCounts& n = r.counts(l);
    j.set(p + "daughters", double(n.spawned));
    j.set(p + "removed", double(n.removed));
    j.set(p + "dry_removed", double(n.dry_removed));
    j.set(p + "buffer_to_fluid", double(n.entered));
    j.set(p + "fluid_to_buffer", double(n.left));
    // Where the box ended (a following box moves with its body).
    const sph::LevelRegion& g = r.region(l);
    for (int a = 0; a < 3; ++a) {
      j.set(fmt::format("{}box_{}min_m", p, "xyz"[a]), g.lo[a]);
      j.set(fmt::format("{}box_{}max_m", p, "xyz"[a]), g.hi[a]);
    }
  }
}

// One refined run: the levels, their output and the schedules that drive them. On several ranks
// every rank steps its slabs of every level (levels/partitioned_levels.hpp) and takes part in
// every sample, snapshot and checkpoint; rank 0 writes the log, the series, summary.json and the
// checkpoints (every level gathered: the same file as one rank writes, so a run resumes on any
// rank count), each rank its snapshots' pieces.
class RefinedRunner {
public:
  RefinedRunner(const CaseConfig& c, const RunOptions& o) : c_(c), o_(o) {}
  RunReport run();

private:
  bool partitioned() const { return comm_->size() > 1; }
  void start(); // may throw InputError
  std::optional<RefinedCheckpoint> load_checkpoint();
  void make_levels(std::optional<RefinedCheckpoint>& ck);
  LevelReader reader();
  BodyLoads loads_of(std::size_t body);
  double level_particles(std::size_t k) const; // over every rank (collective)
  void report_ranks();
  void sample(bool force);
  void snapshot_if_due(bool force);
  void checkpoint(const char* why);
  void checkpoint_if_due();
  void step_loop();
  void report_held_boxes();
  void finish();
  void info(const std::string& s) { if (out_) out_->log().info(s); }

  const CaseConfig& c_;
  const RunOptions& o_;
  parallel::SerialComm serial_;
  parallel::Comm* comm_ = &serial_;
  Clock::time_point t_start_ = Clock::now();
  BuiltLevels built_;
  std::vector<std::unique_ptr<Gauge>> gauges_;
  BodySystemSpec bodies_; // on the finest level (level_builder.hpp)
  std::vector<CsvFile> files_;
  std::optional<RefinedSimulation> whole_;  // one rank
  std::unique_ptr<PartitionedLevels> part_; // several
  RefinedSimulation* r_ = nullptr;          // the one stepped
  std::vector<std::uint8_t> held_; // per level: box_held as last said
  std::unique_ptr<RunOutput> out_;
  std::unique_ptr<CheckpointFolder> folder_;
  RunSchedule schedule_;
  std::vector<std::string> warnings_;
  double mass0_ = 0, checkpoint_every_ = 0, next_checkpoint_ = 0, step_s_ = 0;
  std::int64_t snapshots_ = 0; // output times written (their files' index)
  std::int64_t checkpoint_step_ = -1;
  Clock::time_point checkpoint_wall_ = Clock::now();
  RunReport rep_;
};

void RefinedRunner::start() {
  refuse(c_);
  if (o_.comm) comm_ = o_.comm;
  if (o_.threads > 0) omp_set_num_threads(o_.threads);
  built_ = build_levels(c_); // may throw InputError: nothing is written yet
  const FluidExtent& fluid = built_.levels[0].fluid;
  gauges_ = make_gauges(c_.gauges, {c_.dp, fluid.x_min, fluid.z_floor, fluid.height(), built_.levels[0].domain.hi[2]});
  bodies_ = built_.levels.back().bodies;
  files_ = gauge_files(gauges_);
  for (CsvFile& f : body_files(bodies_)) files_.push_back(std::move(f));
  checkpoint_every_ = o_.checkpoint_every >= 0 ? o_.checkpoint_every : c_.checkpoints.every;
  if (o_.write_output)
    folder_ = std::make_unique<CheckpointFolder>((fs::path(o_.output_dir) / "checkpoints").string(), c_.checkpoints.keep);
  std::optional<RefinedCheckpoint> ck = load_checkpoint();
  if (ck) check_same_case(o_.source, ck->run); // may throw InputError: nothing is changed yet
  make_levels(ck);
  const bool writer = o_.write_output && comm_->rank() == 0;
  if (ck) {
    schedule_ = ck->run.schedule;
    snapshots_ = std::int64_t(schedule_.snapshot_files.size() / r_->level_count());
    mass0_ = ck->fluid_mass_start;
    checkpoint_step_ = r_->level(0).steps();
    rep_.resumed_from_s = r_->time();
    rep_.last_checkpoint = ck->run.path;
    if (writer) out_ = std::make_unique<RunOutput>(o_.output_dir, files_, schedule_);
  } else {
    mass0_ = r_->fluid_mass();
    schedule_.next_sample.assign(files_.size(), 0.0);
    if (writer) out_ = std::make_unique<RunOutput>(o_.output_dir, files_);
  }
  // The other ranks write into the folder only once rank 0 has made (or cut back) it.
  if (partitioned()) agree_on_output(*comm_, [] {});
  for (const std::string& w : warnings_) if (out_) out_->log().warn(w);
  for (std::size_t l = 0; l < r_->level_count(); ++l) {
    const double n = level_particles(l);
    info(fmt::format("level {}: dp {:.6g} m, {} particles", l, r_->level(l).params().dp, n));
  }
  if (partitioned()) {
    std::string cuts;
    for (int q = 1; q < comm_->size(); ++q) cuts += fmt::format("{}{}", q > 1 ? ", " : "", part_->slabs(0).cut[std::size_t(q)]);
    info(fmt::format("ranks: {}, every level cut across x where the coarsest level's columns {} begin", comm_->size(), cuts));
  }
  if (ck) info(fmt::format("resumed from {} (t = {:.6g} s, coarsest step {})", ck->run.path, r_->time(), checkpoint_step_));
  if (checkpoint_every_ > 0) next_checkpoint_ = next_multiple(r_->time(), checkpoint_every_);
  rep_.threads = omp_get_max_threads();
  rep_.ranks = comm_->size();
  rep_.c0 = double(r_->level(0).params().eos.c0);
  rep_.h = r_->level(r_->level_count() - 1).params().h;
  if (!ck) {
    sample(true);
    snapshot_if_due(true);
  }
}

// The newest checkpoint that reads back (--resume). On several ranks rank 0 picks it (setting
// aside the corrupt ones) and the others read the same file.
std::optional<RefinedCheckpoint> RefinedRunner::load_checkpoint() {
  if (!folder_ || !o_.resume) return std::nullopt;
  std::optional<RefinedCheckpoint> ck;
  std::string path;
  if (comm_->rank() == 0) {
    ck = load_newest_refined_checkpoint(*folder_, warnings_);
    if (ck) path = ck->run.path;
    else warnings_.push_back(fmt::format("no valid checkpoint in {}: starting from t = 0", folder_->dir()));
  }
  if (!partitioned()) return ck;
  parallel::Bytes b;
  for (char ch : path) parallel::put(b, ch);
  const parallel::Bytes chosen = comm_->all_gather(b)[0];
  path.assign(reinterpret_cast<const char*>(chosen.data()), chosen.size());
  if (comm_->rank() != 0 && !path.empty()) ck = read_refined_checkpoint(path);
  return ck;
}

void RefinedRunner::make_levels(std::optional<RefinedCheckpoint>& ck) {
  std::vector<LevelStart> starts;
  if (ck)
    for (CheckpointData& d : ck->levels)
      starts.push_back({std::move(d.particles), d.clock, std::move(d.history), std::move(d.body_state)});
  if (!partitioned()) {
    whole_.emplace(ck ? make_refined_simulation(built_, std::move(starts), ck->state) : make_refined_simulation(built_));
    r_ = &*whole_;
    return;
  }
  try {
    part_ = ck ? std::make_unique<PartitionedLevels>(*comm_, built_, std::move(starts), ck->state)
               : std::make_unique<PartitionedLevels>(*comm_, built_);
  } catch (const std::invalid_argument& e) {
    throw InputError(fmt::format("{}: cannot run on {} ranks: {}", c_.file, comm_->size(), e.what()));
  }
  r_ = &part_->sim();
}

LevelReader RefinedRunner::reader() {
  if (!partitioned()) {
    const RefinedSimulation& r = *r_;
    return {[&r](const Gauge& g, std::size_t k) { return g.sample(r.level(k)); },
            [&r](const Gauge& g, std::size_t k) { return g.contribution(r.level(k)); }};
  }
  return {[this](const Gauge& g, std::size_t k) { return sample_across_ranks(g, *comm_, r_->level(k), part_->slabs(k)); },
          [this](const Gauge& g, std::size_t k) { return contributions_across_ranks(g, *comm_, r_->level(k)); }};
}

BodyLoads RefinedRunner::loads_of(std::size_t body) {
  const std::size_t k = r_->level_count() - 1;
  return partitioned() ? body_loads_across_ranks(*comm_, r_->level(k), part_->slabs(k), body)
                       : body_loads(r_->level(k), body);
}

double RefinedRunner::level_particles(std::size_t k) const {
  return partitioned() ? double(parallel::owned_count(*comm_, r_->level(k))) : double(r_->level(k).particles().size());
}

// Gauges on the finest level covering them; the bodies' series, joints and loads after them.
void RefinedRunner::sample(bool force) {
  if (!out_ && !(partitioned() && o_.write_output)) return; // every rank takes part in a partitioned sample
  const auto t0 = Clock::now();
  const double t = r_->time();
  const LevelReader read = reader();
  for (std::size_t i = 0; i < gauges_.size(); ++i) {
    if (!force && t < schedule_.next_sample[i]) continue;
    const double v = sample_refined(*gauges_[i], *r_, read);
    if (out_) out_->csv(i).row({t, v});
    const double iv = gauges_[i]->interval();
    if (iv > 0) schedule_.next_sample[i] = next_multiple(t, iv);
  }
  const Simulation& finest = r_->level(r_->level_count() - 1);
  const std::size_t k = gauges_.size();
  if (finest.bodies() && (force || t >= schedule_.next_sample[k])) {
    const auto rows = body_rows(finest, bodies_, [&](std::size_t b) { return loads_of(b); });
    for (std::size_t i = 0; out_ && i < rows.size(); ++i) out_->csv(k + i).row(rows[i]);
    const double iv = bodies_.output_interval, next = iv > 0 ? next_multiple(t, iv) : 0.0;
    for (std::size_t i = k; i < schedule_.next_sample.size(); ++i) schedule_.next_sample[i] = next;
  }
  rep_.output_s += since(t0);
}

// Every level's snapshot at an output time, as the parts of one entry of the series (on several
// ranks each level's part a .pvtp of the ranks' pieces).
void RefinedRunner::snapshot_if_due(bool force) {
  if (!o_.write_output || c_.output_interval <= 0) return;
  if (!force && r_->time() < double(schedule_.next_snapshot) * c_.output_interval) return;
  const auto t0 = Clock::now();
  SnapshotOptions so = snapshot_options(c_);
  so.owned_only = partitioned();
  for (std::size_t l = 0; l < r_->level_count(); ++l) {
    so.level = int(l);
    if (partitioned()) {
      agree_on_output(*comm_, [&] {
        const std::string piece = snapshot_piece_name(snapshots_, comm_->rank(), int(l));
        write_snapshot_file(snapshot_path(o_.output_dir, piece), r_->level(l), so);
      });
      agree_on_output(*comm_, [&] { if (out_) out_->add_pieces(r_->time(), snapshots_, comm_->size(), int(l)); });
      continue;
    }
    const std::string name = fmt::format("particles_{:05d}_level{}.vtp", snapshots_, l);
    write_snapshot_file(snapshot_path(o_.output_dir, name), r_->level(l), so);
    out_->add_snapshot(r_->time(), name, int(l));
  }
  ++snapshots_;
  if (out_) out_->flush();
  schedule_.next_snapshot = std::int64_t(std::floor(r_->time() / c_.output_interval + 1e-9)) + 1;
  rep_.output_s += since(t0);
}

void RefinedRunner::checkpoint(const char* why) {
  if (!folder_ || checkpoint_step_ == r_->level(0).steps()) return;
  const auto t0 = Clock::now();
  const RefinedState state = r_->state(); // collective on several ranks
  const std::int64_t step = r_->level(0).steps();
  if (partitioned()) {
    const std::vector<LevelStart> whole = part_->whole_levels();
    agree_on_output(*comm_, [&] {
      if (!out_) return;
      out_->record(schedule_);
      rep_.last_checkpoint = write_refined_checkpoint(*folder_, o_.source, level_states(whole), state, step, schedule_, mass0_);
    });
  } else {
    out_->record(schedule_);
    rep_.last_checkpoint = write_refined_checkpoint(*folder_, o_.source, level_states(*r_), state, step, schedule_, mass0_);
  }
  checkpoint_step_ = r_->level(0).steps();
  checkpoint_wall_ = Clock::now();
  rep_.output_s += since(t0);
  info(fmt::format("checkpoint ({}): {} at t = {:.6g} s, coarsest step {}", why, rep_.last_checkpoint, r_->time(),
                   checkpoint_step_));
}

void RefinedRunner::checkpoint_if_due() {
  if (checkpoint_every_ > 0 && r_->time() >= next_checkpoint_) {
    checkpoint("interval");
    next_checkpoint_ = next_multiple(r_->time(), checkpoint_every_);
  }
  const double wall_min = c_.checkpoints.every_wall_minutes;
  bool due = wall_min > 0 && since(checkpoint_wall_) >= 60.0 * wall_min;
  if (partitioned() && wall_min > 0) due = comm_->max(due ? 1.0 : 0.0) > 0; // the ranks' clocks differ
  if (due) checkpoint("wall clock");
}

// A following box that the box around it stops (its body goes on): said once each time it starts
// or stops being held, so that a body then stopping the run near the faces is no surprise.
void RefinedRunner::report_held_boxes() {
  held_.resize(r_->level_count(), 0);
  for (std::size_t k = 1; k < r_->level_count(); ++k) {
    const bool held = r_->box_held(k);
    if (held == (held_[k] != 0)) continue;
    held_[k] = held;
    const sph::LevelRegion& g = r_->region(k);
    info(fmt::format("level {}'s box {} its body at t = {:.6g} s (box [{:.6g}, {:.6g}] x [{:.6g}, {:.6g}] x [{:.6g}, "
                     "{:.6g}] m)", k, held ? "stopped following" : "follows", r_->time(), g.lo[0], g.hi[0], g.lo[1],
                     g.hi[1], g.lo[2], g.hi[2]));
  }
}

void RefinedRunner::step_loop() {
  io::Progress progress(c_.end_time, [&](const std::string& s) { info(s); }, 10.0, r_->time(),
                        long(r_->level(0).steps()), !o_.on_step && comm_->rank() == 0);
  while (r_->time() < c_.end_time - 1e-12 && (o_.max_steps < 0 || r_->level(0).steps() < o_.max_steps)) {
    const auto t0 = Clock::now();
    r_->step();
    step_s_ += since(t0);
    if (r_->instability()) {
      const Instability& u = *r_->instability();
      rep_.status = RunStatus::unstable;
      rep_.message = fmt::format("{} at t = {:.6g} s (particle id {} at ({:.6g}, {:.6g}, {:.6g}) m): {}", u.what, u.time,
                                 u.id, u.position[0], u.position[1], u.position[2], u.detail);
      if (partitioned()) rep_.message = message_of_finder(*comm_, u.what != Instability::elsewhere, rep_.message);
      if (out_) out_->log().error(rep_.message);
      break;
    }
    report_held_boxes();
    sample(false);
    snapshot_if_due(false);
    checkpoint_if_due();
    if (out_) progress.update(r_->time(), long(r_->level(0).steps()));
    if (o_.on_step) o_.on_step(r_->time());
    int sig = o_.stop_requested ? o_.stop_requested() : 0;
    if (partitioned()) sig = int(comm_->max(double(sig))); // every rank stops at the same step
    if (sig) {
      rep_.status = RunStatus::interrupted;
      rep_.message = fmt::format("interrupted by signal {} at t = {:.6g} s (coarsest step {})", sig, r_->time(),
                                 r_->level(0).steps());
      break;
    }
  }
  progress.finish();
}

void RefinedRunner::finish() {
  const RefinedSimulation& r = *r_;
  rep_.wall_time_s = since(t_start_);
  rep_.sim_time_s = r.time();
  rep_.steps = r.level(0).steps();
  // Every rank's share summed (the phase times are this rank's, the step loop the slowest's).
  const std::size_t L = r.level_count();
  std::vector<double> v(5 * L, 0.0);
  for (std::size_t l = 0; l < L; ++l) {
    const Simulation& sim = r.level(l);
    const ParticleStore& s = sim.particles();
    for (std::size_t i = 0; i < s.size(); ++i) v[5 * l + (i < s.boundary_count() ? 1 : 0)] += s.is_ghost(i) ? 0 : 1;
    v[5 * l + 2] = double(sim.excluded());
    v[5 * l + 3] = sim.bytes_per_particle() * double(s.size());
    v[5 * l + 4] = double(sim.interactions());
  }
  if (partitioned()) {
    comm_->sum(v);
    rep_.step_loop_s = comm_->max(rep_.step_loop_s);
    report_ranks();
  }
  std::vector<double> particles(L);
  double bytes = 0;
  for (std::size_t l = 0; l < L; ++l) {
    const Simulation& sim = r.level(l);
    particles[l] = v[5 * l] + v[5 * l + 1];
    rep_.particles += std::size_t(particles[l]);
    rep_.fluid_particles += std::size_t(v[5 * l]);
    rep_.boundary_particles += std::size_t(v[5 * l + 1]);
    rep_.excluded += std::size_t(v[5 * l + 2]);
    bytes += v[5 * l + 3];
    rep_.neighbour_s += sim.phase_times().neighbour_search;
    rep_.forces_s += sim.phase_times().forces;
    rep_.integration_s += sim.phase_times().integration;
    rep_.interactions_per_s += v[5 * l + 4];
  }
  const OpenBoundaryCounters ob =
      partitioned() ? parallel::whole_clock(*comm_, r.level(0)).open_boundaries : r.level(0).open_boundaries().counters();
  rep_.open_boundaries = !r.level(0).open_boundaries().empty();
  rep_.particles_in = ob.particles_in;
  rep_.particles_out = ob.particles_out;
  rep_.particles_removed = ob.removed;
  rep_.bytes_per_particle = rep_.particles > 0 ? bytes / double(rep_.particles) : 0;
  // The coupling (interpolation, kinds, daughters) is the rest.
  rep_.other_s = std::max(0.0, rep_.step_loop_s - rep_.neighbour_s - rep_.forces_s - rep_.integration_s);
  rep_.interactions_per_s = rep_.step_loop_s > 0 ? rep_.interactions_per_s / rep_.step_loop_s : 0;
  rep_.particle_steps_per_s = rep_.step_loop_s > 0 ? double(r.particle_steps()) / rep_.step_loop_s : 0;
  rep_.steps_per_s = rep_.step_loop_s > 0 ? double(rep_.steps) / rep_.step_loop_s : 0;
  rep_.dt_last = r.level(0).last_dt();
  const double mass = r.fluid_mass(); // collective
  if (!out_) return;
  io::JsonSummary j = rep_.summary();
  report_levels(r, mass0_, mass, particles, j);
  j.write((fs::path(o_.output_dir) / "summary.json").string());
  info(fmt::format("{}: {} coarsest steps to t = {:.6g} s, {:.4g} particle-steps", status_name(rep_.status), rep_.steps,
                   r.time(), double(r.particle_steps())));
  if (rep_.status == RunStatus::interrupted)
    info(fmt::format("{}; checkpoint {}; continue with --resume", rep_.message, rep_.last_checkpoint));
}

// Every rank's particles (over the levels), time in the step loop, its part in communication and
// its traffic, for summary.json (collective).
void RefinedRunner::report_ranks() {
  const std::size_t P = std::size_t(comm_->size()), me = std::size_t(comm_->rank());
  constexpr std::size_t k = 6;
  std::vector<double> v(P * k, 0.0);
  for (std::size_t l = 0; l < r_->level_count(); ++l) {
    const ParticleStore& s = r_->level(l).particles();
    for (std::size_t i = 0; i < s.size(); ++i) v[me * k + (s.is_ghost(i) ? 1 : 0)] += 1;
  }
  const parallel::CommStats& cs = comm_->stats();
  v[me * k + 2] = std::max(0.0, step_s_ - cs.seconds);
  v[me * k + 3] = cs.seconds;
  v[me * k + 4] = double(cs.bytes);
  v[me * k + 5] = double(cs.messages);
  comm_->sum(v);
  for (std::size_t q = 0; q < P; ++q) {
    rep_.rank_owned.push_back(v[q * k]);
    rep_.rank_ghosts.push_back(v[q * k + 1]);
    rep_.rank_compute_s.push_back(v[q * k + 2]);
    rep_.rank_comm_s.push_back(v[q * k + 3]);
    rep_.rank_bytes.push_back(v[q * k + 4]);
    rep_.rank_messages.push_back(v[q * k + 5]);
  }
}

RunReport RefinedRunner::run() {
  start();
  rep_.setup_s = since(t_start_) - rep_.output_s;
  try {
    step_loop();
    if (rep_.status != RunStatus::unstable)
      checkpoint(rep_.status == RunStatus::interrupted ? "interrupted" : "end of run");
    if (out_) out_->flush();
  } catch (const io::OutputError& e) {
    rep_.status = RunStatus::output_failed;
    rep_.message = fmt::format("output failed at t = {:.6g} s: {}", r_->time(), e.what());
    if (out_) out_->log().error(rep_.message);
  }
  rep_.step_loop_s = step_s_;
  finish();
  return rep_;
}

} // namespace

RunReport run_refined_case(const CaseConfig& c, const RunOptions& o) { return RefinedRunner(c, o).run(); }

} // namespace froude
