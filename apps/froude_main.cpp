// The froude command line: `froude run`, `check`, `savitsky`, `bench`, and the pre-processing
// commands `mesh`, `hull`, `hydrostatics`, `fill` (preprocessing_commands.cpp).
// Exit codes: 0 done, 1 internal error, 2 bad input, 3 interrupted (resumable), 4 output failed
// (disk full), 5 the simulation went unstable (docs/running-long-jobs.md).
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <thread>
#include <string>
#include <vector>

#include "preprocessing_commands.hpp"
#include "froude/io/atomic_file.hpp"
#include "froude/io/progress.hpp"
#include "froude/levels/level_builder.hpp"
#include "froude/setup/case_builder.hpp"
#include "froude/setup/case_reader.hpp"
#include "froude/io/input_error.hpp"
#include "froude/parallel/comm.hpp"
#include "froude/run/run_loop.hpp"
#include "froude/towtank/savitsky.hpp"
#include "froude/towtank/tow_pipeline.hpp"

namespace {

// The one piece of global state: a signal handler can only talk to the program through it.
volatile std::sig_atomic_t g_stop_signal = 0;
extern "C" void on_stop_signal(int sig) { g_stop_signal = sig; }

void install_signal_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND; // a second Ctrl-C stops at once
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  // A file size limit makes write() fail with EFBIG (reported like a full disk) instead of
  // killing the process.
  std::signal(SIGXFSZ, SIG_IGN);
}

struct CaseArgs {
  std::string case_file;
  int threads = 0;
  double dp = 0;
  double end_time = 0;
  std::vector<std::string> sets;
  std::string backend;

  void add_to(CLI::App* cmd) {
    cmd->add_option("--backend", backend, "cpu or device (overrides the case's backend)")
        ->check(CLI::IsMember({"cpu", "device"}));
    cmd->add_option("case", case_file, "case file (YAML)")->required();
    cmd->add_option("--threads", threads, "OpenMP threads (default: all cores)")->check(CLI::NonNegativeNumber);
    cmd->add_option("--dp", dp, "particle spacing (m), overrides the case's dp");
    cmd->add_option("--end-time", end_time, "simulated end time (s), overrides the case's end_time");
    cmd->add_option("--set", sets, "override a case key: --set physics.alpha=0.02 (repeatable)");
  }
  std::vector<std::string> overrides() const {
    std::vector<std::string> o = sets;
    if (dp != 0) o.push_back(fmt::format("dp={}", dp));
    if (end_time != 0) o.push_back(fmt::format("end_time={}", end_time));
    if (!backend.empty()) o.push_back("backend=" + backend);
    return o;
  }
  froude::CaseSource source() const { return {case_file, froude::read_case_text(case_file), overrides()}; }
};

int exit_code(froude::RunStatus s) {
  switch (s) {
  case froude::RunStatus::finished: return 0;
  case froude::RunStatus::interrupted: return 3;
  case froude::RunStatus::output_failed: return 4;
  case froude::RunStatus::unstable: return 5;
  }
  return 1;
}

struct CheckpointArgs {
  bool resume = false;
  double every = -1;        // simulated seconds; < 0: the case's
  double wall_minutes = -1; // < 0: the case's
};

// OpenMP threads of one rank: as asked, else (under mpirun, without OMP_NUM_THREADS) the cores
// shared among the ranks on this node, so that ranks do not oversubscribe it.
int threads_per_rank(int asked, froude::parallel::Comm& comm) {
  if (asked > 0 || comm.size() == 1 || std::getenv("OMP_NUM_THREADS")) return asked;
  const char* local = std::getenv("OMPI_COMM_WORLD_LOCAL_SIZE");
  const int on_node = local ? std::max(1, std::atoi(local)) : comm.size();
  return std::max(1, int(std::thread::hardware_concurrency()) / on_node);
}

