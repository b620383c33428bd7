#include "froude/setup/particle_generator.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <unordered_set>

#include <unistd.h>

#include "froude/geometry/box_mesh.hpp"
#include "froude/geometry/conforming_layers.hpp"
#include "froude/geometry/mesh_solid.hpp"
#include "froude/io/input_error.hpp"

namespace froude {
namespace {


// Calls f(i, j, k, x, y, z) for every lattice site inside the box [lo, hi].
template <class F>
void for_sites(const ParticleLattice& L, const double lo[3], const double hi[3], F&& f) {
  long r[3][2];
  for (int a = 0; a < 3; ++a) {
    if (L.dim == 2 && a == 1) { r[a][0] = r[a][1] = 0; continue; }
    L.index_range(a, lo[a], hi[a], r[a][0], r[a][1]);
  }
  for (long k = r[2][0]; k <= r[2][1]; ++k)
    for (long j = r[1][0]; j <= r[1][1]; ++j)
      for (long i = r[0][0]; i <= r[0][1]; ++i)
        f(i, j, k, L.coord(0, i), L.dim == 3 ? L.coord(1, j) : 0.0, L.coord(2, k));
}

bool inside(const Box& b, double x, double y, double z, int dim, double tol) {
  return x > b.min[0] - tol && x < b.max[0] + tol && z > b.min[2] - tol && z < b.max[2] + tol &&
         (dim == 2 || (y > b.min[1] - tol && y < b.max[1] + tol));
}

// Face bit for the low and high side of each axis.
constexpr unsigned kLowFace[3] = {face_left, face_front, face_bottom};
constexpr unsigned kHighFace[3] = {face_right, face_back, face_top};

// The meshes of a case on its lattice, and the two questions the generator asks of every site:
// is it in a void (no particle at all), is it kept from the fluid by an obstacle.
class Solids {
public:
  Solids(const CaseConfig& c, const ParticleLattice& L) : c_(c) {
    for (const auto& g : c.geometry) {
      if (!g.mesh) { meshes_.emplace_back(); continue; }
      const double reach = std::max(std::max(g.layers, 1) * L.dp, 0.5 * L.dp);
      meshes_.push_back(std::make_unique<MeshSolid>(*g.mesh, L, reach));
    }
  }
  const MeshSolid* mesh(std::size_t item) const { return meshes_[item].get(); }
  bool in_void(long i, long j, double x, double y, double z) const {
    const double tol = 1e-6 * c_.dp;
    for (std::size_t n = 0; n < c_.geometry.size(); ++n) {
      const GeometryItem& g = c_.geometry[n];
      if (g.kind != GeometryKind::cut) continue;
      if (g.mesh ? meshes_[n]->inside(i, j, z) : inside(g.box, x, y, z, c_.dim, tol)) return true;
    }
    return false;
  }
  bool in_obstacle(long i, long j, double x, double y, double z) const {
    const double tol = 1e-6 * c_.dp;
    for (std::size_t n = 0; n < c_.geometry.size(); ++n) {
      const GeometryItem& g = c_.geometry[n];
      if (g.kind != GeometryKind::obstacle) continue;
      // A box on the lattice gives the fluid the sites outside it; a conforming body's outer
      // layer lies dp/2 inside its faces wherever they fall, so the fluid keeps dp/2 off them (as
      // it does off a mesh).
      const double margin = g.layout == ParticleLayout::conforming ? 0.5 * c_.dp - tol : -tol;
      if (g.mesh ? excludes_fluid(*meshes_[n], i, j, x, y, z) : inside(g.box, x, y, z, c_.dim, margin)) return true;
    }
    return false;
  }

private:
  const CaseConfig& c_;
  std::vector<std::unique_ptr<MeshSolid>> meshes_;
};

// The sites of a wall (layers outside the chosen faces) or an obstacle (layers inside them).
// interface: mDBC's, whose normal and distance every site needs, corners included (the vector to
// the corner, so the ghost node is the site's image through it), measured to the interface, which
// lies half a dp outside the first layer: on the face on the centred lattice, dp/2 off it on the
// nodes lattice (where the first layer lies on the face). Otherwise (DBC's wall models) the faces'
// normals and depths below the face, none at corners.
template <class F>
void for_wall_sites(const ParticleLattice& L, const GeometryItem& g, bool interface, F&& f) {
  const double thick = g.layers * L.dp;
  // On the nodes lattice the first layer lies on the face; on the centred one dp/2 off it.
  const double half = L.shift == 0 ? 0.5 * L.dp : 0.0;
  const bool outward = g.kind == GeometryKind::wall;
  double lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    lo[a] = g.box.min[a];
    hi[a] = g.box.max[a];
    if (outward) {
      if (g.faces & kLowFace[a]) lo[a] -= thick - half;
      if (g.faces & kHighFace[a]) hi[a] += thick - half;
    }
  }
  for_sites(L, lo, hi, [&](long i, long j, long k, double x, double y, double z) {
    const double p[3] = {x, y, z};
    // The slabs (faces) this site belongs to; with exactly one, its normal and depth are those of
    // that face. Normals point into the fluid: out of the box for obstacles, into it for walls.
    int slabs = 0;
    float normal[3] = {0, 0, 0};
    float depth = 0;
    for (int a = 0; a < 3; ++a) {
      if (L.dim == 2 && a == 1) continue;
      const bool low = outward ? (g.faces & kLowFace[a]) && p[a] < g.box.min[a] + half
                               : (g.faces & kLowFace[a]) && p[a] < g.box.min[a] + thick - half;
      const bool high = outward ? (g.faces & kHighFace[a]) && p[a] > g.box.max[a] - half
                                : (g.faces & kHighFace[a]) && p[a] > g.box.max[a] - thick + half;
      if (low) {
        ++slabs;
        normal[a] = outward ? 1.f : -1.f;
        depth = float(outward ? g.box.min[a] - p[a] : p[a] - g.box.min[a]);
      }
      if (high) {
        ++slabs;
        normal[a] = outward ? -1.f : 1.f;
        depth = float(outward ? p[a] - g.box.max[a] : g.box.max[a] - p[a]);
      }
    }
    if (slabs == 0) return;
    if (interface) {
      // The nearest interface point: each slab's face moved by `half` towards the fluid.
      double v[3] = {0, 0, 0}, len2 = 0;
      for (int a = 0; a < 3; ++a) {
        if (normal[a] == 0.f) continue;
        const bool low_face = outward == (normal[a] > 0);
        const double face = low_face ? g.box.min[a] : g.box.max[a];
        v[a] = face + double(normal[a]) * half - p[a];
        len2 += v[a] * v[a];
      }
      const double len = std::sqrt(len2);
      for (int a = 0; a < 3; ++a) normal[a] = len > 0 ? float(v[a] / len) : 0.f;
      depth = float(len);
    } else if (slabs > 1) {
      normal[0] = normal[1] = normal[2] = 0.f;
      depth = 0.f;
    }
    f(i, j, k, x, y, z, normal, std::max(depth, 0.f));
  });
}

// Lattice sites of a box grown by `grow_lo`/`grow_hi` spacings per axis (in doubles: the
// point is to refuse sizes before any integer could overflow).
double site_count(const CaseConfig& c, const Box& b, const double grow_lo[3], const double grow_hi[3]) {
  double n = 1;
  for (int a = 0; a < 3; ++a) {
    if (c.dim == 2 && a == 1) continue;
    n *= std::max(0.0, std::floor((b.max[a] - b.min[a]) / c.dp + grow_lo[a] + grow_hi[a]) + 1);
  }
  return n;
}

// Every lattice index must fit the 21 bits per axis of lattice_key, and the particle count the
// 32-bit ids and this machine's memory: refuse before allocating anything.
void check_size(const CaseConfig& c) {
  constexpr double kMaxIndex = double(1L << 20) - 2;
  const char* axis[3] = {"x", "y", "z"};
  double total = 0;
  for (std::size_t n = 0; n < c.geometry.size(); ++n) {
    const GeometryItem& g = c.geometry[n];
    const double layers = g.kind == GeometryKind::wall ? g.layers : 0;
    for (int a = 0; a < 3; ++a) {
      if (c.dim == 2 && a == 1) continue;
      const double lo = (g.box.min[a] - c.lattice_origin[a]) / c.dp - layers;
      const double hi = (g.box.max[a] - c.lattice_origin[a]) / c.dp + layers;
      if (!(std::abs(lo) < kMaxIndex && std::abs(hi) < kMaxIndex))
        throw InputError(fmt::format("{}: key 'geometry.{}': the box lies more than {:.0f} particle spacings from the "
                                     "lattice origin along {} (dp = {} m); use a larger dp or move lattice_origin",
                                     c.file, n, kMaxIndex, axis[a], c.dp));
    }
    const double zero[3] = {0, 0, 0};
    double out[3] = {0, 0, 0}, in[3] = {0, 0, 0};
    for (int a = 0; a < 3; ++a) {
      const bool lo = g.faces & kLowFace[a], hi = g.faces & kHighFace[a];
      (g.kind == GeometryKind::wall ? out : in)[a] = (lo ? 1 : 0) + (hi ? 1 : 0);
    }
    if (g.mesh) {
      if (g.kind == GeometryKind::obstacle) total += site_count(c, g.box, zero, zero); // at most its bounding box
      continue;
    }
    if (g.kind == GeometryKind::fluid) total += site_count(c, g.box, zero, zero);
    if (g.kind == GeometryKind::wall) {
      for (double& v : out) v *= g.layers * 0.5;
      total += site_count(c, g.box, out, out) - site_count(c, g.box, zero, zero);
    }
    if (g.kind == GeometryKind::obstacle) {
      for (double& v : in) v *= -g.layers * 0.5;
      total += site_count(c, g.box, zero, zero) - site_count(c, g.box, in, in);
    }
  }
  if (total > 4294967295.0)
    throw InputError(fmt::format("{}: the geometry makes about {:.3g} particles at dp = {} m, more than the 4,294,967,295 "
                                 "a run can number",
                                 c.file, total, c.dp));
  // About 250 bytes per particle while the case is built (records, store, solver arrays).
  const double need = 250.0 * total;
  const double have = double(sysconf(_SC_PHYS_PAGES)) * double(sysconf(_SC_PAGE_SIZE));
  if (have > 0 && need > have)
    throw InputError(fmt::format("{}: the geometry makes about {:.3g} particles at dp = {} m, which needs about {:.3g} GB "
                                 "of memory; this machine has {:.3g} GB",
                                 c.file, total, c.dp, need / 1e9, have / 1e9));
}

} // namespace

