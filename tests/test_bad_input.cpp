// Bad input: each case gives exactly one line on stderr naming the file, the key and what was
// expected, exit code 2, and no output folder.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "test_support.hpp"

namespace fs = std::filesystem;

namespace {

struct Result {
  int code;
  std::string err;
};

Result run_froude(const std::string& args) {
  const fs::path err_file = froude::test::process_scratch("froude_bad_input") / "stderr.txt";
  const std::string cmd = std::string(FROUDE_BINARY) + " " + args + " > /dev/null 2> " + err_file.string();
  const int status = std::system(cmd.c_str());
  std::ifstream in(err_file);
  std::string err((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, err};
}

const char* kGood = R"(name: ok
dimensions: 2
dp: 0.05
end_time: 0.01
geometry:
  - wall: {min: [0, 0], max: [1, 1], faces: [left, right, bottom]}
  - fluid: {min: [0, 0], max: [0.5, 0.5]}
)";

void expect_rejected(const std::string& yaml, const std::string& expected_message) {
  const fs::path dir = froude::test::process_scratch("froude_bad_input") / "case";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path file = dir / "case.yaml";
  std::ofstream(file) << yaml;
  const fs::path out = dir / "out";
  const Result r = run_froude("run " + file.string() + " -o " + out.string());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find(expected_message), std::string::npos) << "stderr: " << r.err;
  EXPECT_NE(r.err.find(file.string()), std::string::npos) << "message must name the file: " << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "exactly one line: " << r.err;
  EXPECT_FALSE(fs::exists(out)) << "no output folder for bad input";
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto p = s.find(from);
  EXPECT_NE(p, std::string::npos);
  return s.replace(p, from.size(), to);
}

} // namespace

TEST(BadInput, GoodCaseRuns) {
  const fs::path dir = froude::test::process_scratch("froude_bad_input") / "good";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "case.yaml") << kGood;
  const Result r = run_froude("run " + (dir / "case.yaml").string() + " -o " + (dir / "out").string());
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "out" / "summary.json"));
}

TEST(BadInput, UnknownKey) {
  expect_rejected(replace(kGood, "end_time: 0.01", "end_time: 0.01\nend_tme: 2"), "unknown key 'end_tme'");
}

TEST(BadInput, UnknownNestedKey) {
  expect_rejected(replace(kGood, "end_time: 0.01", "end_time: 0.01\nphysics: {alpah: 0.1}"),
                  "unknown key 'physics.alpah'");
}

TEST(BadInput, WrongType) {
  expect_rejected(replace(kGood, "dp: 0.05", "dp: fine"), "key 'dp': expected a number, got 'fine'");
}

TEST(BadInput, NegativeDp) {
  expect_rejected(replace(kGood, "dp: 0.05", "dp: -0.05"), "key 'dp': expected a positive number, got '-0.05'");
}

TEST(BadInput, BoxOutsideDomain) {
  expect_rejected(replace(kGood, "end_time: 0.01", "end_time: 0.01\ndomain: {min: [-0.2, -0.2], max: [0.8, 1.2]}"),
                  "key 'geometry.0.wall.max': expected a box inside the domain");
}

TEST(BadInput, BadChoice) {
  expect_rejected(replace(kGood, "end_time: 0.01", "end_time: 0.01\nphysics: {kernel: gauss}"),
                  "key 'physics.kernel': expected one of wendland, cubic, got 'gauss'");
}

TEST(BadInput, WrongPointSize) {
  expect_rejected(replace(kGood, "max: [0.5, 0.5]", "max: [0.5, 0.5, 0.5]"),
                  "key 'geometry.1.fluid.max': expected a list of 2 numbers");
}

TEST(BadInput, InvalidYaml) {
  expect_rejected("name: [unclosed\n", "invalid YAML");
}

TEST(BadInput, UnreadableFile) {
  const Result r = run_froude("run /nonexistent/dir/case.yaml -o /tmp/froude_never_written");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("/nonexistent/dir/case.yaml: cannot read the case file"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists("/tmp/froude_never_written"));
}

