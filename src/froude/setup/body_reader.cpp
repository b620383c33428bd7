#include "froude/setup/body_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "froude/bodies/multibody.hpp"
#include "froude/geometry/body_frame.hpp"
#include "froude/geometry/box_mesh.hpp"
#include "froude/geometry/mesh_symmetry.hpp"
#include "froude/io/input_error.hpp"
#include "froude/setup/mesh_item_reader.hpp"

namespace froude {
namespace {

constexpr unsigned kAllFaces = face_left | face_right | face_front | face_back | face_bottom | face_top;

// Axis names to flags; 2-D allows x and z for translations and y for the rotation.
void read_axes(YamlFields& f, const std::string& key, int dim, bool rotation, bool out[3]) {
  for (int a = 0; a < 3; ++a) out[a] = false;
  for (const auto& n : f.texts(key)) {
    const int a = n == "x" ? 0 : n == "y" ? 1 : n == "z" ? 2 : -1;
    const bool ok = a >= 0 && (dim == 3 || (rotation ? a == 1 : a != 1));
    if (!ok) f.fail(key, dim == 3 ? "axes among x, y, z" : rotation ? "[y] or [] in 2-D" : "axes among x, z in 2-D");
    out[a] = true;
  }
}

void read_vector3(YamlFields& f, const std::string& key, int dim, double out[3]) {
  read_point(f, key, dim, out);
  const double len = std::sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2]);
  if (!(len > 0) || !std::isfinite(len)) f.fail(key, "a non-zero direction");
  for (int a = 0; a < 3; ++a) out[a] /= len;
}

GeometryItem body_geometry(YamlFields& f, CaseConfig& c, const std::string& path, std::size_t index) {
  GeometryItem g;
  g.kind = GeometryKind::obstacle;
  g.body = int(index);
  g.layout = f.choice("layout", "lattice", {"lattice", "conforming"}) == "conforming" ? ParticleLayout::conforming
                                                                                    : ParticleLayout::lattice;
  if (f.has("mesh")) {
    read_mesh_item(f, c, path, g);
    if (!f.has("fill")) g.fill = MeshFill::solid;
    return g;
  }
  if (!f.has("box")) f.fail("box", "the body's geometry: box {min, max} or mesh");
  YamlFields b(f.child("box"), f.key_path("box"), c.file);
  read_point(b, "min", c.dim, g.box.min);
  read_point(b, "max", c.dim, g.box.max);
  for (int a = 0; a < 3; ++a)
    if (!(c.dim == 2 && a == 1) && !(g.box.max[a] > g.box.min[a])) b.fail("max", "a corner above 'min' on every axis");
  b.reject_unknown();
  g.faces = kAllFaces;
  g.fill = f.choice("fill", "solid", {"solid", "surface"}) == "solid" ? MeshFill::solid : MeshFill::surface;
  g.layers = f.has("layers") ? f.integer("layers", 1, 1) : 0;
  if (g.fill == MeshFill::solid) { // every site inside: as many layers as the box is thick
    double thick = 0;
    for (int a = 0; a < 3; ++a) thick = std::max(thick, g.box.max[a] - g.box.min[a]);
    g.layers = int(std::ceil(thick / c.dp)) + 1;
  }
  return g;
}

// A velocity history: rows of t and the velocity ([vx, vz] in 2-D), inline or from a CSV whose
// lines that do not start with a number are skipped; times must increase.
void read_motion(YamlFields& m, const CaseConfig& c, BodyCase& b) {
  const std::size_t n = std::size_t(c.dim) + 1;
  std::vector<std::vector<double>> rows;
  std::string where = m.key_path("series");
  if (m.has("series")) {
    const YAML::Node s = m.child("series");
    if (!s.IsSequence()) m.fail("series", "a list of [t, v...] rows");
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (!s[i].IsSequence() || s[i].size() != n) m.fail("series", fmt::format("rows of {} numbers [t, v...]", n));
      std::vector<double> r;
      for (std::size_t k = 0; k < n; ++k) {
        double v = 0;
        if (!YAML::convert<double>::decode(s[i][k], v) || !std::isfinite(v)) m.fail("series", "numbers");
        r.push_back(v);
      }
      rows.push_back(r);
    }
  } else {
    namespace fs = std::filesystem;
    fs::path path(m.required_text("file"));
    if (path.is_relative()) path = fs::path(c.file).parent_path() / path;
    where = path.string();
    std::ifstream in(path);
    if (!in) m.fail("file", fmt::format("a readable CSV file ('{}' cannot be read)", path.string()));
    std::string line;
    for (int ln = 1; std::getline(in, line); ++ln) {
      std::replace(line.begin(), line.end(), ',', ' ');
      std::istringstream ss(line);
      std::vector<double> r(n);
      if (!(ss >> r[0])) continue;
      for (std::size_t k = 1; k < n; ++k)
        if (!(ss >> r[k]) || !std::isfinite(r[k]))
          throw InputError(fmt::format("{}:{}: expected {} numbers (t, velocity)", path.string(), ln, n));
      rows.push_back(r);
    }
  }
  if (rows.empty()) throw InputError(fmt::format("{}: {}: no motion rows", c.file, where));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (i > 0 && !(rows[i][0] > rows[i - 1][0]))
      throw InputError(fmt::format("{}: {}: the times must increase (row {})", c.file, where, i + 1));
    b.motion_t.push_back(rows[i][0]);
    const std::array<double, 3> v = {rows[i][1], c.dim == 3 ? rows[i][2] : 0.0, rows[i][n - 1]};
    b.motion_v.push_back(v);
  }
}

