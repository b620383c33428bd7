// Savitsky (1964) planing prediction. The Larsson and Eliasson worked example (Principles of Yacht
// Design, p. 204) against the published implementation's trim 4.1687 deg, lambda 1.8124, friction
// 6,461.3 N and resistance 13,325.2 N (0.1 %); the default long form for the Generic
// Prismatic Planing Hull against an independent implementation (tools/savitsky_reference.py,
// tests/data/savitsky/gpph-long-form.csv); the CLI's CSV and bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "froude/towtank/savitsky.hpp"
#include "process.hpp"
#include "test_support.hpp"

using namespace froude;

TEST(Savitsky, LarssonEliassonWorkedExample) {
  SavitskyInput in;
  in.variant = SavitskyVariant::larsson_eliasson;
  in.beam = 2.74; in.mass = 9750; in.lcg = 3.55; in.vcg = 1.145; in.deadrise_deg = 17.9;
  in.thrust_angle_deg = 3; in.thrust_offset = 0.49; in.rho = 1025; in.nu = 1.004e-6; in.g = 9.80665;
  const SavitskyPoint p = savitsky(in, 20.6);
  EXPECT_NEAR(p.trim_deg, 4.1687, 0.001 * 4.1687);
  EXPECT_NEAR(p.lambda, 1.8124, 0.001 * 1.8124);
  EXPECT_NEAR(p.friction, 6461.3, 0.001 * 6461.3);
  EXPECT_NEAR(p.resistance, 13325.2, 0.001 * 13325.2);
  EXPECT_EQ(p.warning, "");
  // Wetted lengths: mean lambda b, difference b tan(beta) / (pi tan(tau)).
  EXPECT_NEAR(0.5 * (p.keel_length + p.chine_length), p.lambda * in.beam, 1e-9);
  EXPECT_NEAR(p.keel_length - p.chine_length,
              in.beam * std::tan(17.9 * M_PI / 180) / (M_PI * std::tan(p.trim_deg * M_PI / 180)), 1e-9);
}

TEST(Savitsky, LongFormMatchesIndependentImplementation) {
  SavitskyInput in;
  in.beam = 0.6274; in.mass = 101.51; in.lcg = 0.8439; in.vcg = 0.1379; in.deadrise_deg = 17.2;
  in.spray = true;
  std::ifstream f(test::source_path("tests/data/savitsky/gpph-long-form.csv"));
  std::string line;
  int rows = 0;
  while (std::getline(f, line)) {
    if (line.empty() || line[0] == '#' || line[0] == 's') continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream ss(line);
    double v, trim, lam, r, rs;
    ss >> v >> trim >> lam >> r >> rs;
    const SavitskyPoint p = savitsky(in, v);
    EXPECT_NEAR(p.trim_deg, trim, 1e-6 * trim) << v;
    EXPECT_NEAR(p.lambda, lam, 1e-6 * lam) << v;
    EXPECT_NEAR(p.resistance, r, 1e-6 * r) << v;
    EXPECT_NEAR(p.spray, rs, 1e-6 * rs) << v;
    ++rows;
  }
  EXPECT_EQ(rows, 7);
}

TEST(Savitsky, CliWritesCsvAndRejectsBadInput) {
  const std::string bin = FROUDE_BINARY;
  const auto out = std::filesystem::temp_directory_path() / "froude_savitsky.csv";
  auto r = test::run_process(std::vector<std::string>{bin, "savitsky", "--beam", "0.6274", "--mass", "101.51", "--lcg", "0.8439", "--vcg",
                              "0.1379", "--deadrise", "17.2", "--speeds", "5.56,12.24", "--spray", "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string csv = test::read_file(out.string());
  EXPECT_TRUE(csv.starts_with("speed_mps,trim_deg,lambda,keel_wetted_length_m,chine_wetted_length_m,resistance_N,"
                              "spray_resistance_N,sinkage_m"));
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);
  // Trim outside the method's range is flagged in the warning column.
  r = test::run_process(std::vector<std::string>{bin, "savitsky", "--beam", "0.6274", "--mass", "101.51", "--lcg", "0.8439", "--vcg", "0.1379",
                         "--deadrise", "17.2", "--speeds", "30", "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(test::read_file(out.string()).find("trim outside 2-15 deg"), std::string::npos);
  r = test::run_process(std::vector<std::string>{bin, "savitsky", "--beam", "-1", "--mass", "101.51", "--lcg", "0.8439", "--vcg", "0.1379",
                         "--deadrise", "17.2", "--speeds", "5"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--beam"), std::string::npos) << r.err;
}
