#include "froude/towtank/tow_hull.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "froude/geometry/mesh_symmetry.hpp"
#include "froude/geometry/mesh_transform.hpp"
#include "froude/geometry/mesh_validation.hpp"
#include "froude/io/input_error.hpp"
#include "froude/towtank/tank_case.hpp"

namespace froude {
namespace {

constexpr double kDeg = M_PI / 180;

// Lowest z where the vertical line through (x, y) meets the mesh; +inf if it misses.
double lowest_hit(const TriangleMesh& m, double x, double y) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : m.triangles) {
    const auto& a = m.vertices[t[0]];
    const auto& b = m.vertices[t[1]];
    const auto& c = m.vertices[t[2]];
    const double d = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
    if (std::fabs(d) < 1e-300) continue; // vertical triangle
    const double u = ((x - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (y - a[1])) / d;
    const double v = ((b[0] - a[0]) * (y - a[1]) - (x - a[0]) * (b[1] - a[1])) / d;
    if (u < -1e-12 || v < -1e-12 || u + v > 1 + 1e-12) continue;
    best = std::min(best, a[2] + u * (b[2] - a[2]) + v * (c[2] - a[2]));
  }
  return best;
}

// Where the waterplane cuts the hull's edges: the waterline's length (along world forward) and beam.
void waterline(const TriangleMesh& m, const HydrostaticsResult& h, double& lwl, double& bwl) {
  const double* up = h.plane_normal;
  const double fwd[3] = {up[2], 0, -up[0]}; // world forward in the hull frame
  double f0 = std::numeric_limits<double>::max(), f1 = -f0, y0 = f0, y1 = -f0;
  const auto level = [&](const std::array<double, 3>& p) { return p[0] * up[0] + p[1] * up[1] + p[2] * up[2] - h.waterplane_height; };
  for (const auto& t : m.triangles)
    for (int e = 0; e < 3; ++e) {
      const auto& p = m.vertices[t[std::size_t(e)]];
      const auto& q = m.vertices[t[std::size_t((e + 1) % 3)]];
      const double a = level(p), b = level(q);
      if ((a > 0) == (b > 0)) continue;
      const double s = a / (a - b);
      const double x[3] = {p[0] + s * (q[0] - p[0]), p[1] + s * (q[1] - p[1]), p[2] + s * (q[2] - p[2])};
      const double along = x[0] * fwd[0] + x[2] * fwd[2];
      f0 = std::min(f0, along); f1 = std::max(f1, along);
      y0 = std::min(y0, x[1]); y1 = std::max(y1, x[1]);
    }
  lwl = f1 > f0 ? f1 - f0 : 0;
  bwl = y1 > y0 ? y1 - y0 : 0;
}

TriangleMesh build_mesh(const TowConfig& c, std::string& what) {
  const TowHull& h = c.hull;
  switch (h.source) {
  case HullSource::prismatic:
    what = fmt::format("prismatic hull {} x {} m, deadrise {:.4g} deg", h.prismatic.length, h.prismatic.beam,
                       h.prismatic.deadrise / kDeg);
    return prismatic_hull(h.prismatic);
  case HullSource::fridsma:
    what = fmt::format("Fridsma (1969) hull, L/b {:.4g}, deadrise {:.4g} deg", h.fridsma.length_beam_ratio,
                       h.fridsma.deadrise / kDeg);
    return prismatic_hull(fridsma_spec(h.fridsma));
  case HullSource::c1:
    what = "C1 reconstruction (Naples Systematic Series parent: main data and deadrise distribution, not the lines)";
    return c1_hull(h.c1);
  case HullSource::mesh: {
    what = fmt::format("mesh {}", h.mesh_file);
    TriangleMesh m = read_stl(h.mesh_file);
    if (h.mesh_scale != 1) {
      MeshTransform s;
      s.kind = MeshTransform::Kind::scale;
      s.v[0] = s.v[1] = s.v[2] = h.mesh_scale;
      apply_transform(m, s);
    }
    return m;
  }
  }
  return {};
}

void require_inside(const TowConfig& c, const std::string& key, const std::array<double, 3>& p, const double* lo,
                    const double* hi) {
  for (int a = 0; a < 3; ++a)
    if (!(p[std::size_t(a)] > lo[a] && p[std::size_t(a)] < hi[a]))
      throw InputError(fmt::format("{}: key 'hull.{}': expected a point inside the hull's bounding box [{:.4g}, {:.4g}] x "
                                   "[{:.4g}, {:.4g}] x [{:.4g}, {:.4g}] m (hull frame: x forward from the transom, y to port, "
                                   "z up from the keel), got [{}, {}, {}]",
                                   c.file, key, lo[0], hi[0], lo[1], hi[1], lo[2], hi[2], p[0], p[1], p[2]));
}

} // namespace

