#include "froude/towtank/tow_pipeline.hpp"

#include <fmt/format.h>

#include <unistd.h>

#include <chrono>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "froude/geometry/mesh_transform.hpp"
#include "froude/io/atomic_file.hpp"
#include "froude/io/progress.hpp"
#include "froude/setup/case_builder.hpp"
#include "froude/setup/case_reader.hpp"
#include "froude/io/input_error.hpp"
#include "froude/levels/level_builder.hpp"
#include "froude/run/run_loop.hpp"
#include "froude/towtank/plot_script.hpp"
#include "froude/towtank/tow_equilibrium.hpp"
#include "froude/towtank/tow_report.hpp"

namespace froude {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;


// Everything a sweep is made of, derived from the tow file before anything is written.
struct Sweep {
  TowConfig c;
  TowHullModel hull;
  TankLayout tank;
  std::vector<TowRun> runs; // after --only-speed / --only-dp
  std::vector<std::string> texts;
  fs::path dir;
};

bool near(double a, double b) { return std::fabs(a - b) <= 1e-9 * std::max(std::fabs(a), std::fabs(b)); }

// Parses every run's case (physics overrides included) against a scratch copy of the hull, so a
// bad tow file is refused before the output folder is touched; messages name the tow file.
void validate_cases(const Sweep& s) {
  const fs::path tmp = fs::temp_directory_path() / fmt::format("froude-tow-{}", ::getpid());
  fs::create_directories(tmp / "runs" / "x");
  write_stl(s.hull.mesh, (tmp / "hull.stl").string(), "froude tow check");
  const std::string label = (tmp / "runs" / "x" / "case.yaml").string();
  try {
    for (std::size_t i = 0; i < s.runs.size(); ++i) (void)parse_case(s.texts[i], label);
  } catch (const InputError& e) {
    fs::remove_all(tmp);
    std::string m = e.what();
    if (const auto at = m.find(label); at != std::string::npos) m.replace(at, label.size(), s.c.file + " (generated case)");
    throw InputError(m);
  }
  fs::remove_all(tmp);
}

Sweep prepare(const TowOptions& o) {
  Sweep s;
  s.c = read_tow(o.tow_file, o.overrides);
  s.hull = make_tow_hull(s.c);
  s.tank = layout_tank(s.c, s.hull);
  for (const TowRun& r : sweep_runs(s.c, s.hull)) {
    if (o.only_dp && !near(r.dp, *o.only_dp)) continue;
    // Speeds from Froude numbers are not round: match to 0.1 %.
    if (o.only_speed && r.kind == TowRunKind::resistance && std::fabs(r.speed - *o.only_speed) > 1e-3 * r.speed) continue;
    s.runs.push_back(r);
  }
  const auto has_resistance = [&] {
    for (const auto& r : s.runs)
      if (r.kind == TowRunKind::resistance) return true;
    return false;
  };
  if (!has_resistance())
    throw InputError(fmt::format("{}: --only-speed / --only-dp match no run of the sweep (speeds {:.6g} m/s, dp {})",
                                 s.c.file, fmt::join(sweep_speeds(s.c, s.hull), ", "), fmt::join(s.c.resolutions, ", ")));
  for (const TowRun& r : s.runs) s.texts.push_back(tank_case_text(s.c, s.hull, s.tank, r, kRunHullPath));
  s.dir = o.output_dir.empty() ? fs::path("out") / s.c.name : fs::path(o.output_dir);
  validate_cases(s);
  return s;
}

// ---- the plan -----------------------------------------------------------------------------------


double estimated_particles(const Sweep& s, const TowRun& r) {
  const double dp = r.dp, L = r.kind == TowRunKind::hydrostatic ? s.tank.hydrostatic_length : s.tank.length + 14 * dp;
  const double layers = std::ceil(2 * 2.0);
  const double hull_area = mesh_properties(s.hull.mesh).area;
  return L * s.tank.width * s.tank.depth / (dp * dp * dp) + L * s.tank.width * layers / (dp * dp) +
         hull_area * layers / (dp * dp);
}

double sound_speed(const Sweep& s, const TowRun& r) {
  return s.c.tank.coefsound * std::max(r.speed, std::sqrt(gravity_of(s.c) * s.tank.depth));
}

// The tow's backend, given to its runs as the option `froude run --backend` gives: their case.yaml
// files do not depend on it, so a tow continues on the other backend (a run resumed from its
// checkpoint there, docs/running-long-jobs.md).
std::vector<std::string> backend_option(const TowConfig& c) {
  return c.device ? std::vector<std::string>{"backend=device"} : std::vector<std::string>{};
}

int print_plan(const Sweep& s, int threads) {
  // A short bench of the smallest resistance run: its particle-steps/s and first time steps.
  std::size_t bi = 0;
  for (std::size_t i = 0; i < s.runs.size(); ++i)
    if (s.runs[i].kind == TowRunKind::resistance &&
        (s.runs[bi].kind != TowRunKind::resistance || estimated_particles(s, s.runs[i]) < estimated_particles(s, s.runs[bi])))
      bi = i;
  const TowRun& b = s.runs[bi];
  std::printf("plan: measuring run %s for a few steps ...\n", b.id.c_str());
  std::fflush(stdout);
  const fs::path tmp = fs::temp_directory_path() / fmt::format("froude-plan-{}", ::getpid());
  fs::create_directories(tmp / "runs" / "x");
  write_stl(s.hull.mesh, (tmp / "hull.stl").string(), "froude tow plan");
  CaseConfig cc = parse_case(s.texts[bi], (tmp / "runs" / "x" / "case.yaml").string(), backend_option(s.c));
  cc.end_time = 1e30;
  // A refined tank's levels: their particles as built (each run's scaled as its whole count).
  std::vector<double> level_share;
  if (!cc.refinement.empty()) {
    const BuiltLevels built = build_levels(cc);
    double all = 0;
    for (const BuiltCase& l : built.levels) all += double(l.particles.size());
    for (const BuiltCase& l : built.levels) level_share.push_back(double(l.particles.size()) / all);
  }
  RunOptions ro;
  ro.write_output = false;
  ro.max_steps = 10;
  ro.threads = threads;
  const RunReport rep = run_case(cc, ro);
  fs::remove_all(tmp);
  const double pps = rep.particle_steps_per_s > 0 ? rep.particle_steps_per_s : 1;
  const double dt_b = rep.sim_time_s / std::max<double>(1, double(rep.steps));
  const double n_b = double(rep.particles), est_b = estimated_particles(s, b);
  std::printf("measured: %zu particles, %.4g particle-steps/s on %d threads, dt %.3g s (c0 %.4g m/s)\n", rep.particles, pps,
              rep.threads, dt_b, rep.c0);
  std::printf("%-26s %12s %10s %10s %12s %10s\n", "run", "particles", "dt (s)", "steps", "wall time", "disk");
  double total_s = 0, total_b = 0;
  for (const TowRun& r : s.runs) {
    const double n = estimated_particles(s, r) * n_b / est_b;
    const double dt = dt_b * (r.dp / b.dp) * (sound_speed(s, b) / sound_speed(s, r));
    const double steps = run_end_time(s.c, r) / dt;
    // Refined: dt is the coarse level's, each finer level takes `ratio` steps per step of the one round it.
    double wall = level_share.empty() ? steps * n / pps : 0;
    for (std::size_t k = 0; k < level_share.size(); ++k)
      wall += level_share[k] * n * steps * std::pow(double(s.c.tank.refinement.ratio), double(k)) / pps;
    const double snaps = s.c.time.output_interval > 0 ? run_end_time(s.c, r) / s.c.time.output_interval + 1 : 0;
    // VTP ~45 B/particle per snapshot (twice with the mirror images), 3 checkpoints ~60 B/particle.
    double images = s.c.tank.symmetry && s.c.tank.mirror_output ? 2.0 : 1.0;
    if (s.c.time.snapshot_near_hull) // a box of half a hull length around the hull, of the whole tank
      images *= std::min(1.0, 2 * s.hull.loa / s.tank.length) * std::min(1.0, (s.hull.max_beam + s.hull.loa) / s.tank.width);
    const double disk = n * (snaps * 45.0 * images + 3 * 60.0);
    total_s += wall;
    total_b += disk;
    std::printf("%-26s %12.4g %10.3g %10.4g %12s %9.3g GB\n", r.id.c_str(), n, dt, steps, io::format_duration(wall).c_str(),
                disk / 1e9);
    const double ratio = s.c.tank.refinement.ratio;
    for (std::size_t k = 0; k < level_share.size(); ++k) {
      const double sub = std::pow(ratio, double(k)), dp_k = r.dp * std::pow(ratio, double(level_share.size() - 1 - k));
      std::printf("  %-24s %12.4g %10.3g %10.4g %12s\n", fmt::format("level {} (dp {:.4g})", k, dp_k).c_str(),
                  level_share[k] * n, dt / sub, steps * sub, io::format_duration(level_share[k] * n * steps * sub / pps).c_str());
    }
  }
  std::printf("total: %s wall time, %.3g GB on disk (particles scaled from the measured run by the fluid, floor and "
              "hull volumes; dt by dp / c0)\n", io::format_duration(total_s).c_str(), total_b / 1e9);
  return 0;
}

// ---- running the sweep --------------------------------------------------------------------------

// A run folder whose case.yaml was made from another tow file: InputError (exit 2).
void refuse_other_tow(const Sweep& s, const std::string& id, const std::string& text) {
  const fs::path d = s.dir / "runs" / id;
  if (run_folder_differs(d.string(), text))
    throw InputError(fmt::format("{}: run {} in {} was made from a different tow file or by another version of froude (its case.yaml "
                                 "differs); use "
                                 "another output folder (-o) or remove that run", s.c.file, id, d.string()));
}

enum class Done { no, finished, failed };

Done run_state(const fs::path& run_dir, std::string& status) {
  status = summary_text(io::read_file_or_empty((run_dir / "summary.json").string()), "status");
  if (status == "finished") return Done::finished;
  if (status == "unstable") return Done::failed;
  return Done::no;
}

// The sweep's progress line: the fraction of the estimated work (particles x steps) done.
class SweepProgress {
public:
  explicit SweepProgress(std::vector<double> work) : work_(std::move(work)), tty_(::isatty(2) != 0) {
    for (double w : work_) total_ += w;
  }
  void begin(std::size_t i, const std::string& id, double end) { i_ = i; id_ = id; end_ = end; first_ = -1; }
  void done(std::size_t i) { // once per entry (an equilibrium search's runs share one)
    if (counted_.size() < work_.size()) counted_.assign(work_.size(), false);
    if (!counted_[i]) done_ += work_[i];
    counted_[i] = true;
  }
  void update(double t) {
    if (first_ < 0) { first_ = t; start_done_ = done_ + work_[i_] * t / end_; t0_ = Clock::now(); }
    const auto now = Clock::now();
    if (std::chrono::duration<double>(now - last_).count() < (tty_ ? 1.0 : 30.0)) return;
    last_ = now;
    // An entry already counted (an equilibrium search's later runs) adds nothing more.
    const bool counted = i_ < counted_.size() && counted_[i_];
    const double frac = (done_ + (counted ? 0.0 : work_[i_] * std::min(1.0, t / end_))) / total_;
    const double spent = std::chrono::duration<double>(now - t0_).count();
    const double gained = frac * total_ - start_done_;
    const double eta = gained > 0 ? spent * (total_ - frac * total_) / gained : -1;
    const std::string line = fmt::format("tow: {} t = {:.3f} / {:.3g} s | sweep {:5.1f} % | ETA {}", id_, t, end_,
                                         100 * frac, io::format_duration(eta));
    if (tty_) std::fprintf(stderr, "\r%s\033[K", line.c_str());
    else std::fprintf(stderr, "%s\n", line.c_str());
  }
  void finish_line() { if (tty_) std::fprintf(stderr, "\r\033[K"); }

private:
  std::vector<double> work_;
  std::vector<bool> counted_;
  double total_ = 0, done_ = 0, start_done_ = 0, end_ = 1, first_ = -1;
  std::size_t i_ = 0;
  std::string id_;
  bool tty_;
  Clock::time_point t0_ = Clock::now(), last_ = Clock::time_point{};
};

void write_if_changed(const fs::path& p, const std::string& content) {
  if (io::read_file_or_empty(p.string()) != content) io::write_file_atomic(p.string(), content);
}

std::vector<std::string> make_plots(const fs::path& dir) {
  const fs::path script = dir / "plots" / "plot_tow.py";
  fs::create_directories(dir / "plots");
  write_if_changed(script, kTowPlotScript);
  if (!fs::exists("/usr/bin/python3")) {
    std::fprintf(stderr, "froude: warning: /usr/bin/python3 not found: plots skipped (run %s DIR later)\n", script.c_str());
    return {};
  }
  const std::string cmd = fmt::format("MPLBACKEND=Agg /usr/bin/python3 '{}' '{}' > '{}' 2>&1", script.string(), dir.string(),
                                      (dir / "plots" / "plot.log").string());
  if (std::system(cmd.c_str()) != 0) {
    std::fprintf(stderr, "froude: warning: plotting failed (matplotlib missing?): see %s\n", (dir / "plots/plot.log").c_str());
    return {};
  }
  std::vector<std::string> out;
  for (const char* p : {"resistance.png", "trim.png", "heave.png", "time_series.png", "hydrostatic.png", "convergence.png"})
    if (fs::exists(dir / "plots" / p)) out.push_back(std::string("plots/") + p);
  // Per run: the bottom, the spray from above and in perspective (names sorted: the same report).
  std::vector<std::string> runs;
  for (const auto& e : fs::directory_iterator(dir / "plots")) {
    const std::string n = e.path().filename().string();
    if (n.ends_with("-bottom.png") || n.ends_with("-spray-top.png") || n.ends_with("-spray-3d.png")) runs.push_back("plots/" + n);
  }
  std::sort(runs.begin(), runs.end());
  out.insert(out.end(), runs.begin(), runs.end());
  return out;
}

void write_results(const Sweep& s, const TowOptions& o) {
  TowResults res;
  std::string eq_csv =
      "speed_mps,dp_m,run,trim_deg,heave_m,lift_minus_weight_N,moment_towing_point_Nm,resistance_N,converged,settled\n";
  std::vector<HydrostaticResult> still;
  for (double dp : s.c.resolutions) {
    const fs::path d = s.dir / "runs" / fmt::format("hydrostatic-dp{:.6g}", dp);
    std::string st;
    if (run_state(d, st) == Done::finished) res.hydrostatic.push_back(analyse_hydrostatic(s.c, s.hull, d.string(), dp));
  }
  for (const TowRun& r : sweep_runs(s.c, s.hull)) {
    if (r.kind != TowRunKind::resistance) continue;
    const fs::path d = s.dir / "runs" / r.id;
    std::string st;
    const Done done = run_state(d, st);
    const HydrostaticResult* h = nullptr;
    for (const auto& x : res.hydrostatic)
      if (near(x.dp, r.dp)) h = &x;
    if (done == Done::no && s.c.hull.mode != HullMode::equilibrium) continue;
    if (s.c.hull.mode == HullMode::equilibrium) {
      // The search's converged (else best) run is the row; every run of it goes to equilibrium.csv.
      const auto hist = equilibrium_history(s.c, s.hull, s.tank, r, (s.dir / "runs").string(), h);
      if (hist.empty()) continue;
      std::vector<EquilibriumPoint> points;
      for (std::size_t k = 0; k < hist.size(); ++k) {
        points.push_back(equilibrium_point(s.c, s.hull, s.tank, hist[k]));
        const EquilibriumPoint& q = points.back();
        eq_csv += fmt::format("{:.6g},{:.6g},{},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{},{}\n", r.speed, r.dp, k,
                              hist[k].trim_deg.mean, hist[k].heave_m, q.lift_residual, q.moment_residual,
                              hist[k].reported_resistance, q.converged ? "true" : "false",
                              hist[k].settled ? "true" : "false");
      }
      const std::size_t k = equilibrium_row(s.c, s.hull, points);
      ResistanceResult row = hist[k];
      row.equilibrium_runs = int(hist.size());
      row.equilibrium_row_run = int(k);
      row.equilibrium_converged = points[k].converged;
      row.lift_residual = points[k].lift_residual;
      row.moment_residual = points[k].moment_residual;
      res.resistance.push_back(row);
      continue;
    }
    if (done == Done::finished) {
      res.resistance.push_back(analyse_resistance(s.c, s.hull, s.tank, r, d.string(), h));
    } else {
      ResistanceResult f;
      f.run = r;
      f.status = st;
      res.resistance.push_back(f);
    }
  }
  add_convergence(res);
  if (s.c.hull.mode == HullMode::equilibrium) io::write_file_atomic((s.dir / "equilibrium.csv").string(), eq_csv);
  io::write_file_atomic((s.dir / "results.csv").string(), results_csv(res));
  io::write_file_atomic((s.dir / "hydrostatic.csv").string(), hydrostatic_csv(res));
  io::write_file_atomic((s.dir / "convergence.csv").string(), convergence_csv(res));
  io::write_file_atomic((s.dir / "results.json").string(), results_json(s.c, s.hull, s.tank, res));
  const std::vector<std::string> plots = o.plots ? make_plots(s.dir) : std::vector<std::string>{};
  io::write_file_atomic((s.dir / "report.md").string(), report_markdown(s.c, s.hull, s.tank, res, plots));
  std::printf("resistance: %s (resistance_model)\n", resistance_model_name(s.c.resistance_model));
  std::printf("%8s %6s %8s %10s %8s %9s %10s %9s  %s\n", "V (m/s)", "Fr", "dp (m)", "R (N)", "trim", "heave", "R Sav.",
              "trim Sav.", "status");
  for (const auto& r : res.resistance)
    std::printf("%8.4g %6.3f %8.4g %10.4g %8.3f %8.2fmm %10.4g %9.3f  %s%s%s\n", r.run.speed, r.froude_number, r.run.dp,
                r.reported_resistance, r.trim_deg.mean, 1000 * r.heave_m, r.savitsky_resistance, r.savitsky_trim_deg,
                r.status.c_str(), r.status == "finished" && !r.steady ? " (not steady)" : "",
                r.status == "finished" && !r.settled ? " (not settled before the window)" : "");
}

} // namespace

