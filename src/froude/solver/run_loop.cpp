#include "froude/solver/run_loop.hpp"

#include <fmt/format.h>
#include <omp.h>
#include <spdlog/logger.h>
#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_sinks.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>

#include "froude/gauges/gauges.hpp"
#include "froude/io/csv_series.hpp"
#include "froude/io/progress.hpp"
#include "froude/io/vtp_writer.hpp"
#include "froude/setup/case_builder.hpp"
#include "froude/solver/simulation.hpp"

namespace froude {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Everything a run writes, created only once the case has been built successfully.
class RunOutput {
public:
  RunOutput(const CaseConfig& c, const std::vector<std::unique_ptr<Gauge>>& gauges, const std::string& dir)
      : dir_(dir), pvd_((fs::path(dir) / "snapshots" / "particles.pvd").string()) {
    fs::create_directories(fs::path(dir) / "snapshots");
    fs::create_directories(fs::path(dir) / "gauges");
    // A rerun into the same folder must not leave files of the previous run behind.
    for (const char* sub : {"snapshots", "gauges"})
      for (const auto& e : fs::directory_iterator(fs::path(dir) / sub)) fs::remove_all(e.path());
    auto file_sink = std::make_shared<spdlog::sinks::basic_file_sink_mt>((fs::path(dir) / "run.log").string(), true);
    auto err_sink = std::make_shared<spdlog::sinks::stderr_sink_mt>();
    err_sink->set_pattern("%v");
    file_sink->set_pattern("[%Y-%m-%d %H:%M:%S] %v");
    log_ = std::make_shared<spdlog::logger>("froude", spdlog::sinks_init_list{file_sink, err_sink});
    log_->flush_on(spdlog::level::info);
    for (const auto& g : gauges)
      csv_.push_back(std::make_unique<io::CsvSeries>((fs::path(dir) / "gauges" / (g->name() + ".csv")).string(),
                                                     std::vector<std::string>{"time_s", g->column()}));
    (void)c;
  }
  spdlog::logger& log() { return *log_; }
  io::CsvSeries& csv(std::size_t i) { return *csv_[i]; }
  void snapshot(const Simulation& sim) {
    const std::string name = fmt::format("particles_{:05d}.vtp", count_++);
    io::write_vtp((fs::path(dir_) / "snapshots" / name).string(), sim.particles(), sim.pressures());
    pvd_.add(sim.time(), name);
  }
  void flush() {
    for (auto& c : csv_) c->flush();
  }

private:
  std::string dir_;
  io::PvdSeries pvd_;
  std::shared_ptr<spdlog::logger> log_;
  std::vector<std::unique_ptr<io::CsvSeries>> csv_;
  int count_ = 0;
};

} // namespace

io::JsonSummary RunReport::summary() const {
  io::JsonSummary j;
  j.set("status", status);
  j.set("particles", double(particles));
  j.set("fluid_particles", double(fluid_particles));
  j.set("boundary_particles", double(boundary_particles));
  j.set("steps", double(steps));
  j.set("sim_time_s", sim_time_s);
  j.set("wall_time_s", wall_time_s);
  j.set("step_loop_s", step_loop_s);
  j.set("setup_s", setup_s);
  j.set("output_s", output_s);
  j.set("particle_steps_per_s", particle_steps_per_s);
  j.set("steps_per_s", steps_per_s);
  j.set("interactions_per_s", interactions_per_s);
  j.set("bytes_per_particle", bytes_per_particle);
  j.set("neighbour_search_s", neighbour_s);
  j.set("forces_s", forces_s);
  j.set("integration_s", integration_s);
  j.set("other_s", other_s);
  j.set("excluded_particles", double(excluded));
  j.set("dt_clamped_steps", double(dt_clamped_steps));
  j.set("c0_mps", c0);
  j.set("h_m", h);
  j.set("last_dt_s", dt_last);
  j.set("threads", double(threads));
  return j;
}

