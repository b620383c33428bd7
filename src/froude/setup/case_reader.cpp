#include "froude/setup/case_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "froude/io/input_error.hpp"
#include "froude/setup/body_reader.hpp"
#include "froude/setup/mesh_item_reader.hpp"
#include "froude/setup/yaml_fields.hpp"

namespace froude {
namespace {


// A list index in a --set key: digits only, inside the list.
std::size_t list_index(const YAML::Node& seq, const std::string& part, const std::string& file, const std::string& key) {
  if (part.empty() || part.size() > 9 || part.find_first_not_of("0123456789") != std::string::npos)
    throw InputError(fmt::format("{}: --set '{}': '{}' is a list, expected an index", file, key, part));
  const std::size_t idx = std::stoul(part);
  if (idx >= seq.size())
    throw InputError(fmt::format("{}: --set '{}': index {} is past the end of the list", file, key, idx));
  return idx;
}

} // namespace

void apply_override(YAML::Node& root, const std::string& file, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(fmt::format("--set '{}': expected KEY=VALUE", assignment));
  const std::string key = assignment.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw InputError(fmt::format("--set '{}': value is not valid YAML: {}", assignment, e.msg));
  }
  std::vector<std::string> parts;
  std::stringstream ss(key);
  for (std::string part; std::getline(ss, part, '.');) parts.push_back(part);
  if (key.back() == '.' || std::find(parts.begin(), parts.end(), "") != parts.end())
    throw InputError(fmt::format("{}: --set '{}': empty part in the key", file, key));
  YAML::Node cur = root;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const bool last = i + 1 == parts.size();
    if (cur.IsSequence()) {
      const std::size_t idx = list_index(cur, parts[i], file, key);
      if (last) { cur[idx] = value; return; }
      YAML::Node next = cur[idx];
      cur.reset(next);
    } else if (cur.IsMap() || cur.IsNull()) {
      if (last) { cur[parts[i]] = value; return; }
      if (!cur[parts[i]]) cur[parts[i]] = YAML::Node(YAML::NodeType::Map);
      YAML::Node next = cur[parts[i]];
      cur.reset(next);
    } else {
      throw InputError(fmt::format("{}: --set '{}': '{}' is a value, not a section with keys", file, key,
                                   fmt::join(parts.begin(), parts.begin() + long(i), ".")));
    }
  }
}