int run_tow(const TowOptions& o) {
  const Sweep s = prepare(o); // every InputError comes from here: nothing is written before
  // Under mpirun every rank takes every decision from the same files; rank 0 alone speaks and writes.
  const bool lead = !o.comm || o.comm->rank() == 0;
  auto together = [&] { if (o.comm) o.comm->barrier(); };
  auto any_rank = [&](int v) { return o.comm ? int(o.comm->max(double(v))) : v; };
  if (lead) for (const auto& n : s.tank.notes) std::printf("tow: %s\n", n.c_str());
  for (const TowRun& r : s.runs)
    if (lead && r.kind == TowRunKind::resistance && r.speed / sound_speed(s, r) > 0.1 + 1e-12)
      std::fprintf(stderr, "froude: warning: run %s: Mach number %.3g exceeds 0.1 (raise tank.coefsound)\n", r.id.c_str(),
                   r.speed / sound_speed(s, r));
  if (o.plan) return lead ? print_plan(s, o.threads) : 0;
  // A run folder made from another tow file is refused before anything is written (an equilibrium
  // search's later runs, whose attitudes come from the earlier ones, are checked as they come).
  for (std::size_t i = 0; i < s.runs.size(); ++i) refuse_other_tow(s, s.runs[i].id, s.texts[i]);
  if (lead) {
    fs::create_directories(s.dir / "runs");
    write_if_changed(s.dir / "hull.stl", [&] {
      write_stl(s.hull.mesh, (s.dir / "hull.stl.tmp").string(), "froude tow " + s.c.name);
      std::string b = io::read_file_or_empty((s.dir / "hull.stl.tmp").string());
      fs::remove(s.dir / "hull.stl.tmp");
      return b;
    }());
  }
  together(); // every rank's runs read hull.stl
  std::vector<double> work;
  for (const TowRun& r : s.runs) work.push_back(run_end_time(s.c, r) * estimated_particles(s, r) / r.dp);
  SweepProgress progress(work);
  // One run: skipped when done, resumed from its checkpoint, or run. 0 or 5 (unstable) to go on;
  // 3 (interrupted) or 4 (output failed) to stop the sweep.
  auto execute = [&](const TowRun& r, const std::string& text, std::size_t i) -> int {
    const fs::path d = s.dir / "runs" / r.id;
    if (any_rank(o.stop_requested ? o.stop_requested() : 0)) {
      if (lead) write_results(s, o);
      if (lead) std::printf("tow: interrupted before %s; run the same command again to continue\n", r.id.c_str());
      return 3;
    }
    refuse_other_tow(s, r.id, text);
    std::string st;
    const Done done = run_state(d, st);
    together(); // rank 0 may write into d below: all have read it
    if (done != Done::no) {
      if (lead) std::printf("tow: %s already %s\n", r.id.c_str(), st.c_str());
      if (lead) progress.done(i);
      return done == Done::failed ? 5 : 0;
    }
    const bool resume = fs::exists(d / "checkpoints") && !fs::is_empty(d / "checkpoints");
    together();
    if (lead) {
      fs::create_directories(d);
      write_if_changed(d / "case.yaml", text);
      std::printf("tow: %s %s (%s)\n", resume ? "resuming" : "running", r.id.c_str(), d.c_str());
      std::fflush(stdout);
    }
    together(); // the case's relative paths resolve from its folder: it exists for every rank
    RunOptions ro;
    ro.output_dir = d.string();
    ro.threads = o.threads;
    ro.resume = resume;
    ro.source = {(d / "case.yaml").string(), text, backend_option(s.c)};
    ro.stop_requested = o.stop_requested;
    ro.comm = o.comm;
    if (lead) progress.begin(i, r.id, run_end_time(s.c, r));
    ro.on_step = [&](double t) { if (lead) progress.update(t); };
    const CaseConfig cc = parse_case(text, ro.source.file, ro.source.overrides);
    const RunReport rep = run_case(cc, ro);
    if (lead) {
      progress.finish_line();
      progress.done(i);
      std::printf("tow: %s %s (%lld steps, %.1f s, %.3g particle-steps/s)\n", r.id.c_str(), status_name(rep.status),
                  static_cast<long long>(rep.steps), rep.wall_time_s, rep.particle_steps_per_s);
    }
    together(); // rank 0's summary.json is on disk before any rank looks at the next run
    if (rep.status == RunStatus::interrupted) {
      if (lead) write_results(s, o);
      if (lead) std::printf("tow: interrupted; run the same command again to continue\n");
      return 3;
    }
    if (rep.status == RunStatus::output_failed) return 4;
    return rep.status == RunStatus::unstable ? 5 : 0;
  };
  int code = 0;
  for (std::size_t i = 0; i < s.runs.size(); ++i) {
    const TowRun& r = s.runs[i];
    const bool search = r.kind == TowRunKind::resistance && s.c.hull.mode == HullMode::equilibrium;
    if (!search) {
      const int c = execute(r, s.texts[i], i);
      if (c == 3 || c == 4) return c;
      code = std::max(code, c);
      continue;
    }
    // The equilibrium search: captive runs until it converges (tow_equilibrium.hpp).
    for (;;) {
      const std::vector<ResistanceResult> done =
          equilibrium_history(s.c, s.hull, s.tank, r, (s.dir / "runs").string(), nullptr);
      std::vector<EquilibriumPoint> points;
      for (const auto& x : done) points.push_back(equilibrium_point(s.c, s.hull, s.tank, x));
      if (equilibrium_done(s.c, points)) break;
      const TowRun it = equilibrium_run(s.c, r, int(done.size()), next_attitude(s.c, s.hull, s.tank, r, points));
      const int c = execute(it, tank_case_text(s.c, s.hull, s.tank, it, kRunHullPath), i);
      if (c == 3 || c == 4) return c;
      if (c == 5) { code = 5; break; } // an unstable captive run ends this search
    }
  }
  if (lead) {
    write_results(s, o);
    std::printf("tow: results in %s (results.csv, results.json, report.md, plots/)\n", s.dir.c_str());
  }
  together();
  return code;
}

} // namespace froude
