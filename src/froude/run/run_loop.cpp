#include "froude/run/run_loop.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>

#include "froude/gauges/gauges.hpp"
#include "froude/io/output_error.hpp"
#include "froude/io/progress.hpp"
#include "froude/parallel/partitioned_simulation.hpp"
#include "froude/parallel/serial_comm.hpp"
#include "froude/run/across_ranks.hpp"
#include "froude/run/continued_start.hpp"
#include "froude/run/partitioned_checkpoint.hpp"
#include "froude/run/refined_run.hpp"
#include "froude/solver/body_loads.hpp"
#include "froude/run/time_series.hpp"
#include "froude/setup/case_builder.hpp"
#include "froude/io/input_error.hpp"
#include "froude/run/run_output.hpp"
#include "froude/solver/simulation.hpp"

namespace froude {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// The next multiple of `interval` strictly after t (the tolerance keeps t = k * interval, reached
// up to rounding, from being scheduled twice).
double next_multiple(double t, double interval) { return (std::floor(t / interval + 1e-9) + 1) * interval; }

// One run of a case: the simulation, its output and the schedules that drive them.
class Runner {
public:
  Runner(const CaseConfig& c, const RunOptions& o) : c_(c), o_(o) {}
  RunReport run();

private:
  void start();       // builds or restores the simulation; may throw InputError
  void open_output(); // may throw io::OutputError
  void step_loop();
  void sample_gauges(bool force);
  std::vector<CsvFile> csv_files() const;
  void snapshot_if_due(bool force);
  void checkpoint_if_due();
  void write_checkpoint(const char* why);
  void on_output_error(const io::OutputError& e);
  void on_instability();
  void finish_report();
  void info(const std::string& s) { if (out_) out_->log().info(s); }
  void warn(const std::string& s) { if (out_) out_->log().warn(s); }
  // The simulation of this rank (its sub-domain in a partitioned run; rebuilt when the cuts move).
  Simulation& sim() { return part_ ? part_->sim() : *sim_; }
  bool partitioned() const { return comm_->size() > 1; }
  void start_partitioned(const BuiltCase& built, std::optional<LoadedCheckpoint>& ck,
                         std::optional<ContinuedStart>& continued);
  void write_snapshot();
  void gather_instability();
  void report_ranks();

