// `mpirun -np N froude run` (issue 17): the 3-D dam break on 3 ranks writes the same gauges, text
// for text, and the same final particles, value for value, as on one rank; a run checkpointed on
// 2 ranks and resumed on 3 ends where the uninterrupted run does. Snapshots are pieces joined by a
// .pvtp that the .pvd lists. Reference: the one-rank run of the same build (tolerance 0).
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "froude/io/vtp_reader.hpp"
#include "process.hpp"
#include "test_support.hpp"

namespace {

namespace fs = std::filesystem;
using froude::test::read_file;
using froude::test::run_process;

std::string work_dir() {
  const fs::path d = fs::temp_directory_path() / ("froude_partitioned_cli_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d.string();
}

std::vector<std::string> froude_run(int ranks, const std::string& out, double end_time, bool resume = false) {
  std::vector<std::string> a;
  if (ranks > 0)
    a = {FROUDE_MPIEXEC, "-np", std::to_string(ranks), "--oversubscribe", "--allow-run-as-root", "--bind-to", "none",
         "-x", "OMP_NUM_THREADS=1"};
  for (const std::string& s :
       {std::string(FROUDE_BINARY), std::string("run"), froude::test::source_path("cases/dambreak-3d.yaml"),
        std::string("--dp"), std::string("0.05"), std::string("--set"), std::string("output_interval=0.01"),
        std::string("--end-time"), std::to_string(end_time), std::string("-o"), out})
    a.push_back(s);
  if (resume) a.push_back("--resume");
  return a;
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
  for (const char* g : {"h_x0496", "h_x2638", "P1"})
    EXPECT_EQ(read_file(one + "/gauges/" + g + ".csv"), read_file(split + "/gauges/" + g + ".csv")) << "gauge " << g;
  EXPECT_EQ(last_snapshot(one), last_snapshot(split));
  // And back on one rank: the three parts merge.
  r = run_process(froude_run(0, split, 0.025, true));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  fs::remove_all(dir);
}

TEST(PartitionedCli, BodiesOnSeveralRanksAreRefusedWithExitCode2) {
  const std::string dir = work_dir();
  std::vector<std::string> a = {FROUDE_MPIEXEC, "-np", "2", "--oversubscribe", "--allow-run-as-root", "-x",
                                "OMP_NUM_THREADS=1", FROUDE_BINARY, "run",
                                froude::test::source_path("cases/floating-box-2d.yaml"), "-o", dir + "/box"};
  const auto r = run_process(a);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("floating bodies"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/box")) << "bad input must not leave a folder";
  fs::remove_all(dir);
}

} // namespace