// Along a periodic axis only [lo, hi) holds particles: a site at hi or beyond is the image of
// one at the other end. Beyond a mirror face a site is the image of one inside (a body or wall
// given whole keeps only its part in the domain); the fluid's lattice never puts one on the face
// (check_symmetry_planes), a floating body's may (add_body).
bool beyond_mirror(const CaseConfig& c, double x, double y, double z, double tol) {
  if (!c.domain) return false;
  const double p[3] = {x, y, z};
  const Domain& d = *c.domain;
  for (int a = 0; a < 3; ++a)
    if ((d.mirror_lo[a] && p[a] < d.lo[a] - tol) || (d.mirror_hi[a] && p[a] > d.hi[a] + tol)) return true;
  return false;
}

bool is_image_site(const CaseConfig& c, double x, double y, double z, double tol) {
  if (!c.domain) return false;
  const double p[3] = {x, y, z};
  for (int a = 0; a < 3; ++a)
    if (c.domain->periodic[a] && (p[a] < c.domain->lo[a] - tol || p[a] >= c.domain->hi[a] - tol)) return true;
  return beyond_mirror(c, x, y, z, tol);
}

// The buffer of each open boundary: the lattice sites up to `layers` dp behind the threshold,
// across the fluid boxes' cross-section (their bounding box), up to the zone's level.
void add_buffers(const CaseConfig& c, const ParticleLattice& L, const Solids& solids,
                 const std::unordered_set<std::uint64_t>& wall_sites, GeneratedParticles& out) {
  const double tol = 1e-6 * c.dp;
  double top = -1e300;
  for (const auto& r : out.fluid) top = std::max(top, r.z);
  top += c.lattice == Lattice::centred ? 0.5 * c.dp : 0.0;
  const double* v0 = nullptr;
  for (const auto& g : c.geometry)
    if (g.kind == GeometryKind::fluid && !v0) v0 = g.velocity;
  for (std::size_t k = 0; k < c.open_boundaries.size(); ++k) {
    const OpenBoundarySpec& zn = c.open_boundaries[k];
    const double level = zn.level == ZoneLevel::fixed    ? zn.z_level
                         : zn.level == ZoneLevel::series ? zn.level_series.at(0)
                                                         : top;
    out.zone_levels.push_back(level);
    // The sites within T behind the threshold, inside the fluid boxes' bounding box grown by T
    // along the normal (the buffer extends the fluid through the threshold, not below its floor),
    // the domain, and below the level.
    Box b;
    for (int a = 0; a < 3; ++a) { b.min[a] = 1e300; b.max[a] = -1e300; }
    for (const auto& g : c.geometry)
      if (g.kind == GeometryKind::fluid)
        for (int a = 0; a < 3; ++a) { b.min[a] = std::min(b.min[a], g.box.min[a]); b.max[a] = std::max(b.max[a], g.box.max[a]); }
    const double T = zn.layers * c.dp;
    for (int a = 0; a < 3; ++a) {
      if (c.dim == 2 && a == 1) continue;
      b.min[a] -= T * std::fabs(zn.normal[a]);
      b.max[a] += T * std::fabs(zn.normal[a]);
      // Particles created at the back of the buffer must be inside the domain, or they would be
      // excluded as soon as they appear.
      const bool leaves = (zn.normal[a] > 0 && b.min[a] < c.domain->lo[a] - tol) ||
                          (zn.normal[a] < 0 && b.max[a] > c.domain->hi[a] + tol);
      if (leaves && !c.domain->periodic[a])
        throw InputError(fmt::format("{}: key 'open_boundaries.{}': the buffer ({} layers x dp = {:.4g} m behind the "
                                     "threshold) reaches outside the domain; extend 'domain' (and the walls under it)",
                                     c.file, k, zn.layers, T));
      b.min[a] = std::max(b.min[a], c.domain->lo[a]);
      b.max[a] = std::min(b.max[a], c.domain->hi[a]);
    }
    b.max[2] = std::min(b.max[2], level);
    for_sites(L, b.min, b.max, [&](long i, long j, long kk, double x, double y, double z) {
      const double s = (x - zn.point[0]) * zn.normal[0] + (y - zn.point[1]) * zn.normal[1] + (z - zn.point[2]) * zn.normal[2];
      if (!(s < 0 && s >= -T - tol)) return;
      if (wall_sites.count(lattice_key(i, j, kk)) || is_image_site(c, x, y, z, tol)) return;
      if (solids.in_void(i, j, x, y, z) || solids.in_obstacle(i, j, x, y, z)) return;
      ParticleRecord r;
      r.x = x; r.y = y; r.z = z;
      const bool imposed = zn.velocity != ZoneVelocity::extrapolated;
      const double u = !imposed || zn.ramp_time > 0 ? 0.0
                       : zn.velocity == ZoneVelocity::fixed  ? zn.speed
                       : zn.velocity == ZoneVelocity::series ? zn.speed_series.at(0)
                                                             : zn.speed_series.at(z);
      const double v[3] = {imposed ? u * zn.normal[0] : (v0 ? v0[0] : 0.0), imposed ? u * zn.normal[1] : (v0 ? v0[1] : 0.0),
                           imposed ? u * zn.normal[2] : (v0 ? v0[2] : 0.0)};
      r.vx = float(v[0]); r.vy = float(v[1]); r.vz = float(v[2]);
      r.rho = float(c.rho0);
      r.kind = ParticleKind(buffer_kind(k));
      out.fluid.push_back(r);
    });
  }
}

