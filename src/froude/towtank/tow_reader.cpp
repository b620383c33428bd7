#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "froude/io/atomic_file.hpp"
#include "froude/setup/case_reader.hpp"
#include "froude/io/input_error.hpp"
#include "froude/setup/yaml_fields.hpp"
#include "froude/towtank/tow_config.hpp"

namespace froude {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = M_PI / 180;

std::array<double, 3> point3(YamlFields& f, const std::string& key) {
  const auto v = f.numbers(key, 3);
  for (double x : v)
    if (!std::isfinite(x)) f.fail(key, "three finite numbers [x, y, z] (m)");
  return {v[0], v[1], v[2]};
}

// A list of positive numbers (speeds, Froude numbers, dp).
std::vector<double> positive_list(YamlFields& f, const std::string& key, const std::string& what) {
  const YAML::Node n = f.child(key);
  const std::string expected = fmt::format("a non-empty list of positive {}", what);
  if (!n.IsSequence() || n.size() == 0) f.fail(key, expected);
  std::vector<double> out;
  for (const auto& e : n) {
    double v = 0;
    try {
      if (!e.IsScalar()) throw YAML::Exception(YAML::Mark(), "");
      v = e.as<double>();
    } catch (const YAML::Exception&) {
      f.fail(key, expected);
    }
    if (!(v > 0) || !std::isfinite(v)) f.fail(key, expected);
    if (std::find(out.begin(), out.end(), v) != out.end()) f.fail(key, fmt::format("{} without repeats", expected));
    out.push_back(v);
  }
  return out;
}

void read_parametric(YamlFields& p, TowHull& h) {
  const std::string fam = p.choice("family", "", {"prismatic", "fridsma", "c1"});
  if (fam == "prismatic") {
    h.source = HullSource::prismatic;
    PrismaticHullSpec& s = h.prismatic;
    s.length = p.positive("length", s.length);
    s.beam = p.positive("beam", s.beam);
    s.deadrise = p.positive("deadrise", s.deadrise / kDeg) * kDeg;
    if (s.deadrise >= 60 * kDeg) p.fail("deadrise", "a deadrise in (0, 60) degrees");
    s.bow_length = p.non_negative("bow_length", s.beam);
    s.topside = p.positive("topside", 0.5 * s.beam);
    if (s.bow_length >= s.length) p.fail("bow_length", fmt::format("a bow shorter than the hull ({} m)", s.length));
  } else if (fam == "fridsma") {
    h.source = HullSource::fridsma;
    h.fridsma.length_beam_ratio = p.positive("length_beam_ratio", 5);
    if (h.fridsma.length_beam_ratio < 1.5 || h.fridsma.length_beam_ratio > 12)
      p.fail("length_beam_ratio", "an L/b between 1.5 and 12");
    h.fridsma.deadrise = p.positive("deadrise", 20) * kDeg;
    if (h.fridsma.deadrise >= 60 * kDeg) p.fail("deadrise", "a deadrise in (0, 60) degrees");
  } else {
    h.source = HullSource::c1;
  }
  p.reject_unknown();
}

TowHull read_hull(YamlFields& f, const std::string& file) {
  TowHull h;
  if (f.has("parametric") == f.has("mesh"))
    f.fail("parametric", "either 'parametric: {family: prismatic | fridsma | c1, ...}' or 'mesh: FILE.stl'");
  if (f.has("parametric")) {
    YamlFields p(f.child("parametric"), f.key_path("parametric"), file);
    read_parametric(p, h);
  } else {
    h.source = HullSource::mesh;
    const std::string m = f.required_text("mesh");
    h.mesh_file = fs::path(m).is_absolute() ? m : (fs::path(file).parent_path() / m).string();
    h.mesh_scale = f.positive("mesh_scale", 1);
  }
  h.mass = f.positive("mass", 1);
  if (!f.has("mass")) f.fail("mass", "the hull's mass in kg (this key is required)");
  if (!f.has("cog")) f.fail("cog", "the centre of gravity [x, y, z] in the hull frame (this key is required)");
  h.cog = point3(f, "cog");
  if (f.has("gyration")) {
    const auto k = point3(f, "gyration");
    for (double v : k)
      if (!(v > 0)) f.fail("gyration", "three positive radii of gyration [kx, ky, kz] (m)");
    h.gyration = k;
  }
  if (f.has("towing_point")) h.towing_point = point3(f, "towing_point");
  if (f.has("deadrise")) {
    const double d = f.positive("deadrise", 20);
    if (d >= 60) f.fail("deadrise", "a deadrise in (0, 60) degrees");
    h.deadrise = d * kDeg;
  }
  if (f.has("beam")) h.beam = f.positive("beam", 1);
  h.conforming_particles = f.choice("particles", "lattice", {"lattice", "conforming"}) == "conforming";
  const std::string mode = f.choice("mode", "free", {"free", "captive", "equilibrium"});
  h.mode = mode == "captive" ? HullMode::captive : mode == "equilibrium" ? HullMode::equilibrium : HullMode::free;
  if (h.mode == HullMode::equilibrium) {
    const double n = f.positive("max_iterations", h.max_iterations);
    if (n < 3 || n != std::floor(n)) f.fail("max_iterations", "a whole number of captive runs, at least 3");
    h.max_iterations = int(n);
    h.continue_flow = f.boolean("continue_flow", h.continue_flow);
  } else if (f.has("max_iterations") || f.has("continue_flow")) {
    f.fail(f.has("max_iterations") ? "max_iterations" : "continue_flow",
           "a setting of the equilibrium search: set mode: equilibrium with it");
  }
  const bool given = f.has("trim_deg") || f.has("heave_m");
  if (h.mode != HullMode::captive && (given || f.has("attitude")))
    f.fail(f.has("attitude") ? "attitude" : given && f.has("trim_deg") ? "trim_deg" : "heave_m",
           "a captive hull's attitude: set mode: captive with it");
  if (h.mode == HullMode::captive) {
    h.captive_savitsky = f.choice("attitude", "given", {"given", "savitsky"}) == "savitsky";
    if (h.captive_savitsky && given)
      f.fail("attitude", "either attitude: savitsky or trim_deg and heave_m, not both");
    if (!h.captive_savitsky && !(f.has("trim_deg") && f.has("heave_m")))
      f.fail(f.has("trim_deg") ? "heave_m" : "trim_deg",
             "a captive hull's trim_deg (deg, bow up) and heave_m (m, CoG above its static float), or attitude: savitsky");
    if (!h.captive_savitsky) {
      const double trim = f.number("trim_deg", 0);
      if (!(std::fabs(trim) < 30)) f.fail("trim_deg", "a trim between -30 and 30 degrees");
      h.captive_trim = trim * kDeg;
      h.captive_heave = f.number("heave_m", 0);
    }
  }
  f.reject_unknown();
  return h;
}

// `tank.refinement`: none, auto (the defaults) or a map of them.
TowRefinement read_refinement(YamlFields& f, const std::string& file) {
  TowRefinement r;
  const YAML::Node n = f.child("refinement");
  if (n.IsScalar()) {
    r.on = f.choice("refinement", "none", {"none", "auto"}) == "auto";
    return r;
  }
  if (!n.IsMap()) f.fail("refinement", "none, auto or a map of the fine box's margins (docs/towing-tank.md)");
  YamlFields m(n, f.key_path("refinement"), file);
  r.on = true;
  r.ratio = m.integer("ratio", r.ratio, 2);
  if (r.ratio > 4) m.fail("ratio", "a ratio of 2, 3 or 4");
  r.ahead_loa = m.non_negative("ahead_loa", r.ahead_loa);
  r.behind_loa = m.non_negative("behind_loa", r.behind_loa);
  r.outboard_beams = m.non_negative("outboard_beams", r.outboard_beams);
  r.below_drafts = m.non_negative("below_drafts", r.below_drafts);
  r.above_loa = m.non_negative("above_loa", r.above_loa);
  m.reject_unknown();
  return r;
}

TowTank read_tank(YamlFields& f, const std::string& file) {
  TowTank t;
  t.bow_to_inlet_loa = f.positive("bow_to_inlet_loa", t.bow_to_inlet_loa);
  t.length_loa = f.positive("length_loa", t.length_loa);
  t.width_beams = f.positive("width_beams", t.width_beams);
  t.depth_drafts = f.positive("depth_drafts", t.depth_drafts);
  for (const char* k : {"length", "width", "depth", "bow_to_inlet"}) {
    if (!f.has(k)) continue;
    const double v = f.positive(k, 1);
    std::string key = k;
    (key == "length" ? t.length : key == "width" ? t.width : key == "depth" ? t.depth : t.bow_to_inlet) = v;
  }
  t.air_loa = f.positive("air_loa", t.air_loa);
  t.inlet_ramp = f.non_negative("inlet_ramp", t.inlet_ramp);
  t.floor_moving = f.boolean("floor_moving", t.floor_moving);
  t.coefsound = f.positive("coefsound", t.coefsound);
  t.symmetry = f.boolean("symmetry", t.symmetry);
  t.mirror_output = f.boolean("mirror_output", t.mirror_output);
  if (f.has("refinement")) t.refinement = read_refinement(f, file);
  f.reject_unknown();
  const double bow = t.bow_to_inlet ? *t.bow_to_inlet : -1, len = t.length ? *t.length : -1;
  if (bow >= 0 && len >= 0 && bow >= len) f.fail("bow_to_inlet", "a bow position inside the tank (less than its length)");
  return t;
}

TowTime read_time(YamlFields& f) {
  TowTime t;
  t.end = f.positive("end", t.end);
  t.average_from = f.non_negative("average_from", t.average_from);
  t.hydrostatic_end = f.positive("hydrostatic_end", t.hydrostatic_end);
  t.hydrostatic_average_from = f.non_negative("hydrostatic_average_from", t.hydrostatic_average_from);
  t.hold = f.non_negative("hold", t.hold);
  t.release_ramp = f.non_negative("release_ramp", t.release_ramp);
  t.start_attitude = f.choice("start_attitude", "savitsky", {"savitsky", "static"}) == "savitsky"
                         ? StartAttitude::savitsky
                         : StartAttitude::static_float;
  t.output_interval = f.non_negative("output_interval", t.output_interval);
  t.snapshot_near_hull = f.choice("snapshot_region", "whole", {"whole", "hull"}) == "hull";
  t.body_output_interval = f.positive("body_output_interval", t.body_output_interval);
  t.checkpoint_every = f.non_negative("checkpoint_every", t.checkpoint_every);
  t.continued_length = f.positive("continued_length", t.continued_length);
  t.continued_average_from = f.non_negative("continued_average_from", t.continued_average_from);
  if (t.continued_average_from >= t.continued_length)
    f.fail("continued_average_from", fmt::format("a start of the window before continued_length ({} s)", t.continued_length));
  if (t.average_from >= t.end) f.fail("average_from", fmt::format("a start of the averaging window before end ({} s)", t.end));
  if (t.hydrostatic_average_from >= t.hydrostatic_end)
    f.fail("hydrostatic_average_from", fmt::format("a start before hydrostatic_end ({} s)", t.hydrostatic_end));
  f.reject_unknown();
  return t;
}

TowGuard read_guard(YamlFields& f) {
  TowGuard g;
  g.exclude_density_outliers = f.choice("density_outside_limits", "exclude", {"stop", "exclude"}) == "exclude";
  g.clamp_dt = f.choice("dt_below_min", "stop", {"stop", "clamp"}) == "clamp";
  f.reject_unknown();
  return g;
}

TowConfig parse_root(const YAML::Node& root, const std::string& file) {
  TowConfig c;
  c.file = file;
  YamlFields f(root, "", file);
  c.name = f.file_name("name"); // names the output folder
  if (!f.has("hull")) f.fail("hull", "a map with parametric or mesh, mass, cog (this key is required)");
  {
    YamlFields h(f.child("hull"), "hull", file);
    c.hull = read_hull(h, file);
  }
  if (f.has("speeds") == f.has("froude_numbers")) f.fail("speeds", "either 'speeds' (m/s) or 'froude_numbers'");
  if (f.has("speeds")) c.speeds = positive_list(f, "speeds", "speeds (m/s)");
  else c.froude_numbers = positive_list(f, "froude_numbers", "Froude numbers");
  if (!f.has("resolutions")) f.fail("resolutions", "a list of particle spacings dp (m) (this key is required)");
  c.resolutions = positive_list(f, "resolutions", "particle spacings (m)");
  std::sort(c.resolutions.begin(), c.resolutions.end(), std::greater<>()); // coarse to fine
  if (f.has("tank")) {
    YamlFields t(f.child("tank"), "tank", file);
    c.tank = read_tank(t, file);
  }
  if (f.has("time")) {
    YamlFields t(f.child("time"), "time", file);
    c.time = read_time(t);
  }
  if (f.has("guard")) {
    YamlFields g(f.child("guard"), "guard", file);
    c.guard = read_guard(g);
  }
  if (f.has("physics")) {
    c.physics = f.child("physics");
    if (!c.physics.IsMap() && !c.physics.IsNull()) f.fail("physics", "a map of case physics keys (docs/case-format.md)");
  }
  const YAML::Node hull_node = f.child("hull");
  if (!static_cast<const YAML::Node&>(hull_node)["particles"]) c.hull.conforming_particles = tow_uses_mdbc(c);
  const std::string model = f.choice("resistance_model", resistance_model_name(c.resistance_model),
                                     {resistance_model_name(ResistanceModel::sph),
                                      resistance_model_name(ResistanceModel::pressure_plus_ittc57)});
  c.resistance_model = model == resistance_model_name(ResistanceModel::sph) ? ResistanceModel::sph
                                                                             : ResistanceModel::pressure_plus_ittc57;
  c.nu = f.positive("nu", c.nu);
  c.device = f.choice("backend", "cpu", {"cpu", "device"}) == "device";
  f.reject_unknown();
  // A refined run does not continue another's flow (levels/ says why).
  if (c.tank.refinement.on && c.hull.mode == HullMode::equilibrium && c.hull.continue_flow)
    throw InputError(fmt::format("{}: key 'tank.refinement': an equilibrium search continues each run's flow, which a "
                                 "refined tank does not take yet; set hull.continue_flow: false or tank.refinement: none",
                                 file));
  return c;
}

} // namespace

bool tow_uses_mdbc(const TowConfig& c) {
  if (!c.physics || !c.physics.IsMap() || !c.physics["boundary"]) return std::string(kTowDefaultBoundary) == "mdbc";
  try {
    return c.physics["boundary"].as<std::string>() == "mdbc";
  } catch (const YAML::Exception&) {
    throw InputError(fmt::format("{}: key 'physics.boundary': expected dbc or mdbc", c.file));
  }
}

TowConfig parse_tow(const std::string& text, const std::string& file, const std::vector<std::string>& overrides) {
  const YAML::Node root = load_yaml_map(text, file, "tow", overrides);
  return read_yaml(file, [&] { return parse_root(root, file); });
}

TowConfig read_tow(const std::string& path, const std::vector<std::string>& overrides) {
  if (!fs::is_regular_file(path)) throw InputError(fmt::format("{}: cannot read the tow file", path));
  return parse_tow(io::read_file_or_empty(path), path, overrides);
}

} // namespace froude