  const CaseConfig& c_;
  const RunOptions& o_;
  Clock::time_point t_start_ = Clock::now();
  PhysicsParams physics_;
  std::vector<std::unique_ptr<Gauge>> gauges_;
  BodySystemSpec bodies_;
  std::unique_ptr<Simulation> sim_;
  parallel::SerialComm serial_;
  parallel::Comm* comm_ = &serial_;
  std::unique_ptr<parallel::PartitionedSimulation> part_;
  std::int64_t snapshots_ = 0; // snapshots written (their files' index)
  std::unique_ptr<RunOutput> out_;
  std::unique_ptr<CheckpointFolder> checkpoints_;
  RunSchedule schedule_;
  std::vector<std::string> warnings_; // found before the log existed
  std::vector<std::string> notes_;    // the same, for information (mesh obstacles' particle sets)
  double checkpoint_every_ = 0;
  double next_checkpoint_ = 0;
  std::int64_t checkpoint_step_ = -1; // step of the last checkpoint written or resumed from
  Clock::time_point checkpoint_wall_ = Clock::now();
  double output_s_ = 0, step_loop_s_ = 0, particle_steps_ = 0, setup_s_ = 0;
  std::int64_t loop_steps_ = 0; // steps taken by this run (not counting those before a resume)
  RunReport r_;
};

std::vector<CsvFile> Runner::csv_files() const {
  std::vector<CsvFile> f = gauge_files(gauges_);
  for (CsvFile& b : body_files(bodies_)) f.push_back(std::move(b));
  return f;
}

void Runner::start() {
  if (o_.threads > 0) omp_set_num_threads(o_.threads);
  if (o_.comm) comm_ = o_.comm;
  BuiltCase built = build_case(c_); // may throw InputError: nothing is written yet
  physics_ = built.physics;
  gauges_ = make_gauges(c_.gauges, {c_.dp, built.fluid.x_min, built.fluid.z_floor, built.fluid.height(), built.domain.hi[2]});
  checkpoint_every_ = o_.checkpoint_every >= 0 ? o_.checkpoint_every : c_.checkpoints.every;
  std::vector<std::string> warnings;
  std::optional<LoadedCheckpoint> loaded;
  if (o_.write_output) {
    checkpoints_ = std::make_unique<CheckpointFolder>((fs::path(o_.output_dir) / "checkpoints").string(),
                                                      c_.checkpoints.keep);
    if (o_.resume) {
      loaded = load_newest_checkpoint(*checkpoints_, *comm_, warnings);
      if (loaded) check_same_case(o_.source, loaded->data); // may throw InputError: nothing is changed yet
      else if (c_.continue_from.empty())
        warnings.push_back(fmt::format("no valid checkpoint in {}: starting from t = 0", checkpoints_->dir()));
    }
  }
  std::optional<ContinuedStart> continued; // continue_from: the other run's flow (not on a resume)
  if (!loaded && !c_.continue_from.empty()) {
    continued = start_continued_flow(c_, built.particles, *comm_, warnings); // may throw InputError
    notes_.push_back(continued->note);
  }
  bodies_ = built.bodies;
  const BodySystemSpec* bodies = bodies_.bodies.empty() ? nullptr : &bodies_;
  if (partitioned()) {
    start_partitioned(built, loaded, continued);
  } else if (continued) {
    ContinuedFlow& f = continued->flow;
    sim_ = std::make_unique<Simulation>(physics_, std::move(f.particles), built.domain, f.clock, VerletHistory{},
                                        built.open_boundaries, bodies);
    schedule_.next_sample.assign(csv_files().size(), 0.0);
  } else if (loaded) {
    CheckpointData* ck = &loaded->data;
    sim_ = std::make_unique<Simulation>(physics_, std::move(ck->particles), built.domain, ck->clock,
                                        std::move(ck->history), built.open_boundaries, bodies, ck->body_state);
    schedule_ = ck->schedule;
    checkpoint_step_ = ck->clock.steps;
    r_.resumed_from_s = ck->clock.time;
    r_.last_checkpoint = ck->path;
  } else {
    sim_ = std::make_unique<Simulation>(physics_, std::move(built.particles), built.domain, built.open_boundaries,
                                        bodies);
    schedule_.next_sample.assign(csv_files().size(), 0.0);
  }
  snapshots_ = std::int64_t(schedule_.snapshot_files.size());
  warnings_ = std::move(warnings);
  for (const auto& m : built.mesh_reports) notes_.push_back(describe(m));
}

// Every rank builds the case (or reads its share of a checkpoint) and keeps its slab.
void Runner::start_partitioned(const BuiltCase& built, std::optional<LoadedCheckpoint>& ck,
                               std::optional<ContinuedStart>& continued) {
  using parallel::PartitionedSimulation;
  const BodySystemSpec* bodies = bodies_.bodies.empty() ? nullptr : &bodies_;
  try {
    if (continued) {
      // A share: the bodies' particles joined on rank 0 and go to their slabs with the rest.
      const parallel::RunState state{continued->flow.clock, {}, {}};
      const ParticleStore& mine = continued->flow.particles;
      part_ = continued->share
                  ? std::make_unique<PartitionedSimulation>(PartitionedSimulation::from_parts(
                        *comm_, physics_, mine, built.domain, bodies, built.open_boundaries, state))
                  : std::make_unique<PartitionedSimulation>(*comm_, physics_, mine, built.domain, bodies,
                                                            built.open_boundaries, state);
    } else if (ck) {
      const parallel::RunState state{ck->data.clock, ck->data.history, ck->data.body_state};
      part_ = ck->share ? std::make_unique<PartitionedSimulation>(PartitionedSimulation::from_parts(
                              *comm_, physics_, ck->data.particles, built.domain, bodies, built.open_boundaries, state))
                        : std::make_unique<PartitionedSimulation>(*comm_, physics_, ck->data.particles, built.domain,
                                                                  bodies, built.open_boundaries, state);
    } else {
      part_ = std::make_unique<PartitionedSimulation>(*comm_, physics_, built.particles, built.domain, bodies,
                                                      built.open_boundaries);
    }
  } catch (const std::invalid_argument& e) {
    throw InputError(fmt::format("{}: cannot run on {} ranks: {}", c_.file, comm_->size(), e.what()));
  }
  if (ck) {
    schedule_ = ck->data.schedule;
    checkpoint_step_ = ck->data.clock.steps;
    r_.resumed_from_s = ck->data.clock.time;
    r_.last_checkpoint = ck->data.path;
  } else {
    schedule_.next_sample.assign(csv_files().size(), 0.0);
  }
}

void Runner::open_output() {
  const bool resumed = r_.resumed_from_s >= 0;
  if (o_.write_output && comm_->rank() == 0)
    out_ = resumed ? std::make_unique<RunOutput>(o_.output_dir, csv_files(), schedule_)
                   : std::make_unique<RunOutput>(o_.output_dir, csv_files());
  // The other ranks write into the folder only once rank 0 has made (or cut back) it.
  if (partitioned()) agree_on_output(*comm_, [] {});
  for (const auto& w : warnings_) warn("warning: " + w);
  info(fmt::format("froude: case '{}' ({}), {}-D, dp = {} m, h = {:.6g} m, c0 = {:.4g} m/s", c_.name, c_.file, c_.dim,
                   c_.dp, physics_.h, physics_.eos.c0));
  const ParticleStore& ps = sim().particles();
  double counts[2] = {0, 0}; // fluid, walls owned here
  for (std::size_t i = 0; i < ps.size(); ++i) counts[i < ps.boundary_count() ? 1 : 0] += ps.is_ghost(i) ? 0 : 1;
  comm_->sum(counts);
  info(fmt::format("particles: {} ({} fluid, {} boundary); end time {} s; threads {}", counts[0] + counts[1],
                   counts[0], counts[1], c_.end_time, omp_get_max_threads()));
  if (partitioned())
    info(fmt::format("ranks: {}, slabs of cell columns along x cut at {}", comm_->size(),
                     fmt::join(part_->slabs().cut, ", ")));
  for (const auto& n : notes_) info(n);
  if (resumed)
    info(fmt::format("resumed from {} (t = {:.6g} s, step {})", r_.last_checkpoint, sim().time(), sim().steps()));
  if (checkpoint_every_ > 0) next_checkpoint_ = next_multiple(sim().time(), checkpoint_every_);
  if (!resumed) {
    sample_gauges(true);
    snapshot_if_due(true);
  }
  setup_s_ = since(t_start_) - output_s_;
}

void Runner::sample_gauges(bool force) {
  if (!out_ && !(partitioned() && o_.write_output)) return; // every rank takes part in a partitioned sample
  const auto t0 = Clock::now();
  const Simulation& sim = this->sim();
  for (std::size_t i = 0; i < gauges_.size(); ++i) {
    if (!force && sim.time() < schedule_.next_sample[i]) continue;
    const double v = part_ ? sample_across_ranks(*gauges_[i], *part_) : gauges_[i]->sample(sim);
    if (out_) out_->csv(i).row({sim.time(), v});
    const double iv = gauges_[i]->interval();
    if (iv > 0) schedule_.next_sample[i] = next_multiple(sim.time(), iv);
  }
  // Bodies, then the joints named in the case, then the loads, after the gauges.
  const std::size_t k = gauges_.size();
  if (sim.bodies() && (force || sim.time() >= schedule_.next_sample[k])) {
    // The bodies' motion and the joints are the same on every rank; rank 0 writes them.
    const auto rows = body_rows(sim, bodies_, [&](std::size_t b) {
      return part_ ? body_loads_across_ranks(*part_, b) : body_loads(sim, b);
    });
    for (std::size_t i = 0; out_ && i < rows.size(); ++i) out_->csv(k + i).row(rows[i]);
    const double iv = bodies_.output_interval;
    const double next = iv > 0 ? next_multiple(sim.time(), iv) : 0.0;
    for (std::size_t i = k; i < schedule_.next_sample.size(); ++i) schedule_.next_sample[i] = next;
  }
  output_s_ += since(t0);
}

void Runner::snapshot_if_due(bool force) {
  if (!o_.write_output || c_.output_interval <= 0) return;
  if (!force && sim().time() < double(schedule_.next_snapshot) * c_.output_interval) return;
  const auto t0 = Clock::now();
  write_snapshot();
  schedule_.next_snapshot = std::int64_t(std::floor(sim().time() / c_.output_interval + 1e-9)) + 1;
  output_s_ += since(t0);
}

// One snapshot: a .vtp, or in a partitioned run one piece per rank and the .pvtp that joins them.
void Runner::write_snapshot() {
  SnapshotOptions so = snapshot_options(c_);
  if (!part_) {
    out_->snapshot(*sim_, so);
    out_->flush();
  } else {
    so.owned_only = true;
    agree_on_output(*comm_, [&] {
      write_snapshot_file(snapshot_path(o_.output_dir, snapshot_piece_name(snapshots_, comm_->rank())), sim(), so);
    });
    agree_on_output(*comm_, [&] {
      if (!out_) return;
      out_->add_pieces(sim().time(), snapshots_, comm_->size());
      out_->flush();
    });
  }
  ++snapshots_;
}

void Runner::write_checkpoint(const char* why) {
  if (!checkpoints_ || checkpoint_step_ == sim().steps()) return;
  const auto t0 = Clock::now();
  if (out_) out_->record(schedule_); // rank 0's schedule is the run's (the CSVs are its files)
  r_.last_checkpoint = part_ ? write_partitioned_checkpoint(*checkpoints_, *part_, o_.source, schedule_)
                             : checkpoints_->write(o_.source, *sim_, schedule_);
  checkpoint_step_ = sim().steps();
  checkpoint_wall_ = Clock::now();
  output_s_ += since(t0);
  info(fmt::format("checkpoint ({}): {} at t = {:.6g} s, step {}", why, r_.last_checkpoint, sim().time(), sim().steps()));
}

void Runner::checkpoint_if_due() {
  if (checkpoint_every_ > 0 && sim().time() >= next_checkpoint_) {
    write_checkpoint("interval");
    next_checkpoint_ = next_multiple(sim().time(), checkpoint_every_);
  }
  const double wall_min = c_.checkpoints.every_wall_minutes;
  bool due = wall_min > 0 && since(checkpoint_wall_) >= 60.0 * wall_min;
  if (partitioned() && wall_min > 0) due = comm_->max(due ? 1.0 : 0.0) > 0; // clocks differ: rank decisions must not
  if (due) write_checkpoint("wall clock");
}

void Runner::step_loop() {
  io::Progress progress(c_.end_time, [this](const std::string& s) { info(s); }, 10.0, sim().time(),
                        long(sim().steps()), !o_.on_step && comm_->rank() == 0);
  while (sim().time() < c_.end_time && (o_.max_steps < 0 || sim().steps() < o_.max_steps) && !sim().instability()) {
    const double n = double(sim().owned_count()); // on the device without a copy of its state
    const auto t0 = Clock::now();
    if (part_) part_->step();
    else sim_->step();
    step_loop_s_ += since(t0);
    if (sim().instability()) break;
    particle_steps_ += n;
    ++loop_steps_;
    sample_gauges(false);
    snapshot_if_due(false);
    checkpoint_if_due();
    if (out_) progress.update(sim().time(), long(sim().steps()));
    if (o_.on_step) o_.on_step(sim().time());
    int sig = o_.stop_requested ? o_.stop_requested() : 0;
    if (partitioned()) sig = int(comm_->max(double(sig))); // every rank stops at the same step
    if (sig) {
      r_.status = RunStatus::interrupted;
      r_.message = fmt::format("interrupted by signal {} at t = {:.6g} s (step {})", sig, sim().time(), sim().steps());
      break;
    }
  }
  progress.finish();
}

// Which rank found the instability: its message is the run's (collective).
void Runner::gather_instability() {
  r_.message = message_of_finder(*comm_, sim().instability()->what != Instability::elsewhere, r_.message);
}

void Runner::on_instability() {
  const Instability& u = *sim().instability();
  r_.status = RunStatus::unstable;
  r_.message = fmt::format("unstable at step {} (t = {:.6g} s): {} at particle id {}, position ({:.6g}, {:.6g}, {:.6g}) m: {}",
                           u.step, u.time, u.what, u.id, u.position[0], u.position[1], u.position[2], u.detail);
  if (partitioned()) gather_instability();
  if (!out_) return;
  out_->log().error(r_.message);
  if (u.what == Instability::elsewhere) return; // the particle is on another rank: no neighbourhood snapshot here
  try {
    const std::string path = out_->write_neighbourhood(sim(), u, 3.0 * physics_.support());
    info(fmt::format("the particles within {:.4g} m are in {}; the last checkpoint is {}", 3.0 * physics_.support(),
                     path, r_.last_checkpoint.empty() ? "none" : r_.last_checkpoint));
  } catch (const io::OutputError& e) {
    out_->log().error(fmt::format("could not write the neighbourhood snapshot: {}", e.what()));
  }
}

void Runner::on_output_error(const io::OutputError& e) {
  r_.status = RunStatus::output_failed;
  r_.message = fmt::format("output failed at t = {:.6g} s (step {}): {}", sim().time(), sim().steps(), e.what());
  if (out_) out_->log().error(r_.message);
  if (!e.no_space() || !checkpoints_) return; // (a partitioned run's ranks all get here: the error was agreed)
  try {
    write_checkpoint("disk full");
  } catch (const io::OutputError& e2) {
    if (out_) out_->log().error(fmt::format("no checkpoint could be written either: {}; the last one is {}", e2.what(),
                                  r_.last_checkpoint.empty() ? "none" : r_.last_checkpoint));
  }
}

// The whole run's counts and every rank's load (collective).
void Runner::report_ranks() {
  const ParticleStore& ps = sim().particles();
  double n[4] = {0, 0, particle_steps_, 0}; // fluid, walls, particle-steps, excluded
  for (std::size_t i = 0; i < ps.size(); ++i) n[i < ps.boundary_count() ? 1 : 0] += ps.is_ghost(i) ? 0 : 1;
  n[3] = double(sim().excluded());
  comm_->sum(n);
  r_.fluid_particles = std::size_t(n[0]);
  r_.boundary_particles = std::size_t(n[1]);
  r_.particles = r_.fluid_particles + r_.boundary_particles;
  r_.excluded = std::size_t(n[3]);
  const double loop = comm_->max(step_loop_s_); // the slowest rank's time is the run's
  r_.particle_steps_per_s = loop > 0 ? n[2] / loop : 0;
  const SimulationClock whole = part_->global_clock();
  r_.interactions_per_s = loop > 0 ? double(whole.interactions) / loop : 0;
  r_.particles_in = whole.open_boundaries.particles_in;
  r_.particles_out = whole.open_boundaries.particles_out;
  r_.particles_removed = whole.open_boundaries.removed;
  r_.ranks = comm_->size();
  r_.rebalances = part_->rebalances();
  for (const parallel::RankLoad& l : part_->loads()) {
    r_.rank_owned.push_back(l.owned);
    r_.rank_ghosts.push_back(l.ghosts);
    r_.rank_compute_s.push_back(l.compute_s);
    r_.rank_comm_s.push_back(l.comm_s);
    r_.rank_bytes.push_back(l.halo_bytes);
    r_.rank_messages.push_back(l.messages);
  }
}

void Runner::finish_report() {
  const Simulation& sim = this->sim();
  r_.particles = sim.particles().size();
  r_.fluid_particles = sim.particles().fluid_count();
  r_.boundary_particles = sim.particles().boundary_count();
  r_.steps = sim.steps();
  r_.sim_time_s = sim.time();
  r_.step_loop_s = step_loop_s_;
  r_.setup_s = setup_s_;
  r_.output_s = output_s_;
  r_.particle_steps_per_s = step_loop_s_ > 0 ? particle_steps_ / step_loop_s_ : 0;
  r_.steps_per_s = step_loop_s_ > 0 ? double(loop_steps_) / step_loop_s_ : 0;
  r_.interactions_per_s = step_loop_s_ > 0 ? double(sim.interactions()) / step_loop_s_ : 0;
  r_.bytes_per_particle = sim.bytes_per_particle();
  r_.lane_use = sim.lane_use();
  const PhaseTimes& ph = sim.phase_times();
  r_.neighbour_s = ph.neighbour_search;
  r_.forces_s = ph.forces;
  r_.integration_s = ph.integration;
  r_.other_s = std::max(0.0, step_loop_s_ - ph.neighbour_search - ph.forces - ph.integration);
  r_.excluded = sim.excluded();
  r_.open_boundaries = !sim.open_boundaries().empty();
  r_.particles_in = sim.open_boundaries().counters().particles_in;
  r_.particles_out = sim.open_boundaries().counters().particles_out;
  r_.particles_removed = sim.open_boundaries().counters().removed;
  r_.dt_clamped_steps = sim.dt_clamped_steps();
  r_.c0 = physics_.eos.c0;
  r_.h = physics_.h;
  r_.dt_last = sim.last_dt();
  r_.threads = omp_get_max_threads();
  r_.instruction_set = sim.instruction_set();
  r_.backend = sim.backend_name();
  r_.device = sim.device_name();
  r_.host_copies = double(sim.host_copies());
  r_.wall_time_s = since(t_start_);
  if (partitioned()) report_ranks();
}

RunReport Runner::run() {
  start();
  try {
    open_output();
    if (sim().instability()) {
      on_instability();
    } else {
      step_loop();
      if (sim().instability()) on_instability();
      else write_checkpoint(r_.status == RunStatus::interrupted ? "interrupted" : "end of run");
    }
    if (out_) out_->flush();
  } catch (const io::OutputError& e) {
    on_output_error(e);
  }
  finish_report();
  if (!out_) return r_;
  try {
    r_.summary().write((fs::path(o_.output_dir) / "summary.json").string());
  } catch (const io::OutputError& e) {
    out_->log().error(fmt::format("summary.json not written: {}", e.what()));
  }
  if (r_.open_boundaries)
    info(fmt::format("open boundaries: {} particles in, {} out, {} removed; {} alive", r_.particles_in,
                     r_.particles_out, r_.particles_removed, r_.particles));
  if (r_.status == RunStatus::finished)
    info(fmt::format("finished: {} steps to t = {:.6g} s in {:.1f} s ({:.3g} particle-steps/s), {} excluded", r_.steps,
                     r_.sim_time_s, r_.wall_time_s, r_.particle_steps_per_s, r_.excluded));
  else if (r_.status == RunStatus::interrupted)
    info(fmt::format("{}; checkpoint {}; continue with --resume", r_.message, r_.last_checkpoint));
  return r_;
}

} // namespace

RunReport run_case(const CaseConfig& c, const RunOptions& o) {
  if (!c.refinement.empty()) return run_refined_case(c, o); // the levels' own loop (run/refined_run.hpp)
  return Runner(c, o).run();
}

} // namespace froude
