#include "froude/levels/level_builder.hpp"

#include <fmt/format.h>

#include <cmath>

#include "froude/io/input_error.hpp"

namespace froude {
namespace {

// Keeps the particles with keep[i] set (walls stay first), every field of the store alike.
void keep_particles(ParticleStore& s, const std::vector<char>& keep) {
  std::size_t nb = 0;
  for (std::size_t i = 0; i < s.boundary_count(); ++i) nb += keep[i] ? 1 : 0;
  for_each_field(s, [&](const FieldInfo&, auto& v) {
    std::size_t out = 0;
    for (std::size_t i = 0; i < v.size(); ++i)
      if (keep[i]) v[out++] = v[i];
    v.resize(out);
  });
  s.set_boundary_count(nb);
}

// The box with its faces moved out to the coarser level's lattice cell boundaries (the centred
// lattice's sites lie half a dp inside them), so that each coarser particle is wholly inside or
// outside it and its daughters tile its cell; the shell a whole number of coarser dp, at least the
// finer kernel support plus one finer dp. A face reaching across a mirror plane of the domain is
// open (the levels meet their own images there), as are both along a periodic axis it spans.
sph::LevelRegion region_of(const CaseConfig& c, const RefinementSpec& r, double coarse_dp, const PhysicsParams& fine,
                           const Domain& d) {
  sph::LevelRegion g;
  for (int a = 0; a < 3; ++a) {
    const double o = c.lattice_origin[a];
    g.lo[a] = o + std::floor((r.box.min[a] - o) / coarse_dp + 1e-9) * coarse_dp;
    g.hi[a] = o + std::ceil((r.box.max[a] - o) / coarse_dp - 1e-9) * coarse_dp;
    const bool spans = r.box.min[a] <= d.lo[a] && r.box.max[a] >= d.hi[a];
    g.open_lo[a] = (d.mirror_lo[a] && r.box.min[a] <= d.lo[a]) || (d.periodic[a] && spans);
    g.open_hi[a] = (d.mirror_hi[a] && r.box.max[a] >= d.hi[a]) || (d.periodic[a] && spans);
    if (g.open_lo[a]) g.lo[a] = d.lo[a];
    if (g.open_hi[a]) g.hi[a] = d.hi[a];
  }
  g.dim = c.dim;
  const double least = r.buffer_layers > 0 ? r.buffer_layers * fine.dp : fine.support() + fine.dp;
  g.shell = std::ceil(least / coarse_dp - 1e-9) * coarse_dp;
  return g;
}

[[noreturn]] void misfit(const CaseConfig& c, std::size_t k, const std::string& what) {
  throw InputError(fmt::format("{}: key 'refinement.{}': {}", c.file, k, what));
}

// Box k + 1 with its shell must lie inside box k (the coarsest: the domain) with level k's kernel
// support to spare, so that level k's fluid around it is whole; an open face only where the box
// around it is open too (the same mirror plane or periodic axis).
void check_nesting(const CaseConfig& c, std::size_t k, const sph::LevelRegion& inner, const sph::LevelRegion& outer,
                   double margin) {
  for (int a = 0; a < 3; ++a) {
    if (c.dim == 2 && a == 1) continue;
    const bool lo_ok = inner.open_lo[a] ? outer.open_lo[a] : inner.lo[a] - inner.shell - margin >= outer.lo[a];
    const bool hi_ok = inner.open_hi[a] ? outer.open_hi[a] : inner.hi[a] + inner.shell + margin <= outer.hi[a];
    if (!lo_ok || !hi_ok)
      misfit(c, k, fmt::format("expected a box inside {} with {:.4g} m to spare along {} (its buffer shell of "
                               "{:.4g} m and the kernel support of the level around it; a face may reach across a "
                               "symmetry plane, or the box span a periodic axis), got [{:.6g}, {:.6g}]",
                               k == 0 ? "the domain" : "the box before it", inner.shell + margin, "xyz"[a], inner.shell,
                               inner.lo[a], inner.hi[a]));
  }
}

// The domain as a region whose faces are open where it is mirrored or periodic.
sph::LevelRegion domain_region(const Domain& d, int dim) {
  sph::LevelRegion g;
  g.dim = dim;
  for (int a = 0; a < 3; ++a) {
    g.lo[a] = d.lo[a];
    g.hi[a] = d.hi[a];
    g.open_lo[a] = d.mirror_lo[a] || d.periodic[a];
    g.open_hi[a] = d.mirror_hi[a] || d.periodic[a];
  }
  return g;
}

// Floating bodies live on the finest level, deep enough in its box that the coarser level's fluid
// and the passive particles it sees (a kernel support inside the box) never reach them, nor the
// finer level's buffer: the coarser levels keep the fluid cut round them but not their particles.
void check_bodies(const CaseConfig& c, const BuiltLevels& b) {
  const ParticleStore& s = b.levels.back().particles;
  const BodyClearance near = body_too_close(s, b.regions.back(), b.levels[b.levels.size() - 2].physics);
  if (near.index == BodyClearance::none) return;
  const std::size_t i = near.index;
  misfit(c, b.regions.size() - 1,
         fmt::format("expected the floating body '{}' inside the finest box at least {:.4g} m from its faces (the "
                     "coarser level's kernel support and dp), got a particle at ({:.6g}, {:.6g}, {:.6g}) {:.4g} m {}",
                     b.levels.back().bodies.bodies[std::size_t(s.body[i] - 1)].body.name, near.least, s.x[i], s.y[i],
                     s.z[i], std::fabs(near.depth), near.depth >= 0 ? "inside" : "outside"));
}

// A coarser level without the bodies' particles (their fluid stays cut round them).
void drop_bodies(BuiltCase& b) {
  ParticleStore& s = b.particles;
  if (!s.has_bodies()) return;
  std::vector<char> keep(s.size(), 1);
  for (std::size_t i = 0; i < s.boundary_count(); ++i) keep[i] = s.body[i] == 0;
  keep_particles(s, keep);
  s.body.clear();
  s.body_lx.clear();
  s.body_ly.clear();
  s.body_lz.clear();
  b.bodies = BodySystemSpec{};
}

// The body a box follows (by name among the finest level's) and its axes: as given, or every axis
// the box has faces along. A box inside a following box moves with it.
LevelFollow follow_of(const CaseConfig& c, std::size_t k, const BuiltLevels& b) {
  const RefinementSpec& r = c.refinement[k];
  LevelFollow f;
  if (r.follow.empty()) {
    if (k > 0 && b.follows[k - 1].follows())
      misfit(c, k, "expected a box inside a following box to follow the same body (key 'follow')");
    return f;
  }
  const std::vector<FloatingBodySpec>& bodies = b.levels.back().bodies.bodies;
  std::string names;
  for (std::size_t j = 0; j < bodies.size(); ++j) {
    names += (j ? ", " : "") + bodies[j].body.name;
    if (bodies[j].body.name == r.follow) f.body = int(j);
  }
  if (f.body < 0)
    misfit(c, k, fmt::format("expected 'follow' to name a floating body ({}), got '{}'", names.empty() ? "the case has none" : names, r.follow));
  if (!c.open_boundaries.empty())
    misfit(c, k, "expected a fixed box (no key 'follow') in a case with open boundaries, whose buffers a moving box could reach");
  const sph::LevelRegion& g = b.regions[k];
  for (int a = 0; a < 3; ++a) {
    if (c.dim == 2 && a == 1) continue;
    const bool open = g.open_lo[a] || g.open_hi[a];
    const bool asked = r.follow_axes ? (r.follow_axes >> a & 1) : !open;
    if (asked && open)
      misfit(c, k, fmt::format("expected 'follow_axes' without {}: the box reaches across a symmetry plane or spans a "
                               "periodic axis there", "xyz"[a]));
    f.axis[a] = asked;
  }
  if (!(f.axis[0] || f.axis[1] || f.axis[2]))
    misfit(c, k, "expected a box that has faces along some axis to follow the body along");
  if (k > 0 && b.follows[k - 1].follows()) {
    const LevelFollow& o = b.follows[k - 1];
    if (o.body != f.body || o.axis[0] != f.axis[0] || o.axis[1] != f.axis[1] || o.axis[2] != f.axis[2])
      misfit(c, k, "expected a box inside a following box to follow the same body along the same axes");
  }
  return f;
}

} // namespace

BodyClearance body_too_close(const ParticleStore& s, const sph::LevelRegion& box, const PhysicsParams& coarser) {
  BodyClearance r;
  r.least = coarser.support() + coarser.dp;
  if (!s.has_bodies()) return r;
  r.depth = r.least;
  for (std::size_t i = 0; i < s.boundary_count(); ++i) {
    if (s.body[i] == 0) continue;
    const double p[3] = {s.x[i], s.y[i], s.z[i]};
    const double d = sph::box_depth(box, p);
    if (d < r.depth) {
      r.depth = d;
      r.index = i;
    }
  }
  return r;
}

CaseConfig level_case(const CaseConfig& c, int k, double reference_depth) {
  CaseConfig l = c;
  for (int j = 0; j < k; ++j) l.dp /= c.refinement[std::size_t(j)].ratio;
  l.reference_depth = reference_depth;
  l.refinement.clear();
  return l;
}

BuiltLevels build_levels(const CaseConfig& c) {
  if (c.lattice != Lattice::centred) misfit(c, 0, "the centred lattice (key 'lattice'), whose cells the finer levels tile");
  BuiltLevels out;
  out.levels.push_back(build_case(level_case(c, 0, c.reference_depth)));
  const double depth = out.levels[0].reference_depth;
  out.domain_region = domain_region(out.levels[0].domain, c.dim);
  for (std::size_t k = 0; k < c.refinement.size(); ++k) {
    BuiltCase b = build_case(level_case(c, int(k) + 1, depth));
    const BuiltCase& coarser = out.levels.back();
    const sph::LevelRegion region = region_of(c, c.refinement[k], coarser.physics.dp, b.physics, out.levels[0].domain);
    check_nesting(c, k, region, k == 0 ? out.domain_region : out.regions.back(), coarser.physics.support());
    out.regions.push_back(region);
    out.ratios.push_back(c.refinement[k].ratio);
    out.det_thresholds.push_back(c.refinement[k].det_threshold);
    b.open_boundaries.clear();
    out.levels.push_back(std::move(b));
  }
  for (std::size_t k = 0; k < out.regions.size(); ++k) out.follows.push_back(follow_of(c, k, out));
  check_bodies(c, out);
  for (std::size_t k = 0; k + 1 < out.levels.size(); ++k) drop_bodies(out.levels[k]);
  // Every level keeps what its region holds: the walls its fluid and buffer can reach (wherever a
  // following box may go), the fluid of its box (and shell, as level buffers), passive particles
  // inside the next finer box.
  for (std::size_t k = 0; k < out.levels.size(); ++k) {
    ParticleStore& s = out.levels[k].particles;
    const sph::LevelRegion* own = k > 0 ? &out.regions[k - 1] : nullptr;
    const sph::LevelRegion* finer = k < out.regions.size() ? &out.regions[k] : nullptr;
    std::vector<char> keep(s.size(), 1);
    const double reach = out.levels[k].physics.support();
    const sph::LevelRegion swept = own ? swept_region(*own, out.follows[k - 1]) : sph::LevelRegion{};
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double p[3] = {s.x[i], s.y[i], s.z[i]};
      if (i < s.boundary_count()) {
        keep[i] = !own || sph::box_depth(swept, p) >= -(own->shell + reach);
        continue;
      }
      const sph::LevelRole role = sph::level_role(own, finer, p);
      if (is_buffer(s.kind[i]) && role != sph::LevelRole::outside && (own || role == sph::LevelRole::from_finer))
        misfit(c, own ? k - 1 : k, "expected a box clear of the open boundaries' buffers");
      if (role == sph::LevelRole::outside) keep[i] = 0;
      else if (role == sph::LevelRole::from_coarser) s.kind[i] = std::uint8_t(ParticleKind::level_buffer);
      else if (role == sph::LevelRole::from_finer) s.kind[i] = std::uint8_t(ParticleKind::level_passive);
    }
    keep_particles(s, keep);
  }
  return out;
}

} // namespace froude
