// Replays the inputs that once crashed a fuzz target (tests/data/fuzz-regressions/, collected by
// tools/fuzz.sh): each must now be rejected with an InputError, exactly as the fuzz target runs
// it, and through the CLI (`froude check` / `froude mesh`) with exit code 2 and one line.
#include <gtest/gtest.h>

#include <filesystem>

#include "../fuzz/fuzz_inputs.hpp"
#include "froude/io/input_error.hpp"
#include "process.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;

namespace {

std::vector<fs::path> saved_inputs(const std::string& kind) {
  std::vector<fs::path> v;
  const fs::path dir = froude::test::source_path("tests/data/fuzz-regressions/" + kind);
  if (!fs::exists(dir)) return v;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().filename() != "README.md") v.push_back(e.path());
  std::sort(v.begin(), v.end());
  return v;
}

template <class F>
void expect_input_error(const fs::path& file, F&& replay) {
  const std::string data = froude::test::read_file(file.string());
  try {
    replay(data);
    ADD_FAILURE() << file << " is accepted now; if that is right, remove it from the regression folder";
  } catch (const froude::InputError& e) {
    EXPECT_GT(std::string(e.what()).size(), 10u) << file;
  }
}

void expect_cli_rejects(std::vector<std::string> args, const fs::path& file) {
  const froude::test::ProcessResult r = froude::test::run_process(args);
  EXPECT_EQ(r.exit_code, 2) << file << ": " << r.err;
  EXPECT_TRUE(r.err.starts_with("froude: error: ")) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

} // namespace

TEST(FuzzRegressions, SavedInputsAreRejected) {
  const auto cases = saved_inputs("case"), meshes = saved_inputs("stl");
  ASSERT_GE(cases.size() + meshes.size(), 1u) << "the regression folder lost its inputs";
  for (const auto& f : cases) {
    expect_input_error(f, [](const std::string& d) { froude::fuzz::case_input(d); });
    // Overrides with a NUL byte cannot travel in argv; the library replay above covers them.
    std::vector<std::string> args{FROUDE_BINARY, "check", f.string()};
    for (const auto& s : froude::fuzz::set_lines(froude::test::read_file(f.string())))
      if (s.find('\0') == std::string::npos) { args.push_back("--set"); args.push_back(s); }
    expect_cli_rejects(args, f);
  }
  for (const auto& f : meshes) {
    expect_input_error(f, [](const std::string& d) { froude::fuzz::stl_input(d); });
    expect_cli_rejects({FROUDE_BINARY, "mesh", f.string()}, f);
  }
}
