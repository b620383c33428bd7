#include "froude/run/refined_run.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>

#include "froude/io/input_error.hpp"
#include "froude/io/output_error.hpp"
#include "froude/io/progress.hpp"
#include "froude/levels/refined_gauges.hpp"
#include "froude/levels/refined_simulation.hpp"
#include "froude/run/run_output.hpp"

namespace froude {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

void refuse(const CaseConfig& c, const RunOptions& o) {
  auto no = [&](const char* what) {
    throw InputError(fmt::format("{}: key 'refinement': a refined run does not take {} yet", c.file, what));
  };
  if (o.resume) no("--resume (no checkpoints are written)");
  if (o.comm && o.comm->size() > 1) no("several ranks");
  if (!c.continue_from.empty()) no("a continued flow (key 'continue_from')");
}

// Every level's snapshot at the current time, as the parts of one entry of the series.
void write_levels(const RefinedSimulation& r, const CaseConfig& c, const std::string& dir, io::PvdSeries& pvd,
                  std::int64_t k) {
  SnapshotOptions so = snapshot_options(c);
  for (std::size_t l = 0; l < r.level_count(); ++l) {
    so.level = int(l);
    const std::string name = fmt::format("particles_{:05d}_level{}.vtp", k, l);
    write_snapshot_file(snapshot_path(dir, name), r.level(l), so);
    pvd.add(r.time(), name, int(l));
  }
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
  }
}

} // namespace

RunReport run_refined_case(const CaseConfig& c, const RunOptions& o) {
  refuse(c, o);
  if (o.threads > 0) omp_set_num_threads(o.threads);
  const auto t_setup = Clock::now();
  BuiltLevels built = build_levels(c); // may throw InputError: nothing is written yet
  const FluidExtent& fluid = built.levels[0].fluid;
  const std::vector<std::unique_ptr<Gauge>> gauges =
      make_gauges(c.gauges, {c.dp, fluid.x_min, fluid.z_floor, fluid.height(), built.levels[0].domain.hi[2]});
  RefinedSimulation r = make_refined_simulation(built);
  RunReport rep;
  rep.threads = omp_get_max_threads();
  rep.c0 = double(r.level(0).params().eos.c0);
  rep.h = r.level(r.level_count() - 1).params().h;
  const double mass0 = r.fluid_mass();
  std::unique_ptr<RunOutput> out;
  std::unique_ptr<io::PvdSeries> pvd;
  if (o.write_output) {
    std::vector<CsvFile> files;
    for (const auto& g : gauges) files.push_back({"gauges/" + g->name() + ".csv", {"time_s", g->column()}});
    out = std::make_unique<RunOutput>(o.output_dir, files);
    pvd = std::make_unique<io::PvdSeries>(snapshot_path(o.output_dir, "particles.pvd"));
    for (std::size_t l = 0; l < r.level_count(); ++l)
      out->log().info("level {}: dp {:.6g} m, {} particles", l, r.level(l).params().dp, r.level(l).particles().size());
  }
  rep.setup_s = since(t_setup);
  const auto t_loop = Clock::now();
  std::int64_t snapshots = 0;
  auto snapshot = [&] {
    if (!out || c.output_interval <= 0) return;
    const auto t0 = Clock::now();
    write_levels(r, c, o.output_dir, *pvd, snapshots++);
    rep.output_s += since(t0);
  };
  std::vector<double> next_sample(gauges.size(), 0.0);
  auto sample = [&](bool force) {
    if (!out) return;
    const auto t0 = Clock::now();
    for (std::size_t i = 0; i < gauges.size(); ++i) {
      if (!force && r.time() < next_sample[i]) continue;
      out->csv(i).row({r.time(), sample_refined(*gauges[i], r)});
      const double iv = gauges[i]->interval();
      if (iv > 0) next_sample[i] = (std::floor(r.time() / iv + 1e-9) + 1) * iv;
    }
    rep.output_s += since(t0);
  };
  try {
    snapshot();
    sample(true);
    io::Progress progress(c.end_time, [&](const std::string& s) { if (out) out->log().info(s); }, 10.0, 0, 0, !o.on_step);
    while (r.time() < c.end_time - 1e-12 && (o.max_steps < 0 || r.level(0).steps() < o.max_steps)) {
      r.step();
      if (r.instability()) {
        rep.status = RunStatus::unstable;
        rep.message = fmt::format("{} at t = {:.6g} s: {}", r.instability()->what, r.instability()->time,
                                  r.instability()->detail);
        break;
      }
      sample(false);
      if (out) progress.update(r.time(), long(r.level(0).steps()));
      if (o.on_step) o.on_step(r.time());
      if (c.output_interval > 0 && r.time() >= double(snapshots) * c.output_interval - 1e-12) snapshot();
      if (o.stop_requested && o.stop_requested()) {
        rep.status = RunStatus::interrupted;
        rep.message = "stopped by a signal (a refined run writes no checkpoint)";
        break;
      }
    }
    progress.finish();
    if (out) out->flush();
  } catch (const io::OutputError& e) {
    rep.status = RunStatus::output_failed;
    rep.message = e.what();
  }
  rep.step_loop_s = since(t_loop);
  rep.wall_time_s = rep.setup_s + rep.step_loop_s;
  rep.sim_time_s = r.time();
  rep.steps = r.level(0).steps();
  double bytes = 0;
  for (std::size_t l = 0; l < r.level_count(); ++l) {
    const Simulation& sim = r.level(l);
    const ParticleStore& s = sim.particles();
    rep.particles += s.size();
    rep.fluid_particles += s.fluid_count();
    rep.boundary_particles += s.boundary_count();
    bytes += sim.bytes_per_particle() * double(s.size());
    rep.neighbour_s += sim.phase_times().neighbour_search;
    rep.forces_s += sim.phase_times().forces;
    rep.integration_s += sim.phase_times().integration;
    rep.interactions_per_s += double(sim.interactions());
  }
  rep.bytes_per_particle = rep.particles > 0 ? bytes / double(rep.particles) : 0;
  // The coupling (interpolation, kinds, daughters) and output are the rest.
  rep.other_s = std::max(0.0, rep.step_loop_s - rep.neighbour_s - rep.forces_s - rep.integration_s);
  rep.interactions_per_s = rep.step_loop_s > 0 ? rep.interactions_per_s / rep.step_loop_s : 0;
  rep.particle_steps_per_s = rep.step_loop_s > 0 ? double(r.particle_steps()) / rep.step_loop_s : 0;
  rep.steps_per_s = rep.step_loop_s > 0 ? double(rep.steps) / rep.step_loop_s : 0;
  rep.dt_last = r.level(0).last_dt();
  if (out) {
    io::JsonSummary j = rep.summary();
    report_levels(r, mass0, j);
    j.write((std::filesystem::path(o.output_dir) / "summary.json").string());
    out->log().info("{}: {} coarsest steps to t = {:.6g} s, {:.4g} particle-steps", status_name(rep.status), rep.steps,
                    r.time(), double(r.particle_steps()));
  }
  return rep;
}

} // namespace froude
