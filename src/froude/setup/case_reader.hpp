#pragma once
// Reads and validates a YAML case file (format: docs/case-format.md). Every problem is an
// InputError naming the file and the key.
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "froude/setup/case_config.hpp"
#include "froude/io/input_error.hpp"

namespace froude {

// `overrides` are "dotted.key=value" strings (the CLI's --set), applied before validation; the
// value is read as YAML, so lists like [0, 0, -9.81] work.
CaseConfig read_case(const std::string& path, const std::vector<std::string>& overrides = {});
// The physics keys of a case (the map under `physics`; null: none) read as a case of `dim`
// dimensions and spacing dp would read them, everything else at its default: what a tow file's
// physics means before the tow writes its cases. Throws InputError naming `file` and the key.
CaseConfig read_case_physics(const YAML::Node& physics, const std::string& file, int dim, double dp);
// The frame of a case file: its dimensions, dp, domain (periodic axes, mirror faces), physics and
// refinement boxes, read and checked as read_case does; the other keys are neither read nor checked (what the tow's
// analysis reads back from a run's generated case, without loading its meshes).
CaseConfig read_case_frame(const std::string& path);
// The file's text; throws InputError if it cannot be read.
std::string read_case_text(const std::string& path);
// Applies one "dotted.key=value" assignment to a YAML tree (used for tow files too); throws
// InputError naming `file` and the key.
void apply_override(YAML::Node& root, const std::string& file, const std::string& assignment);
// The top-level map of a YAML file (`what`: "case", "tow") with the --set overrides applied, and
// a reader run over it with yaml-cpp's own exceptions turned into InputError naming file and line.
YAML::Node load_yaml_map(const std::string& yaml_text, const std::string& file, const std::string& what,
                         const std::vector<std::string>& overrides);
template <class Read>
auto read_yaml(const std::string& file, Read&& read) {
  try {
    return read();
  } catch (const YAML::Exception& e) {
    throw InputError(file + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}
CaseConfig parse_case(const std::string& yaml_text, const std::string& file_label,
                      const std::vector<std::string>& overrides = {});

} // namespace froude