namespace {

unsigned read_faces(YamlFields& f, int dim) {
  static const std::vector<std::pair<std::string, unsigned>> names = {
      {"left", face_left},     {"right", face_right}, {"bottom", face_bottom},
      {"top", face_top},       {"front", face_front}, {"back", face_back}};
  unsigned faces = 0;
  for (const auto& n : f.texts("faces")) {
    unsigned bit = 0;
    for (const auto& [name, b] : names)
      if (n == name) bit = b;
    if (!bit || (dim == 2 && (bit == face_front || bit == face_back)))
      f.fail("faces", dim == 2 ? "faces among left, right, bottom, top"
                               : "faces among left, right, front, back, bottom, top");
    faces |= bit;
  }
  return faces;
}

void check_box(const CaseConfig& c, YamlFields& f, const Box& b) {
  for (int a = 0; a < 3; ++a) {
    if (c.dim == 2 && a == 1) continue;
    if (!(b.max[a] > b.min[a])) f.fail("max", "a corner above 'min' on every axis");
    // A box may reach across a mirror face: its part beyond is the image of the part inside.
    if (c.domain && ((b.min[a] < c.domain->lo[a] - 1e-12 && !c.domain->mirror_lo[a]) ||
                     (b.max[a] > c.domain->hi[a] + 1e-12 && !c.domain->mirror_hi[a])))
      f.fail("max", "a box inside the domain (it may reach across a 'symmetry' face)");
  }
}

GeometryItem read_geometry_item(const CaseConfig& c, const YAML::Node& node, const std::string& path) {
  if (!node.IsMap() || node.size() != 1)
    throw InputError(fmt::format("{}: key '{}': expected one of fluid, wall, obstacle, void with its box",
                                 c.file, path));
  const std::string type = node.begin()->first.as<std::string>();
  GeometryItem g;
  if (type == "fluid") g.kind = GeometryKind::fluid;
  else if (type == "wall") g.kind = GeometryKind::wall;
  else if (type == "obstacle") g.kind = GeometryKind::obstacle;
  else if (type == "void") g.kind = GeometryKind::cut;
  else
    throw InputError(fmt::format("{}: key '{}.{}': expected one of fluid, wall, obstacle, void", c.file, path, type));
  YamlFields f(node.begin()->second, path + "." + type, c.file);
  if (f.has("mesh")) {
    if (g.kind != GeometryKind::obstacle && g.kind != GeometryKind::cut)
      f.fail("mesh", "a box (min, max): meshes make obstacles and voids only");
    read_mesh_item(f, c, path + "." + type, g);
    if (g.kind == GeometryKind::obstacle && f.has("velocity")) read_point(f, "velocity", c.dim, g.velocity);
    f.reject_unknown();
    return g;
  }
  read_point(f, "min", c.dim, g.box.min);
  read_point(f, "max", c.dim, g.box.max);
  check_box(c, f, g.box);
  if (g.kind == GeometryKind::wall || g.kind == GeometryKind::obstacle) {
    g.faces = read_faces(f, c.dim);
    g.layers = f.integer("layers", 1, 1);
  }
  // Fluid: initial velocity. Wall / obstacle: the surface velocity of a conveyor-belt wall (used in
  // the interactions; the particles stay where they are).
  if (g.kind != GeometryKind::cut && f.has("velocity")) read_point(f, "velocity", c.dim, g.velocity);
  f.reject_unknown();
  return g;
}

bool inside_domain(const CaseConfig& c, const double p[3]) {
  if (!c.domain) return true;
  for (int a = 0; a < 3; ++a) {
    if (c.dim == 2 && a == 1) continue;
    if (p[a] < c.domain->lo[a] || p[a] > c.domain->hi[a]) return false;
  }
  return true;
}

GaugeSpec read_gauge(const CaseConfig& c, const YAML::Node& node, const std::string& path,
                     std::set<std::string>& names) {
  YamlFields f(node, path, c.file);
  GaugeSpec g;
  g.name = f.unique_name(names, "gauge");
  const std::string type = f.choice("type", "", {"pressure", "level", "front", "max_velocity", "velocity"});
  g.interval = f.non_negative("interval", 0);
  if (type == "pressure") {
    g.kind = GaugeKind::pressure;
    read_point(f, "point", c.dim, g.point);
    if (!inside_domain(c, g.point)) f.fail("point", "a point inside the domain");
    if (f.has("normal")) {
      read_point(f, "normal", c.dim, g.normal);
      const double len = std::sqrt(g.normal[0] * g.normal[0] + g.normal[1] * g.normal[1] + g.normal[2] * g.normal[2]);
      if (!(len > 0)) f.fail("normal", "a non-zero vector");
      for (double& v : g.normal) v /= len;
    }
    g.offset = f.number("offset", -1);
  } else if (type == "level") {
    g.kind = GaugeKind::level;
    const auto v = f.numbers("position", std::size_t(c.dim - 1));
    g.point[0] = v[0];
    g.point[1] = c.dim == 3 ? v[1] : 0.0;
    if (f.has("z_min")) { g.z_min = f.number("z_min", 0); g.z_min_set = true; }
    if (f.has("z_max")) { g.z_max = f.number("z_max", 0); g.z_max_set = true; }
    if (g.z_min_set && g.z_max_set && !(g.z_max > g.z_min)) f.fail("z_max", "a value above z_min");
    g.spacing = f.number("spacing", -1);
  } else if (type == "velocity") {
    g.kind = GaugeKind::velocity;
    read_point(f, "point", c.dim, g.point);
    if (!inside_domain(c, g.point)) f.fail("point", "a point inside the domain");
    const std::string comp = f.choice("component", "x", c.dim == 3 ? std::vector<std::string>{"x", "y", "z"}
                                                                    : std::vector<std::string>{"x", "z"});
    g.component = comp == "x" ? 0 : comp == "y" ? 1 : 2;
  } else if (type == "front") {
    g.kind = GaugeKind::front;
    if (f.has("x_origin")) { g.x_origin = f.number("x_origin", 0); g.x_origin_set = true; }
  } else {
    g.kind = GaugeKind::max_velocity;
  }
  f.reject_unknown();
  return g;
}

void read_dimensions_and_dp(CaseConfig& c, YamlFields& f) {
  c.dim = f.integer("dimensions", 2, 2);
  if (c.dim != 2 && c.dim != 3) f.fail("dimensions", "2 or 3");
  c.dp = f.positive("dp", 0.01);
}

// Keys domain, periodic and symmetry: the region, its periodic axes and its mirror faces.
void read_domain(CaseConfig& c, YamlFields& f) {
  if (f.has("domain")) {
    YamlFields d(f.child("domain"), "domain", c.file);
    Domain dom;
    read_point(d, "min", c.dim, dom.lo);
    read_point(d, "max", c.dim, dom.hi);
    if (c.dim == 2) { dom.lo[1] = -1; dom.hi[1] = 1; }
    for (int a = 0; a < 3; ++a)
      if (!(dom.hi[a] > dom.lo[a])) d.fail("max", "a corner above 'min' on every axis");
    d.reject_unknown();
    c.domain = dom;
  }
  if (f.has("periodic")) {
    if (!c.domain) f.fail("periodic", "a 'domain' too: the period is its extent along each periodic axis");
    for (const auto& axis : f.texts("periodic")) {
      const int a = axis == "x" ? 0 : axis == "y" ? 1 : axis == "z" ? 2 : -1;
      if (a < 0 || (a == 1 && c.dim == 2)) f.fail("periodic", c.dim == 2 ? "axes among x, z" : "axes among x, y, z");
      c.domain->periodic[a] = true;
    }
  }
  if (f.has("symmetry")) {
    if (!c.domain) f.fail("symmetry", "a 'domain' too: its faces are the mirror planes");
    for (const auto& face : f.texts("symmetry")) {
      const int a = face.size() == 4 && (face[0] == 'x' || face[0] == 'y') ? face[0] - 'x' : -1;
      const bool lo = face.substr(1) == "min", hi = face.substr(1) == "max";
      if (a < 0 || (!lo && !hi) || (a == 1 && c.dim == 2))
        f.fail("symmetry", c.dim == 2 ? "faces among xmin, xmax" : "faces among xmin, xmax, ymin, ymax");
      if (c.domain->periodic[a])
        f.fail("symmetry", fmt::format("faces of axes that are not periodic ({} is)", "xyz"[a]));
      (lo ? c.domain->mirror_lo : c.domain->mirror_hi)[a] = true;
    }
  }
}

// The physics keys over a fresh CaseConfig: each default is the struct's own (case_config.hpp).
void read_physics(CaseConfig& c, const YAML::Node& node) {
  YamlFields f(node, "physics", c.file);
  const std::string kernel = f.choice("kernel", "wendland", {"wendland", "cubic"});
  c.kernel = kernel == "wendland" ? sph::KernelType::wendland : sph::KernelType::cubic_spline;
  if (f.has("coefh") && f.has("h_over_dp")) f.fail("h_over_dp", "either coefh or h_over_dp, not both");
  c.coefh = f.has("coefh") ? f.positive("coefh", 1) : 0;
  c.h_over_dp = f.positive("h_over_dp", c.h_over_dp);
  c.rho0 = f.positive("rho0", c.rho0);
  c.gamma = f.positive("gamma", c.gamma);
  c.coefsound = f.positive("coefsound", c.coefsound);
  c.reference_speed = f.non_negative("reference_speed", c.reference_speed);
  c.reference_depth = f.non_negative("reference_depth", c.reference_depth);
  if (f.has("gravity")) read_point(f, "gravity", c.dim, c.gravity);
  const std::string visc = f.choice("viscosity", "artificial", {"artificial", "laminar"});
  c.viscosity = visc == "artificial" ? ViscosityType::artificial : ViscosityType::laminar;
  c.alpha = f.non_negative("alpha", c.alpha);
  c.nu = f.non_negative("nu", c.nu);
  c.wall_viscosity_factor = f.non_negative("wall_viscosity_factor", c.wall_viscosity_factor);
  c.boundary = f.choice("boundary", "dbc", {"dbc", "mdbc"}) == "mdbc" ? BoundaryModel::mdbc : BoundaryModel::dbc;
  if (f.has("wall_slip") && c.boundary != BoundaryModel::mdbc) f.fail("wall_slip", "no wall_slip without boundary: mdbc");
  const std::string slip = f.choice("wall_slip", "free_slip", {"free_slip", "no_slip", "own"});
  c.wall_slip = slip == "no_slip" ? WallSlip::no_slip : slip == "free_slip" ? WallSlip::free_slip : WallSlip::own;
  if (f.has("mdbc_clone") && c.boundary != BoundaryModel::mdbc) f.fail("mdbc_clone", "no mdbc_clone without boundary: mdbc");
  c.mdbc_clone = f.choice("mdbc_clone", "hydrostatic", {"hydrostatic", "gradient"}) == "gradient" ? MdbcClone::gradient
                                                                                                  : MdbcClone::hydrostatic;
  if (f.has("mdbc_dry_velocity") && c.boundary != BoundaryModel::mdbc)
    f.fail("mdbc_dry_velocity", "no mdbc_dry_velocity without boundary: mdbc");
  c.mdbc_dry_moves_with_fluid = f.choice("mdbc_dry_velocity", "fluid", {"fluid", "wall"}) == "fluid";
  if (f.has("mdbc_pressure_floor")) {
    if (c.boundary != BoundaryModel::mdbc) f.fail("mdbc_pressure_floor", "no mdbc_pressure_floor without boundary: mdbc");
    const double floor = f.number("mdbc_pressure_floor", 0);
    if (!(floor <= 0 && floor >= -101325))
      f.fail("mdbc_pressure_floor", "a gauge pressure in [-101325, 0] Pa (the most tension an mDBC boundary may hold)");
    c.mdbc_pressure_floor = floor;
  }
  c.morris_no_slip = f.choice("wall_no_slip", "morris", {"morris", "dbc"}) == "morris";
  c.wall_viscosity_normal_only = f.choice("wall_viscosity", "full", {"full", "normal"}) == "normal";
  const std::string ddt = f.choice("density_diffusion", "fourtakas", {"fourtakas", "molteni-colagrossi", "none"});
  c.diffusion = ddt == "fourtakas" ? DiffusionType::fourtakas
              : ddt == "none"      ? DiffusionType::none
                                   : DiffusionType::molteni_colagrossi;
  c.delta = f.non_negative("delta", c.delta);
  c.diffusion_with_walls = f.boolean("diffusion_with_walls", c.diffusion_with_walls);
  const std::string integ = f.choice("integrator", "symplectic", {"symplectic", "verlet"});
  c.integrator = integ == "symplectic" ? IntegratorType::symplectic : IntegratorType::verlet;
  c.verlet_euler_every = f.integer("verlet_euler_every", c.verlet_euler_every, 1);
  c.cfl = f.positive("cfl", c.cfl);
  if (c.cfl > 1) f.fail("cfl", "a CFL number in (0, 1]");
  c.dtmin = f.positive("dtmin", c.dtmin);
  c.fixed_dt = f.non_negative("fixed_dt", c.fixed_dt);
  c.rho_min = f.positive("rho_min", 0.7 * c.rho0);
  c.rho_max = f.positive("rho_max", 1.3 * c.rho0);
  if (!(c.rho_max > c.rho_min)) f.fail("rho_max", "a value above rho_min");
  c.hydrostatic_fluid = f.boolean("hydrostatic_fluid", c.hydrostatic_fluid);
  c.hydrostatic_walls = f.boolean("hydrostatic_walls", c.hydrostatic_walls);
  f.reject_unknown();
}

void read_guard(CaseConfig& c, const YAML::Node& node) {
  YamlFields f(node, "guard", c.file);
  c.stop_on_density_limits = f.choice("density_outside_limits", "stop", {"stop", "exclude"}) == "stop";
  c.stop_on_dt_below_min = f.choice("dt_below_min", "stop", {"stop", "clamp"}) == "stop";
  f.reject_unknown();
}

void read_checkpoints(CaseConfig& c, const YAML::Node& node) {
  YamlFields f(node, "checkpoints", c.file);
  c.checkpoints.every = f.non_negative("every", 0);
  c.checkpoints.every_wall_minutes = f.non_negative("every_wall_minutes", 30);
  c.checkpoints.keep = f.integer("keep", 3, 1);
  f.reject_unknown();
}

// A two-column CSV (time or height, value); lines that do not start with a number (a header,
// comments) are skipped. Relative paths are taken from the case file's folder.
TimeSeries read_series(const CaseConfig& c, YamlFields& f, const std::string& key) {
  const std::string name = f.required_text(key);
  std::filesystem::path path(name);
  if (path.is_relative()) path = std::filesystem::path(c.file).parent_path() / path;
  std::ifstream in(path);
  if (!in) f.fail(key, fmt::format("a readable CSV file ('{}' cannot be read)", path.string()));
  TimeSeries ts;
  std::string line;
  for (int ln = 1; std::getline(in, line); ++ln) {
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream ss(line);
    double a = 0, b = 0;
    if (!(ss >> a)) continue;
    if (!(ss >> b) || !std::isfinite(a) || !std::isfinite(b))
      throw InputError(fmt::format("{}:{}: expected two numbers (time or height, value)", path.string(), ln));
    if (!ts.points.empty() && !(a > ts.points.back().first))
      throw InputError(fmt::format("{}:{}: the first column must increase", path.string(), ln));
    ts.points.emplace_back(a, b);
  }
  if (ts.points.empty()) throw InputError(fmt::format("{}: no data rows", path.string()));
  return ts;
}

// A zone quantity given as `name: type` or `name: {type: ..., ...}`.
std::string zone_quantity_type(YamlFields& f, const std::string& file, const std::string& key,
                               const std::string& fallback, const std::vector<std::string>& types, YAML::Node& details) {
  details = f.child(key);
  if (!details) return fallback;
  if (details.IsScalar()) return f.choice(key, fallback, types);
  YamlFields d(details, f.key_path(key), file);
  const std::string t = d.choice("type", "", types);
  if (t.empty()) d.fail("type", "one of " + fmt::format("{}", fmt::join(types, ", ")));
  return t;
}

OpenBoundarySpec read_open_boundary(const CaseConfig& c, const YAML::Node& node, const std::string& path,
                                    std::set<std::string>& names) {
  YamlFields f(node, path, c.file);
  OpenBoundarySpec z;
  z.name = f.unique_name(names, "open boundary");
  read_point(f, "point", c.dim, z.point);
  read_point(f, "direction", c.dim, z.normal);
  const double len = std::sqrt(z.normal[0] * z.normal[0] + z.normal[1] * z.normal[1] + z.normal[2] * z.normal[2]);
  if (!(len > 0) || !std::isfinite(len)) f.fail("direction", "a non-zero vector (the inward normal)");
  for (double& v : z.normal) v /= len;
  z.layers = f.has("layers") ? f.integer("layers", 0, 1) : 0;
  YAML::Node d;
  const std::string vel = zone_quantity_type(f, c.file, "velocity", "", {"fixed", "series", "profile", "extrapolated"}, d);
  if (vel.empty()) f.fail("velocity", "one of fixed, series, profile, extrapolated");
  if (d.IsMap()) {
    YamlFields v(d, f.key_path("velocity"), c.file);
    v.text("type", "");
    if (vel == "fixed") z.speed = v.number("value", 0);
    if (vel == "series") z.speed_series = read_series(c, v, "file");
    if (vel == "profile") {
      const YAML::Node t = v.child("table");
      if (!t || !t.IsSequence() || t.size() == 0) v.fail("table", "a list of [z, speed] pairs");
      for (std::size_t i = 0; i < t.size(); ++i) {
        if (!t[i].IsSequence() || t[i].size() != 2) v.fail("table", "a list of [z, speed] pairs");
        const double zz = t[i][0].as<double>(), u = t[i][1].as<double>();
        if (!z.speed_series.points.empty() && !(zz > z.speed_series.points.back().first))
          v.fail("table", "heights that increase");
        z.speed_series.points.emplace_back(zz, u);
      }
    }
    if (vel != "extrapolated") {
      z.ramp_time = v.non_negative("ramp_time", 0);
      z.smoothing = v.non_negative("smoothing", 0);
    }
    v.reject_unknown();
  } else if (vel != "extrapolated") {
    f.fail("velocity", "a map with its value, e.g. {type: fixed, value: 3.0}");
  }
  z.velocity = vel == "fixed" ? ZoneVelocity::fixed : vel == "series" ? ZoneVelocity::series
             : vel == "profile" ? ZoneVelocity::profile : ZoneVelocity::extrapolated;
  const std::string den = zone_quantity_type(f, c.file, "density", "extrapolated", {"fixed", "hydrostatic", "extrapolated"}, d);
  if (d.IsMap()) {
    YamlFields v(d, f.key_path("density"), c.file);
    v.text("type", "");
    if (den == "fixed") z.rho = v.positive("value", c.rho0);
    v.reject_unknown();
  } else if (den == "fixed") {
    z.rho = c.rho0;
  }
  z.density = den == "fixed" ? ZoneDensity::fixed : den == "hydrostatic" ? ZoneDensity::hydrostatic
                                                                          : ZoneDensity::extrapolated;
  const std::string lev = zone_quantity_type(f, c.file, "level", "extrapolated", {"fixed", "series", "extrapolated"}, d);
  if (d.IsMap()) {
    YamlFields v(d, f.key_path("level"), c.file);
    v.text("type", "");
    if (lev == "fixed") z.z_level = v.number("z", 0);
    if (lev == "series") z.level_series = read_series(c, v, "file");
    v.reject_unknown();
  } else if (lev != "extrapolated") {
    f.fail("level", "a map with its value, e.g. {type: fixed, z: 0.5}");
  }
  z.level = lev == "fixed" ? ZoneLevel::fixed : lev == "series" ? ZoneLevel::series : ZoneLevel::extrapolated;
  const bool imposed = z.velocity != ZoneVelocity::extrapolated;
  z.remove_entering_fluid = f.choice("fluid_entering", imposed ? "remove" : "convert", {"remove", "convert"}) == "remove";
  z.det_threshold = f.positive("extrapolation_threshold", 1e-3);
  f.reject_unknown();
  return z;
}

// A following box's axes: a non-empty list of x, y (3-D) and z, each at most once.
std::uint8_t read_follow_axes(YamlFields& r, int dim) {
  const YAML::Node list = r.child("follow_axes");
  const char* expected = dim == 2 ? "a non-empty list of axes from x and z, e.g. [z]" : "a non-empty list of axes from x, y and z, e.g. [z]";
  if (!list.IsSequence() || list.size() == 0) r.fail("follow_axes", expected);
  std::uint8_t m = 0;
  for (const YAML::Node& n : list) {
    const std::string a = n.IsScalar() ? n.Scalar() : "";
    const int k = a == "x" ? 0 : a == "y" && dim == 3 ? 1 : a == "z" ? 2 : -1;
    if (k < 0 || (m >> k & 1)) r.fail("follow_axes", expected);
    m = std::uint8_t(m | 1u << k);
  }
  return m;
}

// Key `refinement`: nested boxes, coarsest first (their fit is checked by levels/ where h is known).
void read_refinement(CaseConfig& c, YamlFields& f) {
  const YAML::Node list = f.child("refinement");
  if (!list.IsSequence() || list.size() == 0) f.fail("refinement", "a non-empty list of boxes, e.g. [{min: [..], max: [..]}]");
  if (list.size() > 3) f.fail("refinement", "at most 3 nested boxes");
  if (c.integrator != IntegratorType::symplectic) f.fail("refinement", "the symplectic integrator (physics.integrator)");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string path = fmt::format("refinement.{}", i);
    YamlFields r(list[i], path, c.file);
    RefinementSpec spec;
    read_point(r, "min", c.dim, spec.box.min);
    read_point(r, "max", c.dim, spec.box.max);
    for (int a = 0; a < 3; ++a)
      if (!(c.dim == 2 && a == 1) && !(spec.box.max[a] > spec.box.min[a])) r.fail("max", "a corner above 'min' on every axis");
    spec.ratio = r.integer("ratio", 2, 2);
    if (spec.ratio > 4) r.fail("ratio", "an integer from 2 to 4");
    spec.buffer_layers = r.integer("buffer_layers", 0, 0);
    spec.det_threshold = r.positive("interpolation_threshold", spec.det_threshold);
    if (r.has("follow")) spec.follow = r.text("follow", "");
    if (r.has("follow_axes")) spec.follow_axes = read_follow_axes(r, c.dim);
    if (spec.follow_axes && spec.follow.empty()) r.fail("follow_axes", "a body to follow (key 'follow')");
    r.reject_unknown();
    c.refinement.push_back(spec);
  }
}