double measured_deadrise(const TriangleMesh& m, double x) {
  double half = 0;
  double top = -std::numeric_limits<double>::infinity();
  for (const auto& v : m.vertices) { half = std::max(half, std::fabs(v[1])); top = std::max(top, v[2]); }
  // The station's half-beam: the widest y a vertical ray still meets the hull at.
  double lo = 0, hi = half;
  if (!std::isfinite(lowest_hit(m, x, 0))) return std::nan("");
  for (int it = 0; it < 40; ++it) {
    const double mid = 0.5 * (lo + hi);
    (std::isfinite(lowest_hit(m, x, mid)) ? lo : hi) = mid;
  }
  const double z1 = lowest_hit(m, x, 0.15 * lo), z2 = lowest_hit(m, x, 0.6 * lo);
  if (!std::isfinite(z1) || !std::isfinite(z2) || lo <= 0) return std::nan("");
  return std::atan2(z2 - z1, 0.45 * lo);
}

TowHullModel make_tow_hull(const TowConfig& c) {
  TowHullModel r;
  r.mesh = build_mesh(c, r.description);
  require_solid(r.mesh, fmt::format("{}: hull", c.file));
  const MeshProperties p = mesh_properties(r.mesh);
  for (int a = 0; a < 3; ++a) { r.lo[a] = p.lo[a]; r.hi[a] = p.hi[a]; }
  r.loa = p.hi[0] - p.lo[0];
  r.max_beam = p.hi[1] - p.lo[1];
  const TowHull& h = c.hull;
  require_inside(c, "cog", h.cog, r.lo, r.hi);
  r.towing_point = h.towing_point ? *h.towing_point : h.cog;
  if (h.towing_point) require_inside(c, "towing_point", r.towing_point, r.lo, r.hi);
  if (std::fabs(h.cog[1]) > 1e-9 * r.max_beam || std::fabs(r.towing_point[1]) > 1e-9 * r.max_beam)
    throw InputError(fmt::format("{}: key 'hull.cog': the CoG and towing point must lie on the centre plane y = 0 (the rig "
                                 "frees heave and pitch only)", c.file));
  r.symmetric = mirror_symmetric(r.mesh, 1, 0.0, 1e-9 * r.loa);
  r.gyration = h.gyration ? *h.gyration : std::array<double, 3>{0.35 * r.max_beam, 0.25 * r.loa, 0.25 * r.loa};
  HydrostaticsInput in;
  in.mass = h.mass;
  in.rho = tow_case_physics(c).rho0;
  for (int a = 0; a < 3; ++a) in.cog[a] = h.cog[std::size_t(a)];
  r.hydro = solve_hydrostatics(r.mesh, in, fmt::format("{}: hull", c.file));
  waterline(r.mesh, r.hydro, r.lwl, r.bwl);
  r.savitsky_beam = h.beam ? *h.beam : r.max_beam;
  const double lcg = h.cog[0];
  if (h.deadrise) {
    r.deadrise = *h.deadrise;
    r.deadrise_rule = "given (hull.deadrise)";
  } else if (h.source == HullSource::prismatic) {
    r.deadrise = h.prismatic.deadrise;
    r.deadrise_rule = "the prismatic hull's constant deadrise";
  } else if (h.source == HullSource::fridsma) {
    r.deadrise = h.fridsma.deadrise;
    r.deadrise_rule = "the Fridsma hull's constant deadrise";
  } else if (h.source == HullSource::c1) {
    r.deadrise = c1_deadrise(h.c1, lcg);
    r.deadrise_rule = fmt::format("the C1 deadrise distribution at the LCG station (x = {:.4g} m)", lcg);
  } else {
    r.deadrise = measured_deadrise(r.mesh, lcg);
    r.deadrise_rule = fmt::format("measured on the mesh's bottom at the LCG station (x = {:.4g} m)", lcg);
    if (!std::isfinite(r.deadrise) || r.deadrise <= 0 || r.deadrise >= 60 * kDeg)
      throw InputError(fmt::format("{}: key 'hull.deadrise': the deadrise at the LCG station could not be measured on the "
                                   "mesh (got {:.4g} deg); give it (degrees)", c.file, r.deadrise / kDeg));
  }
  return r;
}

} // namespace froude
