#include "froude/setup/mesh_item_reader.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "froude/geometry/mesh_transform.hpp"
#include "froude/geometry/mesh_validation.hpp"
#include "froude/io/input_error.hpp"

namespace froude {
namespace {

MeshTransform read_step(const YAML::Node& node, const std::string& path, const std::string& file) {
  if (!node.IsMap() || node.size() != 1)
    throw InputError(fmt::format("{}: key '{}': expected one of scale, rotate, translate", file, path));
  const std::string kind = node.begin()->first.as<std::string>();
  const YAML::Node value = node.begin()->second;
  MeshTransform t;
  // Wrap the step so YamlFields can type-check its value as key `kind`.
  YAML::Node wrapper(YAML::NodeType::Map);
  wrapper[kind] = value;
  YamlFields f(wrapper, path, file);
  if (kind == "translate") {
    t.kind = MeshTransform::Kind::translate;
    const auto v = f.numbers("translate", 3);
    for (int a = 0; a < 3; ++a) t.v[a] = v[std::size_t(a)];
  } else if (kind == "scale") {
    t.kind = MeshTransform::Kind::scale;
    if (value.IsSequence()) {
      const auto v = f.numbers("scale", 3);
      for (int a = 0; a < 3; ++a) t.v[a] = v[std::size_t(a)];
    } else {
      t.v[0] = t.v[1] = t.v[2] = f.required_number("scale");
    }
    for (double s : t.v)
      if (!(s != 0) || !std::isfinite(s)) f.fail("scale", "non-zero finite scale factors");
  } else if (kind == "rotate") {
    t.kind = MeshTransform::Kind::rotate;
    if (!value.IsMap()) f.fail("rotate", "a map with axis, angle_deg and an optional point");
    YamlFields r(f.child("rotate"), path + ".rotate", file);
    const YAML::Node axis = value["axis"];
    if (axis && axis.IsScalar()) {
      const std::string name = r.choice("axis", "y", {"x", "y", "z"});
      t.axis[0] = name == "x"; t.axis[1] = name == "y"; t.axis[2] = name == "z";
    } else {
      const auto v = r.numbers("axis", 3);
      const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      if (!(len > 0) || !std::isfinite(len)) r.fail("axis", "x, y, z or a non-zero vector [ax, ay, az]");
      for (int a = 0; a < 3; ++a) t.axis[a] = v[std::size_t(a)] / len;
    }
    t.angle = r.required_number("angle_deg") * M_PI / 180;
    if (r.has("point")) {
      const auto p = r.numbers("point", 3);
      for (int a = 0; a < 3; ++a) t.point[a] = p[std::size_t(a)];
    }
    r.reject_unknown();
  } else {
    throw InputError(fmt::format("{}: key '{}.{}': expected one of scale, rotate, translate", file, path, kind));
  }
  return t;
}

} // namespace

void read_mesh_item(YamlFields& f, const CaseConfig& c, const std::string& path, GeometryItem& g) {
  const std::string name = f.required_text("mesh");
  namespace fs = std::filesystem;
  const fs::path where = fs::path(name).is_absolute() ? fs::path(name) : fs::path(c.file).parent_path() / name;
  g.mesh_file = where.string();
  TriangleMesh m;
  try {
    m = read_stl(g.mesh_file);
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: key '{}.mesh': {}", c.file, path, e.what()));
  }
  if (f.has("transform")) {
    const YAML::Node steps = f.child("transform");
    if (!steps.IsSequence()) f.fail("transform", "a list of steps (scale, rotate, translate)");
    for (std::size_t i = 0; i < steps.size(); ++i)
      apply_transform(m, read_step(steps[i], fmt::format("{}.transform.{}", path, i), c.file));
  }
  require_solid(m, fmt::format("{}: key '{}.mesh' ({})", c.file, path, g.mesh_file));
  const MeshProperties p = mesh_properties(m);
  for (int a = 0; a < 3; ++a) { g.box.min[a] = p.lo[a]; g.box.max[a] = p.hi[a]; }
  if (c.dim == 2 && !(p.lo[1] < 0 && p.hi[1] > 0))
    f.fail("mesh", fmt::format("a mesh that crosses y = 0 (a 2-D case uses its section there; it spans y = {} to {})",
                               p.lo[1], p.hi[1]));
  if (g.kind == GeometryKind::obstacle) {
    g.fill = f.choice("fill", "surface", {"surface", "solid"}) == "solid" ? MeshFill::solid : MeshFill::surface;
    g.layers = f.has("layers") ? f.integer("layers", 0, 1) : 0;
  }
  g.mesh = std::make_shared<const TriangleMesh>(std::move(m));
}

} // namespace froude
