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
// finer kernel support plus one finer dp.
sph::LevelRegion region_of(const CaseConfig& c, const RefinementSpec& r, double coarse_dp, const PhysicsParams& fine) {
  sph::LevelRegion g;
  for (int a = 0; a < 3; ++a) {
    const double o = c.lattice_origin[a];
    g.lo[a] = o + std::floor((r.box.min[a] - o) / coarse_dp + 1e-9) * coarse_dp;
    g.hi[a] = o + std::ceil((r.box.max[a] - o) / coarse_dp - 1e-9) * coarse_dp;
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
// support to spare, so that level k's fluid around it is whole.
void check_nesting(const CaseConfig& c, std::size_t k, const sph::LevelRegion& inner, const double lo[3],
                   const double hi[3], double margin) {
  for (int a = 0; a < 3; ++a) {
    if (c.dim == 2 && a == 1) continue;
    if (inner.lo[a] - inner.shell - margin < lo[a] || inner.hi[a] + inner.shell + margin > hi[a])
      misfit(c, k, fmt::format("expected a box inside {} with {:.4g} m to spare along {} (its buffer shell of "
                               "{:.4g} m and the kernel support of the level around it), got [{:.6g}, {:.6g}]",
                               k == 0 ? "the domain" : "the box before it", inner.shell + margin, "xyz"[a], inner.shell,
                               inner.lo[a], inner.hi[a]));
  }
}

} // namespace

CaseConfig level_case(const CaseConfig& c, int k, double reference_depth) {
  CaseConfig l = c;
  for (int j = 0; j < k; ++j) l.dp /= c.refinement[std::size_t(j)].ratio;
  l.reference_depth = reference_depth;
  l.refinement.clear();
  return l;
}

BuiltLevels build_levels(const CaseConfig& c) {
  if (c.lattice != Lattice::centred) misfit(c, 0, "the centred lattice (key 'lattice'), whose cells the finer levels tile");
  if (c.backend == BackendKind::device) misfit(c, 0, "the CPU backend (the levels' coupling runs on the host; key 'backend')");
  if (!c.bodies.empty()) misfit(c, 0, "floating bodies in a refined case are not supported yet (remove one or the other)");
  BuiltLevels out;
  out.levels.push_back(build_case(level_case(c, 0, c.reference_depth)));
  const double depth = out.levels[0].reference_depth;
  for (std::size_t k = 0; k < c.refinement.size(); ++k) {
    BuiltCase b = build_case(level_case(c, int(k) + 1, depth));
    const BuiltCase& coarser = out.levels.back();
    const sph::LevelRegion region = region_of(c, c.refinement[k], coarser.physics.dp, b.physics);
    if (k == 0) check_nesting(c, k, region, coarser.domain.lo, coarser.domain.hi, coarser.physics.support());
    else check_nesting(c, k, region, out.regions.back().lo, out.regions.back().hi, coarser.physics.support());
    out.regions.push_back(region);
    out.ratios.push_back(c.refinement[k].ratio);
    out.det_thresholds.push_back(c.refinement[k].det_threshold);
    b.open_boundaries.clear();
    out.levels.push_back(std::move(b));
  }
  // Every level keeps what its region holds: the walls its fluid and buffer can reach, the fluid
  // of its box (and shell, as level buffers), passive particles inside the next finer box.
  for (std::size_t k = 0; k < out.levels.size(); ++k) {
    ParticleStore& s = out.levels[k].particles;
    const sph::LevelRegion* own = k > 0 ? &out.regions[k - 1] : nullptr;
    const sph::LevelRegion* finer = k < out.regions.size() ? &out.regions[k] : nullptr;
    std::vector<char> keep(s.size(), 1);
    const double reach = out.levels[k].physics.support();
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double p[3] = {s.x[i], s.y[i], s.z[i]};
      if (i < s.boundary_count()) {
        keep[i] = !own || sph::box_depth(*own, p) >= -(own->shell + reach);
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
