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
#include "froude/levels/refined_gauges.hpp"
#include "froude/levels/refined_simulation.hpp"
#include "froude/run/refined_checkpoint.hpp"
#include "froude/run/run_output.hpp"
#include "froude/run/time_series.hpp"

namespace froude {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
double next_multiple(double t, double interval) { return (std::floor(t / interval + 1e-9) + 1) * interval; }

void refuse(const CaseConfig& c, const RunOptions& o) {
  auto no = [&](const char* what) {
    throw InputError(fmt::format("{}: key 'refinement': a refined run does not take {} yet", c.file, what));
  };
  if (o.comm && o.comm->size() > 1) no("several ranks");
  if (!c.continue_from.empty()) no("a continued flow (key 'continue_from')");
}

void report_levels(const RefinedSimulation& r, double mass0, io::JsonSummary& j) {
  j.set("levels", double(r.level_count()));
  j.set("particle_steps", double(r.particle_steps()));
  j.set("fluid_mass_start_kg", mass0);
  j.set("fluid_mass_end_kg", r.fluid_mass());
  for (std::size_t l = 0; l < r.level_count(); ++l) {
    const Simulation& s = r.level(l);
    const std::string p = fmt::format("level{}_", l);
    j.set(p + "dp", s.params().dp);
    j.set(p + "h", s.params().h);
    j.set(p + "particles", double(s.particles().size()));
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

// One refined run: the levels, their output and the schedules that drive them.
class RefinedRunner {
public:
  RefinedRunner(const CaseConfig& c, const RunOptions& o) : c_(c), o_(o) {}
  RunReport run();

private:
  void start(); // may throw InputError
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
  Clock::time_point t_start_ = Clock::now();
  BuiltLevels built_;
  std::vector<std::unique_ptr<Gauge>> gauges_;
  BodySystemSpec bodies_; // on the finest level (level_builder.hpp)
  std::vector<CsvFile> files_;
  std::optional<RefinedSimulation> r_;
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
  refuse(c_, o_);
  if (o_.threads > 0) omp_set_num_threads(o_.threads);
  built_ = build_levels(c_); // may throw InputError: nothing is written yet
  const FluidExtent& fluid = built_.levels[0].fluid;
  gauges_ = make_gauges(c_.gauges, {c_.dp, fluid.x_min, fluid.z_floor, fluid.height(), built_.levels[0].domain.hi[2]});
  bodies_ = built_.levels.back().bodies;
  files_ = gauge_files(gauges_);
  for (CsvFile& f : body_files(bodies_)) files_.push_back(std::move(f));
  checkpoint_every_ = o_.checkpoint_every >= 0 ? o_.checkpoint_every : c_.checkpoints.every;
  std::optional<RefinedCheckpoint> ck;
  if (o_.write_output) {
    folder_ = std::make_unique<CheckpointFolder>((fs::path(o_.output_dir) / "checkpoints").string(), c_.checkpoints.keep);
    if (o_.resume) {
      ck = load_newest_refined_checkpoint(*folder_, warnings_);
      if (ck) check_same_case(o_.source, ck->run); // may throw InputError: nothing is changed yet
      else warnings_.push_back(fmt::format("no valid checkpoint in {}: starting from t = 0", folder_->dir()));
    }
  }
  if (ck) {
    std::vector<LevelStart> starts;
    for (CheckpointData& d : ck->levels)
      starts.push_back({std::move(d.particles), d.clock, std::move(d.history), std::move(d.body_state)});
    r_.emplace(make_refined_simulation(built_, std::move(starts), ck->state));
    schedule_ = ck->run.schedule;
    snapshots_ = std::int64_t(schedule_.snapshot_files.size() / r_->level_count());
    mass0_ = ck->fluid_mass_start;
    checkpoint_step_ = r_->level(0).steps();
    rep_.resumed_from_s = r_->time();
    rep_.last_checkpoint = ck->run.path;
    out_ = std::make_unique<RunOutput>(o_.output_dir, files_, schedule_);
  } else {
    r_.emplace(make_refined_simulation(built_));
    mass0_ = r_->fluid_mass();
    schedule_.next_sample.assign(files_.size(), 0.0);
    if (o_.write_output) out_ = std::make_unique<RunOutput>(o_.output_dir, files_);
  }
  for (const std::string& w : warnings_) if (out_) out_->log().warn(w);
  for (std::size_t l = 0; l < r_->level_count(); ++l)
    info(fmt::format("level {}: dp {:.6g} m, {} particles", l, r_->level(l).params().dp, r_->level(l).particles().size()));
  if (ck) info(fmt::format("resumed from {} (t = {:.6g} s, coarsest step {})", ck->run.path, r_->time(), checkpoint_step_));
  if (checkpoint_every_ > 0) next_checkpoint_ = next_multiple(r_->time(), checkpoint_every_);
  rep_.threads = omp_get_max_threads();
  rep_.c0 = double(r_->level(0).params().eos.c0);
  rep_.h = r_->level(r_->level_count() - 1).params().h;
  if (!ck) {
    sample(true);
    snapshot_if_due(true);
  }
}

// Gauges on the finest level covering them; the bodies' series, joints and loads after them.
void RefinedRunner::sample(bool force) {
  if (!out_) return;
  const auto t0 = Clock::now();
  const double t = r_->time();
  for (std::size_t i = 0; i < gauges_.size(); ++i) {
    if (!force && t < schedule_.next_sample[i]) continue;
    out_->csv(i).row({t, sample_refined(*gauges_[i], *r_)});
    const double iv = gauges_[i]->interval();
    if (iv > 0) schedule_.next_sample[i] = next_multiple(t, iv);
  }
  const Simulation& finest = r_->level(r_->level_count() - 1);
  const std::size_t k = gauges_.size();
  if (finest.bodies() && (force || t >= schedule_.next_sample[k])) {
    const auto rows = body_rows(finest, bodies_, [&](std::size_t b) { return body_loads(finest, b); });
    for (std::size_t i = 0; i < rows.size(); ++i) out_->csv(k + i).row(rows[i]);
    const double iv = bodies_.output_interval, next = iv > 0 ? next_multiple(t, iv) : 0.0;
    for (std::size_t i = k; i < schedule_.next_sample.size(); ++i) schedule_.next_sample[i] = next;
  }
  rep_.output_s += since(t0);
}

// Every level's snapshot at an output time, as the parts of one entry of the series.
void RefinedRunner::snapshot_if_due(bool force) {
  if (!out_ || c_.output_interval <= 0) return;
  if (!force && r_->time() < double(schedule_.next_snapshot) * c_.output_interval) return;
  const auto t0 = Clock::now();
  SnapshotOptions so = snapshot_options(c_);
  for (std::size_t l = 0; l < r_->level_count(); ++l) {
    so.level = int(l);
    const std::string name = fmt::format("particles_{:05d}_level{}.vtp", snapshots_, l);
    write_snapshot_file(snapshot_path(o_.output_dir, name), r_->level(l), so);
    out_->add_snapshot(r_->time(), name, int(l));
  }
  ++snapshots_;
  out_->flush();
  schedule_.next_snapshot = std::int64_t(std::floor(r_->time() / c_.output_interval + 1e-9)) + 1;
  rep_.output_s += since(t0);
}

void RefinedRunner::checkpoint(const char* why) {
  if (!folder_ || checkpoint_step_ == r_->level(0).steps()) return;
  const auto t0 = Clock::now();
  out_->record(schedule_);
  rep_.last_checkpoint = write_refined_checkpoint(*folder_, o_.source, *r_, schedule_, mass0_);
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
  if (wall_min > 0 && since(checkpoint_wall_) >= 60.0 * wall_min) checkpoint("wall clock");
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
                        long(r_->level(0).steps()), !o_.on_step);
  while (r_->time() < c_.end_time - 1e-12 && (o_.max_steps < 0 || r_->level(0).steps() < o_.max_steps)) {
    const auto t0 = Clock::now();
    r_->step();
    step_s_ += since(t0);
    if (r_->instability()) {
      const Instability& u = *r_->instability();
      rep_.status = RunStatus::unstable;
      rep_.message = fmt::format("{} at t = {:.6g} s (particle id {} at ({:.6g}, {:.6g}, {:.6g}) m): {}", u.what, u.time,
                                 u.id, u.position[0], u.position[1], u.position[2], u.detail);
      if (out_) out_->log().error(rep_.message);
      break;
    }
    report_held_boxes();
    sample(false);
    snapshot_if_due(false);
    checkpoint_if_due();
    if (out_) progress.update(r_->time(), long(r_->level(0).steps()));
    if (o_.on_step) o_.on_step(r_->time());
    if (const int sig = o_.stop_requested ? o_.stop_requested() : 0) {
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
  double bytes = 0;
  for (std::size_t l = 0; l < r.level_count(); ++l) {
    const Simulation& sim = r.level(l);
    const ParticleStore& s = sim.particles();
    rep_.particles += s.size();
    rep_.fluid_particles += s.fluid_count();
    rep_.boundary_particles += s.boundary_count();
    rep_.excluded += sim.excluded();
    bytes += sim.bytes_per_particle() * double(s.size());
    rep_.neighbour_s += sim.phase_times().neighbour_search;
    rep_.forces_s += sim.phase_times().forces;
    rep_.integration_s += sim.phase_times().integration;
    rep_.interactions_per_s += double(sim.interactions());
  }
  const auto& ob = r.level(0).open_boundaries();
  rep_.open_boundaries = !ob.empty();
  rep_.particles_in = ob.counters().particles_in;
  rep_.particles_out = ob.counters().particles_out;
  rep_.particles_removed = ob.counters().removed;
  rep_.bytes_per_particle = rep_.particles > 0 ? bytes / double(rep_.particles) : 0;
  // The coupling (interpolation, kinds, daughters) is the rest.
  rep_.other_s = std::max(0.0, rep_.step_loop_s - rep_.neighbour_s - rep_.forces_s - rep_.integration_s);
  rep_.interactions_per_s = rep_.step_loop_s > 0 ? rep_.interactions_per_s / rep_.step_loop_s : 0;
  rep_.particle_steps_per_s = rep_.step_loop_s > 0 ? double(r.particle_steps()) / rep_.step_loop_s : 0;
  rep_.steps_per_s = rep_.step_loop_s > 0 ? double(rep_.steps) / rep_.step_loop_s : 0;
  rep_.dt_last = r.level(0).last_dt();
  if (!out_) return;
  io::JsonSummary j = rep_.summary();
  report_levels(r, mass0_, j);
  j.write((fs::path(o_.output_dir) / "summary.json").string());
  info(fmt::format("{}: {} coarsest steps to t = {:.6g} s, {:.4g} particle-steps", status_name(rep_.status), rep_.steps,
                   r.time(), double(r.particle_steps())));
  if (rep_.status == RunStatus::interrupted)
    info(fmt::format("{}; checkpoint {}; continue with --resume", rep_.message, rep_.last_checkpoint));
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
