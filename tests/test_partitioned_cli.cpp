// `mpirun -np N froude run`: the 3-D dam break on 3 ranks writes the same gauges, text
// for text, and the same final particles, value for value, as on one rank; a run checkpointed on
// 2 ranks and resumed on 3 ends where the uninterrupted run does. Snapshots are pieces joined by a
// .pvtp that the .pvd lists. Reference: the one-rank run of the same build (tolerance 0).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "froude/io/vtp_reader.hpp"
#include "process.hpp"
#include "test_support.hpp"
#include "tow_test_support.hpp"

namespace {

namespace fs = std::filesystem;
using froude::test::json_number;
using froude::test::read_file;
using froude::test::run_process;

std::string work_dir() {
  const fs::path d = froude::test::process_scratch("froude_partitioned_cli");
  fs::create_directories(d);
  return d.string();
}

// froude with `args`, under mpirun on `ranks` ranks (one thread each); ranks 0: no mpirun.
std::vector<std::string> froude_on(int ranks, const std::vector<std::string>& args) {
  std::vector<std::string> a;
  if (ranks > 0)
    a = {FROUDE_MPIEXEC, "-np", std::to_string(ranks), "--oversubscribe", "--allow-run-as-root", "--bind-to", "none",
         "-x", "OMP_NUM_THREADS=1"};
  a.push_back(FROUDE_BINARY);
  a.insert(a.end(), args.begin(), args.end());
  return a;
}

std::vector<std::string> froude_run(int ranks, const std::string& out, double end_time, bool resume = false) {
  std::vector<std::string> a = {"run", froude::test::source_path("cases/dambreak-3d.yaml"), "--dp", "0.05", "--set",
                                "output_interval=0.01", "--end-time", std::to_string(end_time), "-o", out};
  if (resume) a.push_back("--resume");
  return froude_on(ranks, a);
}

// Every particle of the last snapshot (a .vtp or the pieces of a .pvtp), by id: x, z, vx, rho.
std::map<std::uint32_t, std::vector<double>> last_snapshot(const std::string& out) {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(fs::path(out) / "snapshots"))
    if (e.path().extension() == ".vtp") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  const std::string last_stem = fs::path(files.back()).stem().string().substr(0, 15); // particles_NNNNN
  std::map<std::uint32_t, std::vector<double>> out_map;
  for (const auto& f : files) {
    if (fs::path(f).stem().string().substr(0, 15) != last_stem) continue;
    const froude::io::VtpData d = froude::io::read_vtp(f);
    const auto& pos = d.at("position", f).values;
    const auto& vel = d.at("velocity", f).values;
    const auto& rho = d.at("density", f).values;
    const auto& id = d.at("id", f).values;
    for (std::size_t i = 0; i < d.points; ++i)
      out_map[std::uint32_t(id[i])] = {pos[3 * i], pos[3 * i + 2], vel[3 * i], rho[i]};
  }
  return out_map;
}

TEST(PartitionedCli, ThreeRanksWriteWhatOneRankWrites) {
  const std::string dir = work_dir(), one = dir + "/one", three = dir + "/three";
  ASSERT_EQ(run_process(froude_run(0, one, 0.02)).exit_code, 0);
  const auto r = run_process(froude_run(3, three, 0.02));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* g : {"h_x0496", "h_x2638", "P1", "P5"}) {
    const std::string a = read_file(one + "/gauges/" + g + ".csv"), b = read_file(three + "/gauges/" + g + ".csv");
    EXPECT_GT(a.size(), 100u) << g;
    EXPECT_EQ(a, b) << "gauge " << g;
  }
  const auto p1 = last_snapshot(one), p3 = last_snapshot(three);
  EXPECT_EQ(p1.size(), p3.size());
  EXPECT_EQ(p1, p3) << "the final snapshots differ";
  const std::string pvd = read_file(three + "/snapshots/particles.pvd");
  EXPECT_NE(pvd.find("particles_00002.pvtp"), std::string::npos);
  const std::string pvtp = read_file(three + "/snapshots/particles_00002.pvtp");
  EXPECT_NE(pvtp.find("particles_00002_r0002.vtp"), std::string::npos);
  const std::string summary = read_file(three + "/summary.json");
  EXPECT_NE(summary.find("\"ranks\": 3"), std::string::npos) << summary;
  EXPECT_NE(summary.find("rank_communication_s"), std::string::npos);
  fs::remove_all(dir);
}