CaseConfig parse_root(const YAML::Node& root, const std::string& file) {
  CaseConfig c;
  c.file = file;
  YamlFields f(root, "", file);
  c.name = f.text("name", "case");
  read_dimensions_and_dp(c, f);
  c.end_time = f.positive("end_time", 1.0);
  c.output_interval = f.non_negative("output_interval", 0.1);
  c.lattice = f.choice("lattice", "centred", {"centred", "nodes"}) == "centred" ? Lattice::centred : Lattice::nodes;
  if (f.has("lattice_origin")) read_point(f, "lattice_origin", c.dim, c.lattice_origin);
  read_domain(c, f);
  if (f.has("output")) {
    YamlFields o(f.child("output"), "output", file);
    c.output_mirror = o.boolean("mirror", false);
    if (c.output_mirror && !(c.domain && c.domain->any_mirror()))
      o.fail("mirror", "a case with 'symmetry' faces (there is no mirror to write)");
    if (o.has("region")) {
      YamlFields r(o.child("region"), "output.region", file);
      Box b;
      read_point(r, "min", c.dim, b.min);
      read_point(r, "max", c.dim, b.max);
      if (c.dim == 2) { b.min[1] = -1e300; b.max[1] = 1e300; }
      for (int a = 0; a < 3; ++a)
        if (!(b.max[a] > b.min[a])) r.fail("max", "a corner above 'min' on every axis");
      r.reject_unknown();
      c.output_region = b;
    }
    c.output_free_surface_only = o.choice("only", "all", {"all", "free_surface"}) == "free_surface";
    o.reject_unknown();
  }
  if (f.has("physics")) read_physics(c, f.child("physics"));
  else read_physics(c, YAML::Node(YAML::NodeType::Map));
  if (f.has("guard")) read_guard(c, f.child("guard"));
  if (f.has("checkpoints")) read_checkpoints(c, f.child("checkpoints"));

  const YAML::Node geo = f.child("geometry");
  if (!geo || !geo.IsSequence() || geo.size() == 0) f.fail("geometry", "a list of boxes (fluid, wall, obstacle, void)");
  for (std::size_t i = 0; i < geo.size(); ++i)
    c.geometry.push_back(read_geometry_item(c, geo[i], fmt::format("geometry.{}", i)));

  std::set<std::string> zone_names;
  const YAML::Node zones = f.child("open_boundaries");
  if (zones) {
    if (!zones.IsSequence()) f.fail("open_boundaries", "a list of open-boundary zones");
    if (!c.domain) f.fail("open_boundaries", "a 'domain' too (the buffers span its cross-section)");
    if (zones.size() > 200) f.fail("open_boundaries", "at most 200 zones");
    for (std::size_t i = 0; i < zones.size(); ++i)
      c.open_boundaries.push_back(read_open_boundary(c, zones[i], fmt::format("open_boundaries.{}", i), zone_names));
    if (c.integrator != IntegratorType::symplectic)
      f.fail("open_boundaries", "the symplectic integrator (physics.integrator)");
  }
  read_bodies(f, c);
  if (f.has("refinement")) read_refinement(c, f);
  c.backend = f.choice("backend", "cpu", {"cpu", "device"}) == "device" ? BackendKind::device : BackendKind::cpu;
  if (f.has("continue_from")) {
    std::filesystem::path from(f.required_text("continue_from"));
    if (from.is_relative()) from = std::filesystem::path(c.file).parent_path() / from;
    c.continue_from = from.lexically_normal().string();
  }
  std::set<std::string> names;
  const YAML::Node gauges = f.child("gauges");
  if (gauges) {
    if (!gauges.IsSequence()) f.fail("gauges", "a list of gauges");
    for (std::size_t i = 0; i < gauges.size(); ++i)
      c.gauges.push_back(read_gauge(c, gauges[i], fmt::format("gauges.{}", i), names));
  }
  f.reject_unknown();
  return c;
}

} // namespace