int run_command(const CaseArgs& a, const std::string& out_dir, const CheckpointArgs& ck, froude::parallel::Comm& comm) {
  froude::RunOptions o;
  o.comm = &comm;
  o.source = a.source();
  froude::CaseConfig c = froude::parse_case(o.source.text, o.source.file, o.source.overrides);
  if (ck.wall_minutes >= 0) c.checkpoints.every_wall_minutes = ck.wall_minutes;
  o.output_dir = out_dir.empty() ? (std::filesystem::path("out") / c.name).string() : out_dir;
  o.threads = threads_per_rank(a.threads, comm);
  o.resume = ck.resume;
  o.checkpoint_every = ck.every;
  o.stop_requested = [] { return int(g_stop_signal); };
  install_signal_handlers();
  const froude::RunReport r = froude::run_case(c, o);
  if (comm.rank() == 0)
    std::printf("results: %s (summary.json, gauges/, snapshots/particles.pvd, checkpoints/, run.log)\n",
                o.output_dir.c_str());
  return exit_code(r.status);
}

// Each refinement level: its dp, particles and box (the box's faces moved to the coarser
// level's lattice cell boundaries) with its buffer shell.
void print_levels(const froude::CaseConfig& c) {
  const froude::BuiltLevels l = froude::build_levels(c);
  for (std::size_t k = 0; k < l.levels.size(); ++k) {
    const froude::BuiltCase& b = l.levels[k];
    std::printf("level %zu: dp %.6g m, h %.6g m, %zu particles (%zu fluid-range, %zu boundary)", k, b.physics.dp,
                b.physics.h, b.particles.size(), b.particles.fluid_count(), b.particles.boundary_count());
    if (k > 0) {
      const froude::sph::LevelRegion& r = l.regions[k - 1];
      std::printf(", box [%.6g, %.6g] x [%.6g, %.6g] x [%.6g, %.6g] m, shell %.6g m", r.lo[0], r.hi[0], r.lo[1],
                  r.hi[1], r.lo[2], r.hi[2], r.shell);
      std::string open; // faces across a mirror plane or along a periodic axis: no interface there
      for (int ax = 0; ax < 3; ++ax)
        for (int side = 0; side < 2; ++side)
          if (c.dim == 3 || ax != 1)
            if (side == 0 ? r.open_lo[ax] : r.open_hi[ax]) open += fmt::format(" {}{}", "xyz"[ax], side == 0 ? "min" : "max");
      if (!open.empty()) std::printf(", open faces (no interface):%s", open.c_str());
      const froude::LevelFollow& f = l.follows[k - 1];
      if (f.follows())
        std::printf(", following '%s' along%s%s%s", c.refinement[k - 1].follow.c_str(), f.axis[0] ? " x" : "", f.axis[1] ? " y" : "", f.axis[2] ? " z" : "");
    }
    std::printf("\n");
  }
}

int check_command(const CaseArgs& a) {
  const froude::CaseConfig c = froude::parse_case(froude::read_case_text(a.case_file), a.case_file, a.overrides());
  const froude::BuiltCase b = froude::build_case(c);
  std::printf("%s: valid; %zu particles (%zu fluid, %zu boundary), h = %.6g m, c0 = %.4g m/s\n", a.case_file.c_str(),
              b.particles.size(), b.particles.fluid_count(), b.particles.boundary_count(), b.physics.h,
              double(b.physics.eos.c0));
  for (const auto& m : b.mesh_reports)
    std::printf("%s\n", froude::describe(m).c_str());
  const froude::Domain& d = b.domain;
  for (int ax = 0; ax < 3; ++ax)
    for (int side = 0; side < 2; ++side)
      if (side == 0 ? d.mirror_lo[ax] : d.mirror_hi[ax])
        std::printf("mirror plane %c%s at %c = %.6g m\n", "xyz"[ax], side == 0 ? "min" : "max", "xyz"[ax],
                    side == 0 ? d.lo[ax] : d.hi[ax]);
  if (!c.refinement.empty()) print_levels(c);
  for (const auto& f : b.bodies.bodies)
    std::printf("body '%s': %.6g kg, CoG (%.6g, %.6g, %.6g) m%s%s\n", f.body.name.c_str(), f.body.mass, f.body.cog[0],
                f.body.cog[1], f.body.cog[2], f.imposed ? ", imposed motion" : "",
                f.mirror_axes.empty() ? "" : ", cut by a mirror plane: its half on the domain side is built, loads "
                                              "completed by symmetry");
  for (std::size_t j = 0; j < c.joints.size(); ++j)
    std::printf("joint '%s' on body '%s' at (%.6g, %.6g, %.6g) m\n", c.joints[j].name.c_str(),
                c.bodies[std::size_t(c.joints[j].body)].name.c_str(), c.joints[j].point[0], c.joints[j].point[1],
                c.joints[j].point[2]);
  // A few steps with no output give the time step and the speed on this machine.
  froude::CaseConfig bench = c;
  bench.end_time = 1e30;
  froude::RunOptions o;
  o.write_output = false;
  o.max_steps = 5;
  o.threads = a.threads;
  const froude::RunReport r = froude::run_case(bench, o);
  const double dt = r.steps > 0 ? r.sim_time_s / double(r.steps) : 0;
  const double steps = dt > 0 ? c.end_time / dt : 0;
  const double wall = r.steps_per_s > 0 ? steps / r.steps_per_s : 0;
  std::printf("time step %.4g s over the first %lld steps: about %.4g steps to t = %g s, about %s of wall time on %d "
              "threads (%.3g particle-steps/s measured; dt changes as the flow develops)\n",
              dt, static_cast<long long>(r.steps), steps, c.end_time, froude::io::format_duration(wall).c_str(), r.threads,
              r.particle_steps_per_s);
  return 0;
}