RunReport run_case(const CaseConfig& c, const RunOptions& o) {
  const auto t_start = Clock::now();
  if (o.threads > 0) omp_set_num_threads(o.threads);
  BuiltCase built = build_case(c); // may throw InputError: nothing is written yet
  const PhysicsParams physics = built.physics;
  auto gauges = make_gauges(c, built);
  Simulation sim(physics, std::move(built.particles), built.domain);

  std::unique_ptr<RunOutput> out;
  if (o.write_output) out = std::make_unique<RunOutput>(c, gauges, o.output_dir);
  auto info = [&](const std::string& s) { if (out) out->log().info(s); };
  info(fmt::format("froude: case '{}' ({}), {}-D, dp = {} m, h = {:.6g} m, c0 = {:.4g} m/s", c.name, c.file, c.dim,
                   c.dp, physics.h, physics.eos.c0));
  info(fmt::format("particles: {} ({} fluid, {} boundary); end time {} s; threads {}", sim.particles().size(),
                   sim.particles().fluid_count(), sim.particles().boundary_count(), c.end_time, omp_get_max_threads()));

  std::vector<double> next_sample(gauges.size(), 0.0);
  double output_s = 0;
  auto sample_gauges = [&](bool force) {
    if (!out) return;
    const auto t0 = Clock::now();
    for (std::size_t i = 0; i < gauges.size(); ++i) {
      if (!force && sim.time() < next_sample[i]) continue;
      out->csv(i).row({sim.time(), gauges[i]->sample(sim)});
      const double iv = gauges[i]->interval();
      if (iv > 0) next_sample[i] = (std::floor(sim.time() / iv + 1e-9) + 1) * iv;
    }
    output_s += since(t0);
  };
  long next_snapshot = 1;
  auto snapshot_if_due = [&](bool force) {
    if (!out || c.output_interval <= 0) return;
    if (!force && sim.time() < double(next_snapshot) * c.output_interval) return;
    const auto t0 = Clock::now();
    out->snapshot(sim);
    out->flush();
    next_snapshot = long(std::floor(sim.time() / c.output_interval + 1e-9)) + 1;
    output_s += since(t0);
  };
  sample_gauges(true);
  snapshot_if_due(true);
  const double setup_s = since(t_start) - output_s;

  io::Progress progress(c.end_time, info);
  double step_loop_s = 0, particle_steps = 0;
  while (sim.time() < c.end_time && (o.max_steps < 0 || sim.steps() < o.max_steps)) {
    const double n = double(sim.particles().size());
    const auto t0 = Clock::now();
    sim.step();
    step_loop_s += since(t0);
    particle_steps += n;
    sample_gauges(false);
    snapshot_if_due(false);
    if (out) progress.update(sim.time(), long(sim.steps()));
  }
  progress.finish();
  if (out) {
    const auto t0 = Clock::now();
    out->flush();
    output_s += since(t0);
  }

  RunReport r;
  r.status = "finished";
  r.particles = sim.particles().size();
  r.fluid_particles = sim.particles().fluid_count();
  r.boundary_particles = sim.particles().boundary_count();
  r.steps = sim.steps();
  r.sim_time_s = sim.time();
  r.step_loop_s = step_loop_s;
  r.setup_s = setup_s;
  r.output_s = output_s;
  r.particle_steps_per_s = step_loop_s > 0 ? particle_steps / step_loop_s : 0;
  r.steps_per_s = step_loop_s > 0 ? double(sim.steps()) / step_loop_s : 0;
  r.interactions_per_s = step_loop_s > 0 ? double(sim.interactions()) / step_loop_s : 0;
  r.bytes_per_particle = sim.bytes_per_particle();
  const PhaseTimes& ph = sim.phase_times();
  r.neighbour_s = ph.neighbour_search;
  r.forces_s = ph.forces;
  r.integration_s = ph.integration;
  r.other_s = std::max(0.0, step_loop_s - ph.neighbour_search - ph.forces - ph.integration);
  r.excluded = sim.excluded();
  r.dt_clamped_steps = sim.dt_clamped_steps();
  r.c0 = physics.eos.c0;
  r.h = physics.h;
  r.dt_last = sim.last_dt();
  r.threads = omp_get_max_threads();
  r.wall_time_s = since(t_start);
  if (out) {
    r.summary().write((fs::path(o.output_dir) / "summary.json").string());
    info(fmt::format("finished: {} steps to t = {:.6g} s in {:.1f} s ({:.3g} particle-steps/s), {} excluded",
                     r.steps, r.sim_time_s, r.wall_time_s, r.particle_steps_per_s, r.excluded));
  }
  return r;
}

} // namespace froude