ParticleRecord wall_record(const CaseConfig& c, const GeometryItem& g, const MeshSite& s) {
  ParticleRecord r;
  r.x = s.x; r.y = s.y; r.z = s.z;
  for (int a = 0; a < 3; ++a) r.wall_normal[a] = s.normal[a];
  r.wall_dist = s.depth;
  r.body = g.body;
  r.vx = float(g.velocity[0]); r.vy = float(g.velocity[1]); r.vz = float(g.velocity[2]);
  r.rho = float(c.rho0);
  r.kind = ParticleKind::fixed_wall;
  return r;
}

// Wall particles from a mesh obstacle: its surface layers or the whole solid.
void add_mesh_walls(const CaseConfig& c, std::size_t item, const MeshSolid& solid, const Solids& solids,
                    std::unordered_set<std::uint64_t>& wall_sites, GeneratedParticles& out) {
  const GeometryItem& g = c.geometry[item];
  MeshSetReport rep;
  rep.item = item;
  rep.file = g.mesh_file;
  rep.fill = g.fill;
  rep.layers = g.layers;
  const double tol = 1e-6 * c.dp;
  std::size_t kept = 0;
  for (const MeshSite& s : mesh_sites(solid, *g.mesh, g.fill, g.layers, rep.report)) {
    if (solids.in_void(s.i, s.j, s.x, s.y, s.z) || is_image_site(c, s.x, s.y, s.z, tol) ||
        !wall_sites.insert(lattice_key(s.i, s.j, s.k)).second)
      continue;
    out.walls.push_back(wall_record(c, g, s));
    ++kept;
  }
  rep.report.particles = kept; // after voids, periodic images and shared sites
  out.mesh_reports.push_back(rep);
}