TEST(PartitionedCli, CheckpointOnTwoRanksResumesOnThree) {
  const std::string dir = work_dir(), one = dir + "/one", split = dir + "/split";
  ASSERT_EQ(run_process(froude_run(0, one, 0.02)).exit_code, 0);
  auto r = run_process(froude_run(2, split, 0.01)); // ends with a checkpoint (2 parts)
  ASSERT_EQ(r.exit_code, 0) << r.err;
  bool parts = false;
  for (const auto& e : fs::directory_iterator(fs::path(split) / "checkpoints"))
    parts = parts || (e.is_directory() && fs::exists(e.path() / "rank_00001.h5"));
  EXPECT_TRUE(parts) << "no checkpoint parts";
  r = run_process(froude_run(3, split, 0.02, true));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // It did resume (a run that found no checkpoint would start again from t = 0 and end the same).
  const std::string log = read_file(split + "/run.log");
  EXPECT_NE(log.find("resumed from"), std::string::npos) << log;
  EXPECT_EQ(log.find("skipping checkpoint"), std::string::npos) << log;
  for (const char* g : {"h_x0496", "h_x2638", "P1"})
    EXPECT_EQ(read_file(one + "/gauges/" + g + ".csv"), read_file(split + "/gauges/" + g + ".csv")) << "gauge " << g;
  EXPECT_EQ(last_snapshot(one), last_snapshot(split));
  // And back on one rank: the three parts merge.
  r = run_process(froude_run(0, split, 0.025, true));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_file(split + "/run.log").find("skipping checkpoint"), std::string::npos);
  fs::remove_all(dir);
}

// Refinement levels on several ranks: the channel (inlet and outlet on the coarse level, daughters
// crossing the cuts) on 2 ranks writes one rank's gauges, text for text, and its summary counts;
// each level's snapshot is a .pvtp of the ranks' pieces, the levels the parts of one .pvd entry. A
// checkpoint written on 2 ranks (one file, every level gathered) resumes on 3 and on 1 and ends
// where the uninterrupted run does. The following wedge (its body on the fine level) on 2 ranks
// moves as on one, to the bit.
TEST(PartitionedCli, RefinedRunsOnRanksAsOnOne) {
  const std::string dir = work_dir();
  auto run = [&](int ranks, const char* file, const std::string& out, double end, bool resume) {
    std::vector<std::string> a = {"run", froude::test::source_path(file), "--set", "output_interval=0.02", "--set",
                                  "gauges=[{name: u_box, type: velocity, point: [1.4, 0.3], component: x}, "
                                  "{name: level, type: level, position: [1.4]}, {name: vmax, type: max_velocity}]",
                                  "--end-time", std::to_string(end), "-o", out};
    if (ranks == 0) a.insert(a.end(), {"--threads", "1"});
    if (resume) a.push_back("--resume");
    const auto r = run_process(froude_on(ranks, a));
    EXPECT_EQ(r.exit_code, 0) << r.err;
  };
  const char* channel = "tests/data/refinement/channel-2d.yaml";
  const std::string one = dir + "/refined_one", two = dir + "/refined_two";
  run(0, channel, one, 0.08, false);
  run(2, channel, two, 0.08, false);
  auto same_gauges = [&](const std::string& other) {
    for (const char* g : {"u_box", "level", "vmax"}) {
      const std::string a = read_file(one + "/gauges/" + g + ".csv");
      EXPECT_GT(a.size(), 50u) << g;
      EXPECT_EQ(a, read_file(other + "/gauges/" + g + ".csv")) << other << ": gauge " << g;
    }
    const std::string a = read_file(one + "/summary.json"), b = read_file(other + "/summary.json");
    for (const char* key : {"particle_steps", "level0_particles", "level1_particles", "level1_daughters",
                            "level1_removed", "fluid_mass_end_kg", "particles_in", "particles_out"})
      EXPECT_EQ(json_number(a, key), json_number(b, key)) << other << ": " << key;
  };
  same_gauges(two);
  const std::string pvd = read_file(two + "/snapshots/particles.pvd");
  EXPECT_NE(pvd.find("part=\"1\" file=\"particles_00004_level1.pvtp\""), std::string::npos) << pvd;
  const froude::io::VtpData fine = froude::io::read_vtp(two + "/snapshots/particles_00004_level1.pvtp");
  EXPECT_EQ(double(fine.points), json_number(read_file(two + "/summary.json"), "level1_particles"));
  for (int ranks : {3, 0}) {
    const std::string split = dir + "/refined_split" + std::to_string(ranks);
    run(2, channel, split, 0.04, false);
    run(ranks, channel, split, 0.08, true);
    EXPECT_NE(read_file(split + "/run.log").find("resumed from"), std::string::npos);
    same_gauges(split);
  }
  const char* wedge = "tests/data/refinement/wedge-drop-following-2d.yaml";
  run(0, wedge, dir + "/wedge_one", 0.01, false);
  run(2, wedge, dir + "/wedge_two", 0.01, false);
  EXPECT_EQ(read_file(dir + "/wedge_one/bodies/wedge.csv"), read_file(dir + "/wedge_two/bodies/wedge.csv"));
  fs::remove_all(dir);
}