// symmetric_about: the body is its own mirror image across the plane normal to that axis through
// its cog (or its volume's centroid): checked on its mesh, vertex by vertex, within 1e-6 dp.
void read_symmetry(YamlFields& f, const CaseConfig& c, const BodyCase& b, GeometryItem& g) {
  if (!f.has("symmetric_about")) return;
  const std::string n = f.choice("symmetric_about", "y", c.dim == 3 ? std::vector<std::string>{"x", "y", "z"}
                                                                    : std::vector<std::string>{"x", "z"});
  if (g.layout != ParticleLayout::conforming)
    f.fail("symmetric_about", "a setting of the conforming layers: set layout: conforming with it");
  const int a = n == "x" ? 0 : n == "y" ? 1 : 2;
  const TriangleMesh shape = g.mesh ? *g.mesh
                                    : body_box_mesh(g.box.min, g.box.max, c.dim);
  const double at = b.cog ? (*b.cog)[std::size_t(a)] : body_frame(shape, c.dim).origin[a];
  if (!mirror_symmetric(shape, a, at, 1e-6 * c.dp))
    f.fail("symmetric_about", fmt::format("a body that is its own mirror image across {} = {:.6g} m (through its {}); "
                                          "this one is not", n, at, b.cog ? "cog" : "volume's centroid"));
  g.symmetric_axis = a;
  g.symmetric_at = at;
}

BodyCase read_body(YamlFields& f, CaseConfig& c, const std::string& path, std::set<std::string>& names) {
  BodyCase b;
  b.name = f.unique_name(names, "body or joint");
  b.geometry = c.geometry.size();
  c.geometry.push_back(body_geometry(f, c, path, c.bodies.size()));
  if (f.has("mass") == f.has("density")) f.fail("mass", "either 'mass' (kg; per metre of span in 2-D) or 'density'");
  if (f.has("mass")) b.mass = f.positive("mass", 1);
  if (f.has("density")) b.density = f.positive("density", 1000);
  double p[3];
  if (f.has("cog")) {
    read_point(f, "cog", c.dim, p);
    // A measured CoG lies within the body's bounding box (a CoG in another frame would not).
    const Box& bb = c.geometry.back().box;
    for (int a = 0; a < 3; ++a)
      if ((c.dim == 3 || a != 1) && !(p[a] >= bb.min[a] && p[a] <= bb.max[a]))
        f.fail("cog", fmt::format("a point inside the body's bounding box [{:.6g}, {:.6g}] x [{:.6g}, {:.6g}] x "
                                  "[{:.6g}, {:.6g}] m", bb.min[0], bb.max[0], bb.min[1], bb.max[1], bb.min[2], bb.max[2]));
    b.cog = std::array<double, 3>{p[0], p[1], p[2]};
  }
  read_symmetry(f, c, b, c.geometry.back());
  if (f.has("gyration")) {
    const auto k = f.numbers("gyration", 3);
    for (double v : k)
      if (!(v > 0)) f.fail("gyration", "three positive radii of gyration kx, ky, kz (m)");
    b.gyration = std::array<double, 3>{k[0], k[1], k[2]};
  }
  if (f.has("velocity")) read_point(f, "velocity", c.dim, b.velocity);
  if (f.has("omega")) {
    if (c.dim == 2) b.omega[1] = f.number("omega", 0);
    else read_point(f, "omega", c.dim, b.omega);
  }
  if (f.has("dofs")) {
    YamlFields d(f.child("dofs"), f.key_path("dofs"), c.file);
    read_axes(d, "translate", c.dim, false, b.translate);
    read_axes(d, "rotate", c.dim, true, b.rotate);
    d.reject_unknown();
    b.dofs_given = true;
  }
  if (f.has("motion")) {
    YamlFields m(f.child("motion"), f.key_path("motion"), c.file);
    const int given = int(m.has("velocity")) + int(m.has("series")) + int(m.has("file"));
    if (given != 1) m.fail("velocity", "one of velocity [v], series [[t, v...], ...] or file (CSV: t, v...)");
    if (m.has("velocity")) read_point(m, "velocity", c.dim, b.imposed_velocity);
    else read_motion(m, c, b);
    m.reject_unknown();
    b.imposed = true;
    if (b.dofs_given) f.fail("motion", "either 'dofs' or an imposed 'motion', not both");
  }
  f.reject_unknown();
  return b;
}

int body_index(const CaseConfig& c, YamlFields& f, const std::string& key, bool world_allowed) {
  const std::string n = f.required_text(key);
  if (world_allowed && n == "world") return -1;
  for (std::size_t b = 0; b < c.bodies.size(); ++b)
    if (c.bodies[b].name == n) return int(b);
  f.fail(key, world_allowed ? "'world' or the name of a body" : "the name of a body");
}

