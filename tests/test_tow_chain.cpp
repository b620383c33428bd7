// `froude tow` end to end on a tiny coarse tow (tests/data/tow/tiny.yaml, seconds): the results
// files and their columns, the force split against the rig's reaction, Savitsky beside, the
// hull placed at its mesh hydrostatics, nothing redone by a second call, a changed tow file
// refused, resume after a kill giving the same results.csv byte for byte, --plan, and bad tow files refused with exit code 2 before anything is written.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <csignal>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include <unistd.h>

#include "process.hpp"
#include "test_support.hpp"
#include "tow_test_support.hpp"
#include "froude/towtank/savitsky.hpp"
#include "froude/towtank/tow_analysis.hpp"
#include "froude/towtank/tow_equilibrium.hpp"
#include "froude/towtank/tow_hull.hpp"

namespace {

namespace fs = std::filesystem;
using froude::test::read_file;
using froude::test::run_process;
using froude::test::source_path;

fs::path test_dir(const std::string& name) { return froude::test::tow_test_dir(name); }
std::vector<std::string> tow_args(const fs::path& out, std::vector<std::string> extra = {}) {
  return froude::test::tiny_tow_args(out, std::move(extra));
}
using froude::test::first_row;

TEST(TowChain, TinyTowRunsReportsAndResumes) {
  const fs::path out = test_dir("chain");
  const auto r = run_process(tow_args(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"results.csv", "results.json", "report.md", "hydrostatic.csv", "convergence.csv", "hull.stl",
                        "runs/hydrostatic-dp0.04/case.yaml", "runs/V2.0000-dp0.04/loads/hull.csv"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const std::string csv = read_file((out / "results.csv").string());
  for (const char* col : {"speed_mps", "froude_number", "dp_m", "resistance_N", "resistance_std_N", "trim_deg",
                          "trim_change_deg", "heave_m", "steady", "savitsky_resistance_N", "savitsky_trim_deg",
                          "pressure_resistance_N", "viscous_resistance_N", "wetted_area_m2", "ittc57_friction_N"})
    EXPECT_NE(csv.substr(0, csv.find('\n')).find(col), std::string::npos) << col;
  auto row = first_row(csv);
  ASSERT_EQ(row["status"], "finished");
  const double R = std::stod(row["resistance_N"]), P = std::stod(row["pressure_resistance_N"]),
               V = std::stod(row["viscous_resistance_N"]);
  EXPECT_GT(R, 0.0); // drag positive
  // The split sums the same pair terms as the step's body force (loads/ at the output time, the rig's
  // reaction at the step's corrector): their window means agree within 5 % (measured 0.2 %).
  EXPECT_NEAR(P + V, R, 0.05 * R);
  // Savitsky beside: the library's prediction for the hull's inputs (beam 0.2, 3 kg, LCG 0.32, VCG
  // 0.06, deadrise 20 deg, 2 m/s), to the CSV's six digits.
  froude::SavitskyInput in;
  in.beam = 0.2; in.mass = 3.0; in.lcg = 0.32; in.vcg = 0.06; in.deadrise_deg = 20; in.spray = true;
  const froude::SavitskyPoint sp = froude::savitsky(in, 2.0);
  EXPECT_NEAR(std::stod(row["savitsky_resistance_N"]), sp.resistance, 1e-5 * sp.resistance);
  EXPECT_NEAR(std::stod(row["savitsky_trim_deg"]), sp.trim_deg, 1e-5 * sp.trim_deg);
  // The SPH hydrostatic test: the hull starts at the mesh hydrostatics' float and stays within half
  // a dp of it (dp = 0.04 m, 0.3 s: a coarse check that the placement and the rig are right).
  auto h = first_row(read_file((out / "hydrostatic.csv").string()));
  EXPECT_LT(std::fabs(std::stod(h["sinkage_m"])), 0.5 * 0.04);
  EXPECT_LT(std::fabs(std::stod(h["trim_offset_deg"])), 3.0);
  // The wetted area at rest against the mesh's wetted surface below the static waterline.
  // (+8 % measured at dp = 0.04 m after 1 s, docs/validation.md; 25 % allowed for this 0.3 s run.)
  EXPECT_NEAR(std::stod(h["wetted_area_m2"]), std::stod(h["mesh_wetted_surface_m2"]),
              0.25 * std::stod(h["mesh_wetted_surface_m2"]));
  // The wetted surface and spray from the window's snapshots: the maps beside the run,
  // the keel wetted length on the hull (0.8 m long) and at least the chine's, lambda from them.
  for (const char* f : {"hull_surface.csv", "stagnation.csv", "planing.csv", "spray.csv"})
    EXPECT_TRUE(fs::exists(out / "runs/V2.0000-dp0.04" / f)) << f;
  for (const char* col : {"keel_wetted_length_m", "chine_wetted_length_m", "lambda", "stagnation_angle_deg",
                          "whisker_spray_area_m2", "spray_mass_flux_kgps", "savitsky_lambda", "savitsky_lk_minus_lc_m",
                          "savitsky_stagnation_angle_deg"})
    EXPECT_FALSE(row[col].empty()) << col;
  const double LK = std::stod(row["keel_wetted_length_m"]), LC = std::stod(row["chine_wetted_length_m"]);
  EXPECT_GT(LK, 0.0);
  EXPECT_LE(LK, 0.8);
  EXPECT_LE(LC, LK);
  EXPECT_NEAR(std::stod(row["lambda"]), (LK + LC) / (2 * 0.2), 1e-3);
  // Running the same command again redoes nothing and writes the same results.
  const auto again = run_process(tow_args(out));
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(read_file((out / "results.csv").string()), csv);
  // The same folder with a changed tow file: refused (exit 2) before anything is touched.
  const auto changed = run_process(tow_args(out, {"--set", "hull.mass=3.5"}));
  EXPECT_EQ(changed.exit_code, 2) << changed.err;
  EXPECT_NE(changed.err.find("different tow file"), std::string::npos) << changed.err;
  EXPECT_EQ(read_file((out / "results.csv").string()), csv);
  // Killed (SIGKILL) mid-sweep, once the resistance run has a checkpoint, then the same command
  // again: the same results.csv and rig series byte for byte as the uninterrupted sweep.
  const fs::path killed = test_dir("killed");
  {
    froude::test::Process p(tow_args(killed));
    const fs::path ck = killed / "runs" / "V2.0000-dp0.04" / "checkpoints";
    const auto t0 = std::chrono::steady_clock::now();
    while (p.running() && (!fs::exists(ck) || fs::is_empty(ck)) &&
           std::chrono::steady_clock::now() - t0 < std::chrono::seconds(300))
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    p.signal(SIGKILL);
    const auto k = p.wait();
    ASSERT_EQ(k.signal, SIGKILL) << "the sweep ended before it was killed: " << k.err;
  }
  EXPECT_FALSE(fs::exists(killed / "results.csv"));
  const auto resumed = run_process(tow_args(killed));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(read_file((killed / "results.csv").string()), csv);
  EXPECT_EQ(read_file((killed / "runs/V2.0000-dp0.04/joints/rig.csv").string()),
            read_file((out / "runs/V2.0000-dp0.04/joints/rig.csv").string()));
  EXPECT_EQ(read_file((killed / "runs/V2.0000-dp0.04/loads/hull.csv").string()),
            read_file((out / "runs/V2.0000-dp0.04/loads/hull.csv").string()));
  fs::remove_all(killed);
  // The same outputs with the hull's CoG put below the tank floor (z < 0) in one row of its series:
  // re-read, the run is marked diverged (status and a line in the report), not reported as a result.
  {
    const fs::path hf = out / "runs/V2.0000-dp0.04/bodies/hull.csv";
    std::string body = read_file(hf.string());
    const std::size_t last = body.rfind('\n', body.size() - 2) + 1; // the last row
    std::size_t a = last;
    for (int k = 0; k < 3; ++k) a = body.find(',', a) + 1;              // time_s, x_m, y_m, then z_m
    const std::size_t b = body.find(',', a);
    body.replace(a, b - a, "-0.01");
    { std::ofstream(hf) << body; }
    const auto dived = run_process(tow_args(out));
    ASSERT_EQ(dived.exit_code, 0) << dived.err;
    EXPECT_EQ(first_row(read_file((out / "results.csv").string()))["status"], "diverged");
    EXPECT_NE(read_file((out / "report.md").string()).find("DIVERGED"), std::string::npos);
  }
  fs::remove_all(out);
}

// The equilibrium search end to end (three captive runs: the start at Savitsky's attitude and the
// two probes): each run held still, the probes one dp of heave and one degree of trim off the start,
// each after the first continuing the previous one's flow for time.continued_length (0.1 s here),
// equilibrium.csv and the results row of the best run; a second call redoes nothing.
TEST(TowChain, EquilibriumSearchRunsHeldCaptiveRuns) {
  const fs::path out = test_dir("equilibrium");
  const std::vector<std::string> set = {"--set", "hull.mode=equilibrium", "--set", "hull.max_iterations=3",
                                        "--set", "time.continued_length=0.1", "--set", "time.continued_average_from=0.05"};
  const auto r = run_process(tow_args(out, set));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string eq = read_file((out / "equilibrium.csv").string());
  std::vector<std::map<std::string, std::string>> rows;
  {
    std::stringstream in(eq);
    std::string header, line;
    std::getline(in, header);
    while (std::getline(in, line)) rows.push_back(first_row(header + "\n" + line + "\n"));
  }
  ASSERT_EQ(rows.size(), 3u) << eq;
  // The heave probe one dp, up where the lift exceeds the weight; the trim probe one degree.
  const double lift0 = std::stod(rows[0]["lift_minus_weight_N"]);
  EXPECT_NEAR(std::stod(rows[1]["heave_m"]) - std::stod(rows[0]["heave_m"]), (lift0 >= 0 ? 1 : -1) * 0.04, 1e-6);
  EXPECT_NEAR(std::stod(rows[2]["trim_deg"]) - std::stod(rows[0]["trim_deg"]), 1.0, 1e-4);
  for (auto& row : rows) EXPECT_TRUE(std::isfinite(std::stod(row["lift_minus_weight_N"])));
  // Held: the CoG never moves in a captive run.
  const std::string body = read_file((out / "runs/V2.0000-dp0.04-eq1/bodies/hull.csv").string());
  std::stringstream b(body);
  std::string line;
  std::getline(b, line);
  std::set<std::string> z;
  while (std::getline(b, line)) {
    std::stringstream ls(line);
    std::string cell;
    for (int k = 0; k < 4 && std::getline(ls, cell, ','); ++k)
      if (k == 3) z.insert(cell);
  }
  EXPECT_EQ(z.size(), 1u);
  // eq1 continues eq0's flow from its end (0.3 s) to 0.4 s, eq2 eq1's to 0.5 s.
  for (int k = 1; k <= 2; ++k) {
    const std::string run = fmt::format("runs/V2.0000-dp0.04-eq{}/", k);
    EXPECT_NE(read_file((out / run / "case.yaml").string()).find(fmt::format("continue_from: ../V2.0000-dp0.04-eq{}\n", k - 1)),
              std::string::npos);
    const std::string f = (out / run / "bodies/hull.csv").string();
    const auto t = froude::read_csv_table(f).column("time_s", f);
    EXPECT_NEAR(t.front(), 0.2 + 0.1 * k, 0.005) << run;
    EXPECT_NEAR(t.back(), 0.3 + 0.1 * k, 0.005) << run;
    EXPECT_NE(read_file((out / run / "run.log").string()).find("continues the flow of"), std::string::npos);
  }
  auto row = first_row(read_file((out / "results.csv").string()));
  EXPECT_EQ(row["mode"], "equilibrium");
  EXPECT_EQ(row["equilibrium_runs"], "3");
  // Not converged in three runs: the row is the run with the smallest residuals in units of the
  // tolerances (1 % of the weight, 0.5 % of weight x L_OA), not merely the last.
  {
    const froude::TowConfig c =
        froude::parse_tow(read_file(source_path("tests/data/tow/tiny.yaml")), "tiny.yaml", {"hull.mode=equilibrium"});
    const froude::TowHullModel hull = froude::make_tow_hull(c);
    const double w = c.hull.mass * froude::gravity_of(c);
    std::size_t best = 0;
    auto size = [&](std::size_t k) {
      return std::hypot(std::stod(rows[k]["lift_minus_weight_N"]) / (froude::kEquilibriumLift * w),
                        std::stod(rows[k]["moment_towing_point_Nm"]) / (froude::kEquilibriumMoment * w * hull.loa));
    };
    for (std::size_t k = 1; k < rows.size(); ++k)
      if (size(k) < size(best)) best = k;
    EXPECT_EQ(row["equilibrium_row_run"], std::to_string(best));
    EXPECT_EQ(row["equilibrium_converged"], "false");
    EXPECT_NEAR(std::stod(row["trim_deg"]), std::stod(rows[best]["trim_deg"]), 1e-4);
    EXPECT_NEAR(std::stod(row["heave_m"]), std::stod(rows[best]["heave_m"]), 1e-6);
  }
  EXPECT_NE(read_file((out / "report.md").string()).find("## Equilibrium search"), std::string::npos);
  const std::string csv = read_file((out / "results.csv").string());
  const auto stamp = fs::last_write_time(out / "runs/V2.0000-dp0.04-eq2/summary.json");
  const auto again = run_process(tow_args(out, set));
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(fs::last_write_time(out / "runs/V2.0000-dp0.04-eq2/summary.json"), stamp); // not rerun
  EXPECT_FALSE(fs::exists(out / "runs/V2.0000-dp0.04-eq3"));
  EXPECT_EQ(read_file((out / "results.csv").string()), csv);
  // The row's settling time counts from its own run's start (eq2 runs from 0.4 to 0.5 s; its
  // samples end within one output interval, 0.005 s, of that).
  EXPECT_GE(std::stod(row["settling_time_s"]), 0.0);
  EXPECT_LE(std::stod(row["settling_time_s"]), 0.105);
  // A run folder held elsewhere than this search asks (as another version of the search would
  // have made it) is refused with exit 2, not read as this search's run.
  {
    const fs::path c2 = out / "runs/V2.0000-dp0.04-eq2/case.yaml";
    std::string text = read_file(c2.string());
    std::ofstream(c2) << text << "# held elsewhere\n";
    const auto stale = run_process(tow_args(out, set));
    EXPECT_EQ(stale.exit_code, 2) << stale.err;
    EXPECT_NE(stale.err.find("V2.0000-dp0.04-eq2"), std::string::npos) << stale.err;
  }
  fs::remove_all(out);
}

TEST(TowChain, PlanRunsNothing) {
  const fs::path out = test_dir("plan");
  const auto r = run_process(tow_args(out, {"--plan"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(TowChain, BadTowFilesExitTwoAndWriteNothing) {
  const fs::path out = test_dir("bad");
  for (const std::vector<std::string>& set :
       {std::vector<std::string>{"--set", "hull.cog=[9,9,9]"}, {"--set", "physics.alpa=0.1"},
        {"--set", "speeds=[-1]"}, {"--set", "resolutions=[0.0131, 0.0077]"}, {"--set", "hull.mesh=none.stl"},
        {"--only-speed", "7"}}) {
    const auto r = run_process(tow_args(out, set));
    EXPECT_EQ(r.exit_code, 2) << set[1] << ": " << r.err;
    EXPECT_NE(r.err.find("tiny.yaml"), std::string::npos) << r.err; // names the tow file
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(out)) << set[1];
  }
  const auto missing = run_process({FROUDE_BINARY, "tow", "/nonexistent/t.yaml", "-o", out.string()});
  EXPECT_EQ(missing.exit_code, 2) << missing.err;
  EXPECT_NE(missing.err.find("/nonexistent/t.yaml: cannot read the tow file"), std::string::npos) << missing.err;
  EXPECT_FALSE(fs::exists(out));
}

} // namespace