// A refined tank (`tank.refinement: auto`: the Fridsma hull, its rig and its loads on the fine
// level, inlet and outlet on the coarse one; dp 0.025 / 0.05, the hydrostatic run and one speed cut
// short) on 2 ranks: results.csv, with the wetted surface read from the fine level's snapshot
// pieces, and the rig's reactions equal to the one-rank sweep's, text for text (7 s each here).
TEST(PartitionedCli, RefinedTowOnTwoRanksGivesTheOneRankResults) {
  const std::string dir = work_dir();
  auto tow = [&](int ranks, const std::string& out) {
    std::vector<std::string> a = {"tow", froude::test::source_path("tows/fridsma.yaml"), "-o", out, "--no-plots",
                                  "--only-speed", "4.493", "--set", "resolutions=[0.025]", "--set",
                                  "tank.refinement=auto", "--set", "time.end=0.02", "--set", "time.average_from=0.01",
                                  "--set", "time.hydrostatic_end=0.01", "--set", "time.hydrostatic_average_from=0.005"};
    if (ranks == 0) a.insert(a.end(), {"--threads", "1"});
    return run_process(froude_on(ranks, a));
  };
  ASSERT_EQ(tow(0, dir + "/refined_one").exit_code, 0);
  const auto r = tow(2, dir + "/refined_two");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string a = read_file(dir + "/refined_one/results.csv");
  EXPECT_NE(froude::test::first_row(a)["wetted_area_m2"], "");
  EXPECT_EQ(a, read_file(dir + "/refined_two/results.csv"));
  const std::string run = "/runs/V4.4930-dp0.025/";
  EXPECT_EQ(read_file(dir + "/refined_one" + run + "joints/rig.csv"), read_file(dir + "/refined_two" + run + "joints/rig.csv"));
  EXPECT_NE(read_file(dir + "/refined_two" + run + "summary.json").find("\"levels\": 2"), std::string::npos);
  fs::remove_all(dir);
}

// The numbers of a CSV file, row by row (the header skipped).
std::vector<std::vector<double>> csv_numbers(const std::string& path) {
  std::vector<std::vector<double>> rows;
  std::istringstream in(read_file(path));
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<double> r;
    std::istringstream cells(line);
    for (std::string c; std::getline(cells, c, ',');) r.push_back(std::stod(c));
    rows.push_back(r);
  }
  return rows;
}

TEST(PartitionedCli, FloatingBoxOnThreeRanksMovesAsOnOne) {
  const std::string dir = work_dir();
  auto box = [&](int ranks, const std::string& out) {
    return run_process(froude_on(ranks, {"run", froude::test::source_path("cases/floating-box-2d.yaml"), "--dp", "0.02",
                                         "--end-time", "0.1", "-o", out}));
  };
  ASSERT_EQ(box(0, dir + "/one").exit_code, 0);
  const auto r = box(3, dir + "/three");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The body's motion: byte for byte (its load is summed cell by cell in the whole domain's order).
  const std::string b1 = read_file(dir + "/one/bodies/box.csv");
  EXPECT_GT(b1.size(), 1000u);
  EXPECT_EQ(b1, read_file(dir + "/three/bodies/box.csv"));
  EXPECT_EQ(read_file(dir + "/one/gauges/level_left.csv"), read_file(dir + "/three/gauges/level_left.csv"));
  // The pressure / viscous split is summed over the ranks: equal to round-off (1e-9 relative).
  const auto l1 = csv_numbers(dir + "/one/loads/box.csv"), l3 = csv_numbers(dir + "/three/loads/box.csv");
  ASSERT_EQ(l1.size(), l3.size());
  for (std::size_t i = 0; i < l1.size(); ++i) {
    ASSERT_EQ(l1[i].size(), l3[i].size());
    for (std::size_t k = 0; k < l1[i].size(); ++k)
      EXPECT_NEAR(l1[i][k], l3[i][k], 1e-9 * (1 + std::fabs(l1[i][k]))) << "row " << i << " column " << k;
  }
  fs::remove_all(dir);
}