struct SavitskyArgs {
  froude::SavitskyInput in;
  std::vector<double> speeds;
  std::string variant = "long";
  std::string out;
};

// CSV of the Savitsky prediction on stdout (nothing else there) or in --out.
int savitsky_command(SavitskyArgs a) {
  a.in.variant = a.variant == "long" ? froude::SavitskyVariant::long_form : froude::SavitskyVariant::larsson_eliasson;
  std::string csv = "speed_mps,trim_deg,lambda,keel_wetted_length_m,chine_wetted_length_m,resistance_N,"
                    "spray_resistance_N,sinkage_m,friction_N,cv,warning\n";
  for (double v : a.speeds) {
    froude::SavitskyPoint p;
    try {
      p = froude::savitsky(a.in, v);
    } catch (const std::invalid_argument& e) {
      throw froude::InputError(fmt::format("savitsky: {} (speed {} m/s)", e.what(), v));
    }
    csv += fmt::format("{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{}\n", p.speed, p.trim_deg,
                       p.lambda, p.keel_length, p.chine_length, p.resistance, p.spray, p.sinkage, p.friction, p.cv,
                       p.warning.empty() ? "" : "\"" + p.warning + "\"");
  }
  if (a.out.empty()) std::fputs(csv.c_str(), stdout);
  else froude::io::write_file_atomic(a.out, csv);
  return 0;
}