// A floating body's particles in layers along its surface: mDBC's at dp/2, 3 dp/2, ... inside its
// surface (the interface); DBC's at dp, 2 dp, ... (the fluid keeps about one dp off them).
void add_conforming_body(const CaseConfig& c, std::size_t item, const TriangleMesh& shape, const ParticleLattice& L,
                         GeneratedParticles& out) {
  const GeometryItem& g = c.geometry[item];
  const bool mdbc = c.boundary == BoundaryModel::mdbc;
  const int layers = std::max(g.layers, 1);
  const double first = mdbc ? 0.5 : 1.0;
  std::vector<MirrorPlane> mirrors;
  if (c.domain)
    for (int a = 0; a < 3; ++a) {
      if (c.domain->mirror_lo[a]) mirrors.push_back({a, c.domain->lo[a], 1});
      if (c.domain->mirror_hi[a]) mirrors.push_back({a, c.domain->hi[a], -1});
    }
  MeshSetReport rep;
  rep.item = item;
  rep.file = g.mesh ? g.mesh_file : fmt::format("body box {}", c.bodies[std::size_t(g.body)].name);
  rep.fill = g.fill;
  rep.layers = layers;
  rep.body = true;
  rep.mdbc = mdbc;
  rep.conforming = true;
  // A symmetric body not cut by a mirror there gets its half's layers (as a mirror would make them)
  // and their reflection, so the whole body and its half in a half domain hold the same particles.
  const int sa = g.symmetric_axis;
  bool reflect = false;
  if (sa >= 0) {
    const double tol = 1e-6 * c.dp;
    reflect = std::none_of(mirrors.begin(), mirrors.end(), [&](const MirrorPlane& m) {
      return m.axis == sa && std::fabs(m.at - g.symmetric_at) <= tol;
    });
    if (reflect) mirrors.insert(mirrors.begin(), MirrorPlane{sa, g.symmetric_at, 1});
  }
  const std::vector<MeshSite> sites = conforming_sites(shape, L, g.fill, layers, first, mirrors, rep.report,
                                                       rep.conforming_stats);
  for (const MeshSite& s : sites) out.walls.push_back(wall_record(c, g, s));
  if (reflect)
    for (MeshSite s : sites) {
      double* x = sa == 0 ? &s.x : sa == 1 ? &s.y : &s.z;
      if (std::fabs(*x - g.symmetric_at) <= 1e-6 * c.dp) continue; // on the plane: its own image
      *x = 2 * g.symmetric_at - *x;
      s.normal[sa] = -s.normal[sa];
      out.walls.push_back(wall_record(c, g, s));
      ++rep.report.particles;
      if (!s.deep) ++rep.conforming_stats.layer_particles;
    }
  out.mesh_reports.push_back(rep);
}