// A run continuing another's flow with its held box moved one dp down (continue_from, what an
// equilibrium search's later runs do): on three ranks from the one-rank run's checkpoint (every
// rank reads it whole) and from a two-rank run's (each rank takes its share of the parts, the
// box joins on rank 0), the box's loads and the gauge are those of the one-rank run, byte for byte.
TEST(PartitionedCli, ContinuedFlowOnThreeRanksAsOnOne) {
  const std::string dir = work_dir();
  auto box_case = [](double bottom, double end, const std::string& from) {
    return "name: held-box\ndimensions: 2\ndp: 0.02\nend_time: " + std::to_string(end) +
           "\noutput_interval: 0\nphysics: {coefsound: 20, boundary: mdbc, hydrostatic_walls: true}\n"
           "geometry:\n  - wall: {min: [0, 0], max: [2.0, 1.0], faces: [left, right, bottom], layers: 3}\n"
           "  - fluid: {min: [0, 0], max: [2.0, 0.6]}\n"
           "bodies:\n  - name: box\n    box: {min: [0.8, " + std::to_string(bottom) + "], max: [1.2, " +
           std::to_string(bottom + 0.2) + "]}\n    density: 500\nfloating: {hold: 100, output_interval: 0.002}\n"
           "gauges:\n  - {name: level_left, type: level, position: [0.4], interval: 0.002}\n" +
           (from.empty() ? "" : "continue_from: ../" + from + "\n");
  };
  auto run = [&](int ranks, const std::string& name, const std::string& text) {
    fs::create_directories(dir + "/" + name);
    const std::string file = dir + "/" + name + "/case.yaml";
    std::ofstream(file) << text;
    return run_process(froude_on(ranks, {"run", file, "-o", dir + "/" + name}));
  };
  ASSERT_EQ(run(0, "a1", box_case(0.56, 0.05, "")).exit_code, 0);
  auto r = run(2, "a2", box_case(0.56, 0.05, ""));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_EQ(run(0, "b1", box_case(0.54, 0.1, "a1")).exit_code, 0);
  r = run(3, "b3", box_case(0.54, 0.1, "a1"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run(3, "b3parts", box_case(0.54, 0.1, "a2"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string b1 = read_file(dir + "/b1/bodies/box.csv");
  EXPECT_GT(b1.size(), 1000u);
  for (const char* other : {"b3", "b3parts"}) {
    EXPECT_EQ(read_file(dir + "/" + other + "/bodies/box.csv"), b1) << other;
    EXPECT_EQ(read_file(dir + "/" + other + "/gauges/level_left.csv"), read_file(dir + "/b1/gauges/level_left.csv"))
        << other;
  }
  EXPECT_NE(read_file(dir + "/b3parts/run.log").find("continues the flow of"), std::string::npos);
  fs::remove_all(dir);
}

TEST(PartitionedCli, TinyTowOnTwoRanksGivesTheOneRankResults) {
  // The towing tank (hull on the slider-plus-hinge rig, inlet, outlet, symmetry plane): every run
  // of the sweep partitioned over 2 ranks; results.csv (resistance, trim, heave, the wetted
  // surface and spray read back from the snapshot pieces) equal to the one-rank sweep's, text for text.
  // The device backend on 2 ranks against the same one-rank CPU sweep, within the device's
  // tolerances of the tow (resistance 0.5 %, trim 0.02 deg, heave 0.05 dp). Measured: 1.7884 N,
  // trim 2.351 deg and heave 2.49693 mm on both.
  const std::string dir = work_dir();
  auto tow = [&](int ranks, const std::string& out, std::vector<std::string> extra = {}) {
    std::vector<std::string> a = {"tow", froude::test::source_path("tests/data/tow/tiny.yaml"), "-o", out, "--no-plots"};
    a.insert(a.end(), extra.begin(), extra.end());
    return run_process(froude_on(ranks, a));
  };
  ASSERT_EQ(tow(0, dir + "/one").exit_code, 0);
  const auto r = tow(2, dir + "/two");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string a = read_file(dir + "/one/results.csv"), b = read_file(dir + "/two/results.csv");
  EXPECT_GT(a.size(), 200u);
  EXPECT_EQ(a, b);
  EXPECT_EQ(read_file(dir + "/one/runs/V2.0000-dp0.04/joints/rig.csv"),
            read_file(dir + "/two/runs/V2.0000-dp0.04/joints/rig.csv"));

  const auto d = tow(2, dir + "/device", {"--backend", "device"});
  ASSERT_EQ(d.exit_code, 0) << d.err;
  auto ra = froude::test::first_row(a), rd = froude::test::first_row(read_file(dir + "/device/results.csv"));
  ASSERT_EQ(rd["status"], "finished");
  const double R = std::stod(ra["resistance_N"]);
  EXPECT_NEAR(std::stod(rd["resistance_N"]), R, 0.005 * R);
  EXPECT_NEAR(std::stod(rd["trim_deg"]), std::stod(ra["trim_deg"]), 0.02);
  EXPECT_NEAR(std::stod(rd["heave_m"]), std::stod(ra["heave_m"]), 0.05 * 0.04);
  EXPECT_NE(read_file(dir + "/device/runs/V2.0000-dp0.04/summary.json").find("\"backend\": \"device\""),
            std::string::npos);
  fs::remove_all(dir);
}

TEST(PartitionedCli, DeviceBackendOnTwoRanksEndsWhereOneRankDoes) {
  // The device backend cut into slabs: halos and migrants through its host copy. Within a cell the
  // device keeps particles in the order they came, so the sums' rounding differs from the one-rank
  // run's: every particle within 5e-4 dp and its density within 5e-4 of the largest density
  // change (the device's tolerances against the CPU backend, tests/device_test_support.hpp).
  const std::string dir = work_dir();
  auto run = [&](int ranks, const std::string& out) {
    return run_process(froude_on(ranks, {"run", froude::test::source_path("cases/dambreak-2d.yaml"), "--dp", "0.04",
                                         "--backend", "device", "--end-time", "0.1", "-o", out}));
  };
  ASSERT_EQ(run(0, dir + "/one").exit_code, 0);
  const auto r = run(2, dir + "/two");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string summary = read_file(dir + "/two/summary.json");
  EXPECT_NE(summary.find("\"ranks\": 2"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"backend\": \"device\""), std::string::npos) << summary;
  const auto one = last_snapshot(dir + "/one"), two = last_snapshot(dir + "/two");
  ASSERT_EQ(one.size(), two.size());
  const double dp = 0.04, rho0 = 1000;
  double drho = 1e-3 * rho0;
  for (const auto& [id, v] : one) drho = std::max(drho, std::fabs(v[3] - rho0));
  double dx = 0, dr = 0;
  for (const auto& [id, v] : one) {
    const auto it = two.find(id);
    ASSERT_NE(it, two.end()) << "particle " << id;
    dx = std::max(dx, std::hypot(v[0] - it->second[0], v[1] - it->second[1]) / dp);
    dr = std::max(dr, std::fabs(v[3] - it->second[3]) / drho);
  }
  std::printf("device on 2 ranks against 1: position %.2e dp, density %.2e\n", dx, dr);
  EXPECT_LT(dx, 5e-4);
  EXPECT_LT(dr, 5e-4);
  fs::remove_all(dir);
}

TEST(PartitionedCli, OpenBoundaryFacingAlongZIsRefusedWithExitCode2) {
  // Slabs are cut along x: a zone facing along z would cross every cut.
  const std::string dir = work_dir();
  const auto r = run_process(froude_on(2, {"run", froude::test::source_path("cases/channel-2d.yaml"), "--set",
                                            "open_boundaries.0.direction=[0, 1]", "-o", dir + "/channel"}));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("does not face along x"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/channel")) << "bad input must not leave a folder";
  fs::remove_all(dir);
}

} // namespace