int bench_command(const CaseArgs& a, long steps, const std::string& json_out, froude::parallel::Comm& comm) {
  froude::CaseConfig c = froude::parse_case(froude::read_case_text(a.case_file), a.case_file, a.overrides());
  froude::RunOptions o;
  o.write_output = false;
  o.max_steps = steps;
  o.threads = threads_per_rank(a.threads, comm);
  o.comm = &comm;
  c.end_time = 1e30; // run a fixed number of steps
  const froude::RunReport r = froude::run_case(c, o);
  if (comm.rank() != 0) return r.status == froude::RunStatus::finished ? 0 : exit_code(r.status);
  const double loop = r.step_loop_s > 0 ? r.step_loop_s : 1;
  std::printf("case                  %s\n", c.file.c_str());
  std::printf("particles             %zu (%zu fluid, %zu boundary)\n", r.particles, r.fluid_particles, r.boundary_particles);
  std::printf("threads               %d%s\n", r.threads,
              r.ranks > 1 ? fmt::format(" per rank, {} ranks", r.ranks).c_str() : "");
  if (r.ranks > 1) {
    double comm_s = 0, bytes = 0, msgs = 0, ghosts = 0, owned = 0;
    for (int k = 0; k < r.ranks; ++k) {
      comm_s = std::max(comm_s, r.rank_comm_s[std::size_t(k)]);
      bytes += r.rank_bytes[std::size_t(k)];
      msgs += r.rank_messages[std::size_t(k)];
      ghosts += r.rank_ghosts[std::size_t(k)];
      owned += r.rank_owned[std::size_t(k)];
    }
    const double n = double(std::max<long long>(1, r.steps));
    std::printf("halo                  %.0f ghosts (%.1f %% of the owned), %.3g MB and %.1f messages sent per step "
                "(all ranks), communication %.1f %% of the step loop (slowest rank)\n",
                ghosts, 100 * ghosts / std::max(1.0, owned), bytes / n / 1e6, msgs / n, 100 * comm_s / loop);
  }
  std::printf("backend               %s%s%s\n", r.backend.c_str(), r.device.empty() ? "" : " on ", r.device.c_str());
  std::printf("instruction set       %s\n", r.instruction_set.c_str());
  std::printf("steps                 %lld (to t = %.6g s)\n", static_cast<long long>(r.steps), r.sim_time_s);
  std::printf("steps/s               %.2f\n", r.steps_per_s);
  std::printf("particle-steps/s      %.4g\n", r.particle_steps_per_s);
  std::printf("interactions/s        %.4g\n", r.interactions_per_s);
  std::printf("lanes in support      %.1f %%\n", 100 * r.lane_use);
  std::printf("bytes per particle    %.1f\n", r.bytes_per_particle);
  std::printf("phases                neighbour search %.1f %%, forces %.1f %%, integration %.1f %%, other %.1f %%\n",
              100 * r.neighbour_s / loop, 100 * r.forces_s / loop, 100 * r.integration_s / loop, 100 * r.other_s / loop);
  if (!json_out.empty()) r.summary().write(json_out);
  return r.status == froude::RunStatus::finished ? 0 : exit_code(r.status);
}

} // namespace