// A floating body's particles. DBC keeps the fluid about one dp off the outermost boundary
// particles, so the body's fluid-facing surface lies half a dp outside particles placed dp/2
// inside it (measured: a 2-D box floated 0.75 dp high at dp = 0.02 m). Its particles therefore sit
// on the lattice shifted by dp/2 (centred <-> nodes) and one dp or more inside the surface: a box
// with faces on cell faces then has its outer layer exactly one dp inside, and its effective
// surface on the geometry. They move with the body, so they need not share the fluid's sites.
//
// With mDBC the surface is the boundary interface itself (the ghost nodes mirror across it): the
// particles sit on the fluid's lattice, from the first site inside the surface (dp/2 inside where a
// face lies on a cell face) inwards, and their normals and distances are the mesh's.
void add_body(const CaseConfig& c, std::size_t item, const ParticleLattice& L, GeneratedParticles& out) {
  const GeometryItem& g = c.geometry[item];
  const TriangleMesh shape = g.mesh ? *g.mesh
                             : body_box_mesh(g.box.min, g.box.max, c.dim);
  const bool mdbc = c.boundary == BoundaryModel::mdbc;
  if (g.layout == ParticleLayout::conforming) return add_conforming_body(c, item, shape, L, out);
  ParticleLattice shifted = L;
  if (!mdbc) shifted.shift = L.shift == 0 ? 0.5 : 0.0;
  const int layers = std::max(g.layers, 1) + (mdbc ? 0 : 1); // DBC: the first dp is the gap
  const MeshSolid solid(shape, shifted, (layers + 1) * c.dp);
  MeshSetReport rep;
  rep.item = item;
  rep.file = g.mesh ? g.mesh_file : fmt::format("body box {}", c.bodies[std::size_t(g.body)].name);
  rep.fill = g.fill;
  rep.layers = g.layers;
  const double inset = mdbc ? 0.0 : c.dp * (1 - 1e-6);
  std::size_t kept = 0;
  // A body cut by a mirror plane keeps its sites on the domain side; its lattice (shifted) puts
  // sites on the plane, each the one particle of the whole body there (CellImage::is_itself).
  const double tol = 1e-6 * c.dp;
  for (const MeshSite& s : mesh_sites(solid, shape, g.fill, layers, rep.report)) {
    if ((!s.deep && s.depth < inset) || beyond_mirror(c, s.x, s.y, s.z, tol)) continue;
    out.walls.push_back(wall_record(c, g, s));
    ++kept;
  }
  rep.report.particles = kept;
  rep.body = true;
  rep.mdbc = mdbc;
  out.mesh_reports.push_back(rep);
}

