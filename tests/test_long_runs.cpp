// Long runs that survive: a run stopped and resumed, killed with SIGKILL, interrupted
// with SIGTERM, or resumed past a corrupt checkpoint gives gauge CSVs and snapshot files that are
// byte-identical to an uninterrupted run; instabilities and a full disk stop the run with a clear
// message and exit code. The case is the 2-D dam break (cases/dambreak-2d.yaml) at dp = 0.05 m,
// run to 0.4 s on one thread (about 1.5 s; 20 times that in the sanitizer build), as the issue's
// test names.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <thread>

#include "process.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using froude::test::Process;
using froude::test::ProcessResult;
using froude::test::read_file;
using froude::test::run_process;

namespace {

fs::path test_dir(const std::string& name) {
  const fs::path d = froude::test::process_scratch("froude_long_runs") / name;
  fs::remove_all(d);
  fs::create_directories(d.parent_path());
  return d;
}

std::vector<std::string> run_args(const fs::path& out, double end_time, std::vector<std::string> extra = {}) {
  std::vector<std::string> a{FROUDE_BINARY, "run", froude::test::source_path("cases/dambreak-2d.yaml"), "--dp", "0.05",
                             "--threads", "1", "--end-time", std::to_string(end_time), "-o", out.string()};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

// Every file under gauges/ and snapshots/ of `a` exists in `b` with the same bytes, and the
// other way round.
void expect_same_outputs(const fs::path& a, const fs::path& b) {
  std::size_t files = 0;
  for (const char* sub : {"gauges", "snapshots"}) {
    for (const auto& e : fs::directory_iterator(a / sub)) {
      const fs::path other = b / sub / e.path().filename();
      ASSERT_TRUE(fs::exists(other)) << other;
      EXPECT_TRUE(read_file(e.path().string()) == read_file(other.string())) << "differs: " << other;
      ++files;
    }
    EXPECT_EQ(std::distance(fs::directory_iterator(a / sub), fs::directory_iterator{}),
              std::distance(fs::directory_iterator(b / sub), fs::directory_iterator{}))
        << sub;
  }
  EXPECT_GE(files, 10u); // 2 gauges, the .pvd and 9 snapshots at 0.05 s intervals
}

fs::path reference_run() {
  const fs::path ref = test_dir("reference");
  const ProcessResult r = run_process(run_args(ref, 0.4));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return ref;
}

std::vector<fs::path> checkpoints(const fs::path& out) {
  std::vector<fs::path> v;
  if (!fs::exists(out / "checkpoints")) return v;
  for (const auto& e : fs::directory_iterator(out / "checkpoints"))
    if (e.path().extension() == ".h5") v.push_back(e.path());
  std::sort(v.begin(), v.end());
  return v;
}

// Waits until the run has written at least one checkpoint (or has ended, or 120 s have passed).
void wait_for_checkpoint(const fs::path& out, Process& p) {
  const auto t0 = std::chrono::steady_clock::now();
  while (checkpoints(out).empty() && p.running() && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(120))
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
}

// Starts the 0.4 s run with checkpoints every 0.05 s, sends `sig` once the first checkpoint is
// on disk (plus `delay`), and waits for the process to end.
ProcessResult signal_after_first_checkpoint(const fs::path& out, int sig, std::chrono::milliseconds delay) {
  Process p(run_args(out, 0.4, {"--checkpoint-every", "0.05"}));
  wait_for_checkpoint(out, p);
  std::this_thread::sleep_for(delay);
  p.signal(sig);
  return p.wait();
}

std::string summary_status(const fs::path& out) {
  const std::string s = read_file((out / "summary.json").string());
  const auto p = s.find("\"status\": \"");
  return p == std::string::npos ? "" : s.substr(p + 11, s.find('"', p + 11) - p - 11);
}

} // namespace

TEST(LongRuns, StopAndResumeMatchesUninterruptedRun) {
  const fs::path ref = reference_run();
  const fs::path out = test_dir("resume");
  ProcessResult r = run_process(run_args(out, 0.2));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_EQ(checkpoints(out).size(), 1u) << "a finished run checkpoints its final state";
  r = run_process(run_args(out, 0.4, {"--resume"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("resumed from"), std::string::npos) << r.err;
  EXPECT_EQ(summary_status(out), "finished");
  expect_same_outputs(ref, out);
}

// A checkpoint continued on the other backend (the CPU's on the device): accepted, and the run
// finishes there (its state against the CPU's: DeviceBackend.ContinuesAcrossBackends).
TEST(LongRuns, ResumesOnTheOtherBackend) {
  const fs::path out = test_dir("other_backend");
  ProcessResult r = run_process(run_args(out, 0.1));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_process(run_args(out, 0.2, {"--resume", "--backend", "device"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("resumed from"), std::string::npos) << r.err;
  EXPECT_EQ(summary_status(out), "finished");
  EXPECT_NE(read_file((out / "summary.json").string()).find("\"backend\": \"device\""), std::string::npos);
}

TEST(LongRuns, OpenBoundaryRunResumesIdentically) {
  // Particles created and removed by the inlet and outlet: ids, kinds and counters must survive.
  auto args = [](const fs::path& out, double end, std::vector<std::string> extra = {}) {
    std::vector<std::string> a{FROUDE_BINARY, "run", froude::test::source_path("cases/channel-2d.yaml"), "--dp", "0.05",
                               "--threads", "1", "--end-time", std::to_string(end), "-o", out.string(),
                               "--set", "output_interval=0.05"};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  const fs::path ref = test_dir("channel_reference"), out = test_dir("channel_resume");
  ProcessResult r = run_process(args(ref, 0.5));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_process(args(out, 0.25));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_process(args(out, 0.5, {"--resume"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_same_outputs(ref, out);
  const std::string a = read_file((ref / "summary.json").string()), b = read_file((out / "summary.json").string());
  for (const char* key : {"\"particles_in\"", "\"particles_out\"", "\"particles\""}) {
    const auto pa = a.find(key), pb = b.find(key);
    ASSERT_NE(pa, std::string::npos) << key;
    EXPECT_EQ(a.substr(pa, a.find(',', pa) - pa), b.substr(pb, b.find(',', pb) - pb)) << key;
  }
}

TEST(LongRuns, SigkillMidRunThenResumeMatches) {
  const fs::path ref = reference_run();
  const fs::path out = test_dir("sigkill");
  // 100 ms after the first checkpoint: somewhere in a later step.
  const ProcessResult killed = signal_after_first_checkpoint(out, SIGKILL, std::chrono::milliseconds(100));
  ASSERT_EQ(killed.signal, SIGKILL) << "the run ended before it was killed: " << killed.err;
  ASSERT_FALSE(checkpoints(out).empty());
  const ProcessResult r = run_process(run_args(out, 0.4, {"--resume"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_same_outputs(ref, out);
}

TEST(LongRuns, SigtermCheckpointsAndExitsThree) {
  const fs::path ref = reference_run();
  const fs::path out = test_dir("sigterm");
  const ProcessResult stopped = signal_after_first_checkpoint(out, SIGTERM, std::chrono::milliseconds(0));
  ASSERT_EQ(stopped.exit_code, 3) << stopped.err;
  EXPECT_NE(stopped.err.find("interrupted by signal 15"), std::string::npos) << stopped.err;
  // The checkpoint named in the message holds the step it stopped at (written then, or by the
  // interval checkpoint of that same step).
  const auto ps = stopped.err.find("(step "), pc = stopped.err.find("; checkpoint ");
  ASSERT_NE(ps, std::string::npos) << stopped.err;
  ASSERT_NE(pc, std::string::npos) << stopped.err;
  const long step = std::stol(stopped.err.substr(ps + 6));
  char name[32];
  std::snprintf(name, sizeof name, "checkpoint_%012ld.h5", step);
  EXPECT_NE(stopped.err.find(name, pc), std::string::npos) << stopped.err;
  EXPECT_TRUE(fs::exists(out / "checkpoints" / name));
  EXPECT_EQ(summary_status(out), "interrupted");
  const ProcessResult r = run_process(run_args(out, 0.4, {"--resume"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_same_outputs(ref, out);
}

TEST(LongRuns, CorruptNewestCheckpointFallsBackToPrevious) {
  const fs::path ref = reference_run();
  const fs::path out = test_dir("corrupt");
  ProcessResult r = run_process(run_args(out, 0.2, {"--checkpoint-every", "0.05"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto all = checkpoints(out);
  ASSERT_EQ(all.size(), 3u); // keep: 3 (the default)
  {
    // Flip bytes in the middle of the newest: HDF5 still opens it, the checksum must catch it.
    std::fstream f(all.back(), std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(std::streamoff(fs::file_size(all.back()) / 2));
    f.write("\xde\xad\xbe\xef", 4);
  }
  fs::resize_file(all[1], fs::file_size(all[1]) / 3); // and truncate the one before it
  r = run_process(run_args(out, 0.4, {"--resume"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("checksum mismatch"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("not a readable HDF5 file"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("resumed from " + all[0].string()), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(all.back().string() + ".corrupt"));
  expect_same_outputs(ref, out);
}

TEST(LongRuns, WallClockCheckpointsAndKeepLimit) {
  // Every 0.15 s of wall time (0.0025 min) during a run of about 0.4 s; only the newest 2 stay.
  const fs::path out = test_dir("wall_clock");
  const ProcessResult r =
      run_process(run_args(out, 0.1, {"--checkpoint-wall-minutes", "0.0025", "--set", "checkpoints.keep=2"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("checkpoint (wall clock)"), std::string::npos) << r.err;
  const auto all = checkpoints(out);
  ASSERT_EQ(all.size(), 2u);
  // The newest holds the final state (written at the end, or by the wall clock on that same step).
  const std::string summary = read_file((out / "summary.json").string());
  const auto ps = summary.find("\"steps\": ");
  ASSERT_NE(ps, std::string::npos);
  char name[32];
  std::snprintf(name, sizeof name, "checkpoint_%012ld.h5", std::stol(summary.substr(ps + 9)));
  EXPECT_EQ(all.back().filename().string(), name);
}

TEST(LongRuns, ResumeWithoutCheckpointStartsAtZeroWithWarning) {
  const fs::path out = test_dir("no_checkpoint");
  const ProcessResult r = run_process(run_args(out, 0.02, {"--resume"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("warning: no valid checkpoint"), std::string::npos) << r.err;
  EXPECT_EQ(summary_status(out), "finished");
}

TEST(LongRuns, ResumeOfAnotherCaseIsRejected) {
  const fs::path out = test_dir("other_case");
  ProcessResult r = run_process(run_args(out, 0.02));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto args = run_args(out, 0.04, {"--resume", "--set", "physics.alpha=0.05"});
  r = run_process(args);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("only --end-time and --backend may change"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(LongRuns, InstabilityStopsWithReportAndNeighbourhood) {
  // A fixed step 20 times the stable one blows the dam break up within a few steps.
  const fs::path out = test_dir("unstable");
  const ProcessResult r = run_process(run_args(out, 0.4, {"--set", "physics.fixed_dt=0.003"}));
  EXPECT_EQ(r.exit_code, 5) << r.err;
  EXPECT_NE(r.err.find("unstable at step "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("at particle id "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("position ("), std::string::npos) << r.err;
  EXPECT_EQ(summary_status(out), "unstable");
  const std::string vtp = read_file((out / "instability" / "neighbourhood.vtp").string());
  EXPECT_NE(vtp.find("NumberOfPoints=\""), std::string::npos);
  EXPECT_EQ(vtp.find("NumberOfPoints=\"0\""), std::string::npos) << "the neighbourhood holds the particle";
}

TEST(LongRuns, TimeStepBelowDtminStops) {
  const fs::path out = test_dir("dtmin");
  const ProcessResult r = run_process(run_args(out, 0.4, {"--set", "physics.dtmin=0.001"}));
  EXPECT_EQ(r.exit_code, 5) << r.err;
  EXPECT_NE(r.err.find("time step below dtmin"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("unstable at step 1 "), std::string::npos) << r.err;
}

// Nothing half written: no temporary files, every CSV ends with a whole line, and every
// snapshot the .pvd names is complete.
void expect_nothing_half_written(const fs::path& out) {
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    EXPECT_NE(e.path().extension(), ".tmp") << e.path();
    if (e.path().extension() == ".csv") {
      const std::string s = read_file(e.path().string());
      ASSERT_FALSE(s.empty());
      EXPECT_EQ(s.back(), '\n') << e.path();
    }
  }
  const std::string pvd = read_file((out / "snapshots" / "particles.pvd").string());
  for (std::size_t p = pvd.find("file=\""); p != std::string::npos; p = pvd.find("file=\"", p + 1)) {
    const std::string name = pvd.substr(p + 6, pvd.find('"', p + 6) - p - 6);
    const std::string vtp = read_file((out / "snapshots" / name).string());
    EXPECT_TRUE(vtp.ends_with("</VTKFile>\n")) << name;
  }
}

// RLIMIT_FSIZE makes a write past the limit fail (EFBIG, first a short write) as a full disk
// would. Snapshots and checkpoints of this case are about 55 kB each.
TEST(LongRuns, FullDiskAtFirstSnapshotStopsCleanly) {
  const fs::path out = test_dir("disk_full_snapshot");
  const ProcessResult r = run_process(run_args(out, 0.4), 30'000);
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_NE(r.err.find("no space left"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no checkpoint could be written either"), std::string::npos) << r.err;
  EXPECT_EQ(summary_status(out), "output_failed");
  expect_nothing_half_written(out);
}

TEST(LongRuns, FullDiskInGaugeCsvCutsBackToWholeLines) {
  // No snapshots; the 1 ms front gauge grows past 3 kB: its flush is cut short mid-line.
  const fs::path out = test_dir("disk_full_csv");
  const ProcessResult r = run_process(run_args(out, 0.4, {"--set", "output_interval=0"}), 3'000);
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_NE(r.err.find("front.csv: write failed (no space left"), std::string::npos) << r.err;
  EXPECT_EQ(summary_status(out), "output_failed");
  expect_nothing_half_written(out);
  EXPECT_LE(fs::file_size(out / "gauges" / "front.csv"), 3'000u);
}