int main(int argc, char** argv) {
  // MPI starts here when mpirun started this process (every rank runs the same command).
  const std::unique_ptr<froude::parallel::Comm> comm = froude::parallel::make_world_comm();
  CLI::App app{"froude: weakly compressible SPH for free-surface flows and the numerical towing tank"};
  app.require_subcommand(1);
  CaseArgs run_args, check_args, bench_args;
  std::string out_dir, json_out;
  CheckpointArgs ck;
  long steps = 200;
  CLI::App* run = app.add_subcommand("run", "run a case to its end time");
  run_args.add_to(run);
  run->add_option("-o,--output", out_dir, "output folder (default: out/<case name>)");
  run->add_flag("--resume", ck.resume, "continue from the newest valid checkpoint in the output folder");
  run->add_option("--checkpoint-every", ck.every, "checkpoint interval in simulated seconds (overrides the case)")
      ->check(CLI::PositiveNumber);
  run->add_option("--checkpoint-wall-minutes", ck.wall_minutes,
                  "checkpoint interval in wall-clock minutes, 0 = off (overrides the case)")
      ->check(CLI::NonNegativeNumber);
  CLI::App* check = app.add_subcommand("check", "validate a case and count its particles, without running it");
  check_args.add_to(check);
  froude::cli::PreprocessingCommands pre;
  pre.add_to(app);
  SavitskyArgs sav;
  CLI::App* savitsky = app.add_subcommand("savitsky", "Savitsky (1964) planing prediction: trim and resistance, CSV");
  savitsky->add_option("--beam", sav.in.beam, "chine beam (m)")->required()->check(CLI::PositiveNumber);
  savitsky->add_option("--mass", sav.in.mass, "mass (kg)")->required()->check(CLI::PositiveNumber);
  savitsky->add_option("--lcg", sav.in.lcg, "centre of gravity forward of the transom (m)")->required();
  savitsky->add_option("--vcg", sav.in.vcg, "centre of gravity above the keel (m)")->required();
  savitsky->add_option("--deadrise", sav.in.deadrise_deg, "deadrise angle (deg)")->required()->check(CLI::Range(0.01, 59.99));
  savitsky->add_option("--speeds", sav.speeds, "speeds (m/s), comma separated")->required()->delimiter(',')
      ->check(CLI::PositiveNumber);
  savitsky->add_option("--thrust-angle", sav.in.thrust_angle_deg, "thrust line angle to the keel (deg, default 0)");
  savitsky->add_option("--thrust-offset", sav.in.thrust_offset, "thrust line below the centre of gravity (m, default 0)");
  savitsky->add_option("--rho", sav.in.rho, "water density (kg/m3, default 1000)")->check(CLI::PositiveNumber);
  savitsky->add_option("--nu", sav.in.nu, "kinematic viscosity (m2/s, default 1e-6)")->check(CLI::PositiveNumber);
  savitsky->add_option("--g", sav.in.g, "gravity (m/s2, default 9.81)")->check(CLI::PositiveNumber);
  savitsky->add_flag("--spray", sav.in.spray, "add the whisker-spray drag (Savitsky, DeLorme and Datla 2007)");
  savitsky->add_option("--variant", sav.variant, "long (default) or larsson-eliasson")
      ->check(CLI::IsMember({"long", "larsson-eliasson"}));
  savitsky->add_option("--out", sav.out, "write the CSV here instead of stdout");
  froude::TowOptions tow;
  double only_speed = -1, only_dp = -1;
  bool no_plots = false;
  CLI::App* towc = app.add_subcommand("tow", "the numerical towing tank: resistance, trim and heave against Froude number "
                                              "(docs/towing-tank.md)");
  towc->add_option("tow", tow.tow_file, "tow file (YAML)")->required();
  towc->add_option("-o,--output", tow.output_dir, "output folder (default: out/<tow name>)");
  towc->add_option("--threads", tow.threads, "OpenMP threads (default: all cores)")->check(CLI::NonNegativeNumber);
  towc->add_option("--only-speed", only_speed, "run only this speed (m/s) of the sweep (and the hydrostatic tests)")
      ->check(CLI::PositiveNumber);
  towc->add_option("--only-dp", only_dp, "run only this dp (m) of the sweep")->check(CLI::PositiveNumber);
  towc->add_option("--set", tow.overrides, "override a tow key: --set time.end=3 (repeatable)");
  std::string tow_backend;
  towc->add_option("--backend", tow_backend, "cpu or device: the backend of every run (overrides the tow's backend)")
      ->check(CLI::IsMember({"cpu", "device"}));
  towc->add_flag("--plan", tow.plan, "print every run with particles, dt, steps, estimated wall time and disk; run nothing");
  towc->add_flag("--no-plots", no_plots, "skip the plots (results and report only)");
  CLI::App* bench = app.add_subcommand("bench", "time a fixed number of steps with no output");
  bench_args.add_to(bench);
  bench->add_option("--steps", steps, "number of steps")->check(CLI::PositiveNumber);
  bench->add_option("--json", json_out, "also write the numbers to this JSON file");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    if (*run) return run_command(run_args, out_dir, ck, *comm);
    if (*check) return check_command(check_args);
    if (const int rc = pre.run(); rc >= 0) return rc;
    if (*savitsky) return savitsky_command(sav);
    if (*towc) {
      if (!tow_backend.empty()) tow.overrides.push_back("backend=" + tow_backend);
      if (only_speed > 0) tow.only_speed = only_speed;
      if (only_dp > 0) tow.only_dp = only_dp;
      tow.plots = !no_plots;
      tow.stop_requested = [] { return int(g_stop_signal); };
      tow.comm = comm.get();
      tow.threads = threads_per_rank(tow.threads, *comm);
      install_signal_handlers();
      return froude::run_tow(tow);
    }
    return bench_command(bench_args, steps, json_out, *comm);
  } catch (const froude::InputError& e) {
    // Every rank read the same input: one of them says so.
    if (comm->rank() == 0 || std::getenv("FROUDE_DEBUG_RANKS")) std::fprintf(stderr, "froude: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    // Not bad input: this rank's own failure, which the other ranks cannot know of.
    std::fprintf(stderr, "froude: error%s: %s\n", comm->size() > 1 ? fmt::format(" (rank {})", comm->rank()).c_str() : "",
                 e.what());
    comm->abort(1);
    return 1;
  }
}