GeneratedParticles generate_particles(const CaseConfig& c) {
  check_size(c);
  const ParticleLattice L{{c.lattice_origin[0], c.lattice_origin[1], c.lattice_origin[2]},
                          c.dp, c.lattice == Lattice::centred ? 0.5 : 0.0, c.dim};
  const double tol = 1e-6 * c.dp;
  const Solids solids(c, L);
  GeneratedParticles out;
  std::unordered_set<std::uint64_t> wall_sites;
  for (std::size_t n = 0; n < c.geometry.size(); ++n) {
    const GeometryItem& g = c.geometry[n];
    if (g.kind != GeometryKind::wall && g.kind != GeometryKind::obstacle) continue;
    if (g.body >= 0) { add_body(c, n, L, out); continue; }
    if (g.mesh) { add_mesh_walls(c, n, *solids.mesh(n), solids, wall_sites, out); continue; }
    for_wall_sites(L, g, c.boundary == BoundaryModel::mdbc, [&](long i, long j, long k, double x, double y, double z, const float* normal, float depth) {
      if (solids.in_void(i, j, x, y, z) || is_image_site(c, x, y, z, tol) || !wall_sites.insert(lattice_key(i, j, k)).second)
        return;
      ParticleRecord r;
      r.x = x; r.y = y; r.z = z;
      for (int a = 0; a < 3; ++a) r.wall_normal[a] = normal[a];
      r.wall_dist = depth;
      r.body = g.body;
      r.vx = float(g.velocity[0]); r.vy = float(g.velocity[1]); r.vz = float(g.velocity[2]);
      r.rho = float(c.rho0);
      r.kind = ParticleKind::fixed_wall;
      out.walls.push_back(r);
    });
  }
  auto behind_a_zone = [&](double x, double y, double z) {
    for (const auto& zn : c.open_boundaries)
      if ((x - zn.point[0]) * zn.normal[0] + (y - zn.point[1]) * zn.normal[1] + (z - zn.point[2]) * zn.normal[2] < 0)
        return true;
    return false;
  };
  std::unordered_set<std::uint64_t> fluid_sites;
  for (const auto& g : c.geometry) {
    if (g.kind != GeometryKind::fluid) continue;
    for_sites(L, g.box.min, g.box.max, [&](long i, long j, long k, double x, double y, double z) {
      const std::uint64_t key = lattice_key(i, j, k);
      if (wall_sites.count(key) || solids.in_void(i, j, x, y, z) || is_image_site(c, x, y, z, tol) ||
          behind_a_zone(x, y, z) || solids.in_obstacle(i, j, x, y, z))
        return;
      if (!fluid_sites.insert(key).second) return;
      ParticleRecord r;
      r.x = x; r.y = y; r.z = z;
      r.vx = float(g.velocity[0]); r.vy = float(g.velocity[1]); r.vz = float(g.velocity[2]);
      r.rho = float(c.rho0);
      r.kind = ParticleKind::fluid;
      out.fluid.push_back(r);
    });
  }
  add_buffers(c, L, solids, wall_sites, out);
  return out;
}

} // namespace froude