TEST(BadInput, FloatingBodies) {
  const std::string body = "bodies:\n  - {name: b, box: {min: [0.2, 0.4], max: [0.4, 0.6]}, density: 500}\n";
  expect_rejected(std::string(kGood) + "bodies:\n  - {name: b, box: {min: [0.2, 0.4], max: [0.4, 0.6]}}\n",
                  "key 'bodies.0.mass': expected either 'mass'");
  expect_rejected(std::string(kGood) + "bodies:\n  - {name: b, box: {min: [0.2, 0.4], max: [0.4, 0.6]}, mass: 5, "
                                       "dofs: {translate: [y]}}\n",
                  "key 'bodies.0.dofs.translate': expected axes among x, z in 2-D");
  expect_rejected(std::string(kGood) + body + "joints:\n  - {name: j, type: hinge, body: c, point: [0.3, 0.5]}\n",
                  "key 'joints.0.body': expected the name of a body");
  expect_rejected(std::string(kGood) + body + "joints:\n  - {name: j, type: wheel, body: b, point: [0.3, 0.5]}\n",
                  "key 'joints.0.type': expected one of slider, hinge, fixed, slider_hinge");
  expect_rejected(std::string(kGood) + body + "joints:\n  - {name: b, type: hinge, body: b, point: [0.3, 0.5]}\n",
                  "key 'joints.0.name': expected a name not used by another body or joint");
  expect_rejected(std::string(kGood) + "physics: {viscosity: laminar}\n" + body,
                  "key 'bodies': expected physics.viscosity: artificial");
  expect_rejected(std::string(kGood) + "bodies:\n  - {name: b, box: {min: [0.2, 0.4], max: [0.4, 0.6]}, mass: 5, "
                                       "motion: {series: [[0, 0, 1], [0, 0, 2]]}}\n",
                  "the times must increase");
  // Points in the wrong frame: a CoG outside its body, a joint point outside the domain.
  expect_rejected(std::string(kGood) + "bodies:\n  - {name: b, box: {min: [0.2, 0.4], max: [0.4, 0.6]}, mass: 5, "
                                       "cog: [9, 9]}\n",
                  "key 'bodies.0.cog': expected a point inside the body's bounding box");
  expect_rejected(std::string(kGood) + body + "joints:\n  - {name: j, type: hinge, body: b, point: [9, 9]}\n",
                  "key 'joints.0.point': expected a point inside the domain");
}

// Refinement boxes (key `refinement`): the box must fit in the domain with its shell and the
// coarser support to spare, the lattice be centred, the bodies deep inside the finest box, and what a
// refined run cannot take is refused.
TEST(BadInput, Refinement) {
  const std::string refined = std::string(kGood) + "refinement:\n  - {min: [0.1, 0.1], max: [0.4, 0.3]}\n";
  expect_rejected(replace(refined, "max: [0.4, 0.3]", "max: [0.4]"), "key 'refinement.0.max'");
  expect_rejected(replace(refined, "max: [0.4, 0.3]", "max: [0.05, 0.3]"), "key 'refinement.0.max': expected a corner above 'min'");
  expect_rejected(replace(refined, "max: [0.4, 0.3]}", "max: [0.4, 0.3], ratio: 5}"), "key 'refinement.0.ratio'");
  expect_rejected(replace(refined, "min: [0.1, 0.1]", "min: [-0.5, 0.1]"), "key 'refinement.0': expected a box inside the domain");
  expect_rejected(std::string(kGood) + "refinement: []\n", "key 'refinement': expected a non-empty list");
  expect_rejected(replace(refined, "end_time: 0.01", "end_time: 0.01\nlattice: nodes"), "key 'refinement.0': the centred lattice");
  expect_rejected(replace(refined, "end_time: 0.01", "end_time: 0.01\ncontinue_from: elsewhere"),
                  "key 'refinement': a refined run does not take a continued flow");
  // A floating body lives on the finest level, deep in its box: one across its face is refused.
  expect_rejected(refined + "bodies:\n  - {name: b, box: {min: [0.3, 0.25], max: [0.45, 0.4]}, density: 500}\n",
                  "key 'refinement.0': expected the floating body 'b' inside the finest box");
  // A following box names a body of the case, and axes along which it has faces.
  const std::string body = "bodies:\n  - {name: b, box: {min: [0.2, 0.15], max: [0.3, 0.25]}, density: 500}\n";
  const std::string follows = replace(refined, "max: [0.4, 0.3]}", "max: [0.4, 0.3], follow: b}") + body;
  expect_rejected(replace(follows, "follow: b", "follow: c"), "key 'refinement.0': expected 'follow' to name a floating body (b), got 'c'");
  expect_rejected(replace(follows, "follow: b", "follow: b, follow_axes: [y]"), "key 'refinement.0.follow_axes': expected a non-empty list of axes from x and z");
  expect_rejected(replace(follows, "follow: b", "follow_axes: [z]"), "key 'refinement.0.follow_axes': expected a body to follow");
}