JointCase read_joint(YamlFields& f, const CaseConfig& c, std::set<std::string>& names) {
  JointCase j;
  j.name = f.unique_name(names, "body or joint");
  const std::string t = f.choice("type", "", {"slider", "hinge", "fixed", "slider_hinge"});
  using bodies::JointType;
  j.type = int(t == "slider" ? JointType::slider : t == "hinge" ? JointType::hinge : t == "fixed" ? JointType::fixed
                                                                                                 : JointType::slider_hinge);
  j.body = body_index(c, f, "body", false);
  j.parent = f.has("parent") ? body_index(c, f, "parent", true) : -1;
  if (j.parent == j.body) f.fail("parent", "another body or 'world'");
  read_point(f, "point", c.dim, j.point);
  // Defaults: slider (and the rig's slider) vertical, hinge about y (pitch in the x-z plane).
  const bool slider = t == "slider" || t == "slider_hinge";
  j.axis[0] = 0; j.axis[1] = slider ? 0 : 1; j.axis[2] = slider ? 1 : 0;
  if (f.has("axis")) read_vector3(f, "axis", c.dim, j.axis);
  if (t == "slider_hinge" && f.has("hinge_axis")) read_vector3(f, "hinge_axis", c.dim, j.axis2);
  if (c.dim == 2) {
    const bool in_plane = std::fabs(j.axis[1]) < 1e-12;
    const bool about_y = std::fabs(std::fabs(j.axis[1]) - 1) < 1e-12;
    if ((slider && !in_plane) || (t == "hinge" && !about_y)) f.fail("axis", "an axis that keeps the motion in the x-z plane");
  }
  f.reject_unknown();
  return j;
}

SpringSpec read_spring(YamlFields& f, const CaseConfig& c, std::set<std::string>& names) {
  SpringSpec s;
  s.name = f.unique_name(names, "body, joint or spring");
  s.body = body_index(c, f, "body", false);
  s.other = f.has("to") ? body_index(c, f, "to", true) : -1;
  if (s.other == s.body) f.fail("to", "another body or 'world'");
  read_point(f, "point", c.dim, s.point);
  read_point(f, "anchor", c.dim, s.anchor);
  s.stiffness = f.non_negative("stiffness", 0);
  s.damping = f.non_negative("damping", 0);
  s.rest_length = f.has("rest_length") ? f.non_negative("rest_length", 0) : -1;
  if (c.bodies[std::size_t(s.body)].imposed || (s.other >= 0 && c.bodies[std::size_t(s.other)].imposed))
    f.fail("body", "bodies without an imposed motion");
  f.reject_unknown();
  return s;
}

} // namespace

void read_bodies(YamlFields& top, CaseConfig& c) {
  std::set<std::string> names;
  const YAML::Node list = top.child("bodies");
  if (list) {
    if (!list.IsSequence()) top.fail("bodies", "a list of floating bodies");
    if (list.size() > 1000) top.fail("bodies", "at most 1000 bodies");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string path = fmt::format("bodies.{}", i);
      YamlFields f(list[i], path, c.file);
      c.bodies.push_back(read_body(f, c, path, names));
    }
    if (c.viscosity != ViscosityType::artificial || c.wall_viscosity_normal_only)
      top.fail("bodies", "physics.viscosity: artificial and physics.wall_viscosity: full (the body particles' wall "
                         "models do not follow their rotation)");
  }
  const YAML::Node joints = top.child("joints");
  if (joints) {
    if (!joints.IsSequence()) top.fail("joints", "a list of joints");
    std::vector<bool> jointed(c.bodies.size(), false);
    for (std::size_t i = 0; i < joints.size(); ++i) {
      YamlFields f(joints[i], fmt::format("joints.{}", i), c.file);
      JointCase j = read_joint(f, c, names);
      const BodyCase& b = c.bodies[std::size_t(j.body)];
      if (jointed[std::size_t(j.body)]) f.fail("body", "a body with no other joint to a parent");
      if (b.dofs_given || b.imposed) f.fail("body", "a body without 'dofs' or 'motion' (the joint sets its freedom)");
      if (j.parent >= 0 && c.bodies[std::size_t(j.parent)].imposed) f.fail("parent", "a body without an imposed motion");
      jointed[std::size_t(j.body)] = true;
      c.joints.push_back(j);
    }
  }
  const YAML::Node springs = top.child("springs");
  if (springs) {
    if (!springs.IsSequence()) top.fail("springs", "a list of spring-dampers");
    for (std::size_t i = 0; i < springs.size(); ++i) {
      YamlFields f(springs[i], fmt::format("springs.{}", i), c.file);
      c.springs.push_back(read_spring(f, c, names));
    }
  }
  if (top.has("floating")) {
    YamlFields f(top.child("floating"), "floating", c.file);
    c.body_hold = f.non_negative("hold", 0);
    c.body_ramp = f.non_negative("ramp", 0);
    c.body_output_interval = f.non_negative("output_interval", 0);
    f.reject_unknown();
  }
}

} // namespace froude