namespace froude {

std::string describe(const MeshSetReport& m) {
  const MeshFillReport& r = m.report;
  if (m.body && m.conforming) {
    const ConformingStats& st = m.conforming_stats;
    return fmt::format("geometry.{} ({}): {} particles, {} of them in {} layers along the body's surface at {} dp, {} dp, "
                       "... inside it ({} dropped where a layer folds over the middle of a thin part), proposed "
                       "by a lattice in {}; nearest neighbours in a layer {:.2f} dp apart on average, never under "
                       "{:.2f} dp; depths within {:.2f} dp of the layer's; the body's mass and inertia come from the "
                       "case and the geometry, not from its particles",
                       m.item, m.file, r.particles, st.layer_particles, m.layers, m.mdbc ? "0.5" : "1",
                       m.mdbc ? "1.5" : "2", st.dropped,
                       st.body_frame ? "the body's own frame (its centroid and principal axes)"
                                     : "the case's frame (a mirror plane is not normal to a body axis)",
                       st.mean_spacing, st.min_spacing, st.max_depth_error);
  }
  if (m.body && m.mdbc)
    return fmt::format("geometry.{} ({}): {} particles ({}) on the fluid's lattice from the first site inside the body's "
                       "surface, which is mDBC's boundary interface; the body's mass and inertia come from the case and "
                       "the geometry, not from its particles",
                       m.item, m.file, r.particles,
                       m.fill == MeshFill::solid ? std::string("the whole solid") : fmt::format("{} layers", m.layers));
  if (m.body)
    return fmt::format("geometry.{} ({}): {} particles ({}), one dp or more inside the body's surface, so that the "
                       "surface the fluid sees (about one dp beyond the outer particles) lies on the geometry; the "
                       "body's mass and inertia come from the case and the geometry, not from its particles",
                       m.item, m.file, r.particles,
                       m.fill == MeshFill::solid ? std::string("the whole solid") : fmt::format("{} layers", m.layers));
  return fmt::format("geometry.{} ({}): {} particles ({}); the lattice holds {:.6g} {} against the mesh's {:.6g}: "
                     "volume error {:+.2f} %",
                     m.item, m.file, r.particles,
                     m.fill == MeshFill::solid ? std::string("the whole solid") : fmt::format("{} surface layers", m.layers),
                     r.lattice_volume, r.dim == 3 ? "m3" : "m2 (section y = 0)", r.mesh_volume, 100 * r.volume_error());
}

} // namespace froude