YAML::Node load_yaml_map(const std::string& yaml_text, const std::string& file, const std::string& what,
                         const std::vector<std::string>& overrides) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    throw InputError(fmt::format("{}:{}: invalid YAML: {}", file, e.mark.line + 1, e.msg));
  }
  if (!root || root.IsNull()) throw InputError(fmt::format("{}: the {} file is empty", file, what));
  if (!root.IsMap()) throw InputError(fmt::format("{}: expected a map of keys at the top level", file));
  read_yaml(file, [&] {
    for (const auto& o : overrides) apply_override(root, file, o);
    return 0;
  });
  return root;
}

CaseConfig parse_case(const std::string& yaml_text, const std::string& file,
                      const std::vector<std::string>& overrides) {
  const YAML::Node root = load_yaml_map(yaml_text, file, "case", overrides);
  return read_yaml(file, [&] { return parse_root(root, file); });
}

std::string read_case_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot read the case file", path));
  std::stringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(fmt::format("{}: cannot read the case file", path));
  return ss.str();
}

CaseConfig read_case(const std::string& path, const std::vector<std::string>& overrides) {
  return parse_case(read_case_text(path), path, overrides);
}

CaseConfig read_case_physics(const YAML::Node& physics, const std::string& file, int dim, double dp) {
  CaseConfig c;
  c.file = file;
  c.dim = dim;
  c.dp = dp;
  read_yaml(file, [&] {
    read_physics(c, physics && !physics.IsNull() ? physics : YAML::Node(YAML::NodeType::Map));
    return 0;
  });
  return c;
}

CaseConfig read_case_frame(const std::string& path) {
  const YAML::Node root = load_yaml_map(read_case_text(path), path, "case", {});
  return read_yaml(path, [&] {
    CaseConfig c;
    c.file = path;
    YamlFields f(root, "", path);
    read_dimensions_and_dp(c, f);
    read_domain(c, f);
    read_physics(c, f.has("physics") ? f.child("physics") : YAML::Node(YAML::NodeType::Map));
    if (f.has("refinement")) read_refinement(c, f);
    return c;
  });
}

} // namespace froude
