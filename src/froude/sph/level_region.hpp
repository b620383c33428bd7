#pragma once
// Where a refinement level's particles belong (adaptive particle refinement, Chiron et al. 2018,
// J. Comput. Phys. 354; levels/ says how the levels are coupled). A refined box: inside it the
// fine level's particles are ordinary fluid and the coarse level's are passive (kept, moved and
// given values from the fine level, so that the coarse fluid near the box sees a complete
// neighbourhood); in a shell outside it the fine level's particles are a buffer given values from
// the coarse level; beyond the shell the fine level has none. FROUDE_HD: one rule for the host's
// loops and, later, a device stage.
#include <cstdint>

#include "froude/sph/host_device.hpp"

namespace froude::sph {

struct LevelRegion {
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0}; // the refined box
  double shell = 0;                             // the fine level's buffer depth outside it (m)
  int dim = 3;                                  // 2: the box spans every y
  // Faces that are no interface: the box reaches across a mirror plane there (the levels meet
  // their own images) or spans a periodic axis. Their depth is not counted.
  bool open_lo[3] = {false, false, false}, open_hi[3] = {false, false, false};
};

// The depth of p inside the box along the nearest face: positive inside, negative outside (the
// largest distance outside any face pair, so that the shell of depth s is the box grown by s).
FROUDE_HD double box_depth(const LevelRegion& r, const double p[3]) {
  double inside = 1e300, outside = 0;
  for (int a = 0; a < 3; ++a) {
    if ((r.dim == 2 && a == 1) || (r.open_lo[a] && r.open_hi[a])) continue;
    const double below = r.open_lo[a] ? -1e300 : r.lo[a] - p[a], above = r.open_hi[a] ? -1e300 : p[a] - r.hi[a];
    const double out = below > above ? below : above; // > 0: outside this pair of faces
    if (out > outside) outside = out;
    if (-out < inside) inside = -out;
  }
  return outside > 0 ? -outside : inside;
}

// The fine level's particle at depth d: fluid inside the box, buffer in the shell, none beyond.
enum class FineRole : std::uint8_t { fluid, buffer, outside };
FROUDE_HD FineRole fine_role(const LevelRegion& r, double d) {
  return d >= 0 ? FineRole::fluid : d >= -r.shell ? FineRole::buffer : FineRole::outside;
}

// The coarse level's particle at depth d: passive inside the box.
FROUDE_HD bool coarse_passive(double d) { return d >= 0; }

// Whether a coarse particle (spacing dp, `ratio` times the fine one) at depth d has daughters on
// the fine level, given whether it had: one coming in spawns them once they would all be inside
// the shell (the daughters sit up to (dp - dp / ratio) / 2 from its centre), and loses them once
// they would all be beyond it. The lattice at rest sits dp/2 from the shell's edge (the faces lie
// on the coarse cells' boundaries), clear of both: jitter spawns nothing.
FROUDE_HD bool within_fine_level(const LevelRegion& r, double d, double coarse_dp, int ratio, bool was) {
  const double reach = 0.5 * coarse_dp * (1.0 - 1.0 / ratio);
  return was ? d >= -r.shell - reach : d >= -r.shell + reach;
}

// What a level's particle at p is, from the level's own region (null: the coarsest level, which
// covers the domain) and the next finer level's (null: the finest): fluid; a buffer particle given
// values from the coarser level (in its own shell); a passive one given values from the finer
// level (inside the finer level's box); or beyond its level (to be removed).
enum class LevelRole : std::uint8_t { fluid, from_coarser, from_finer, outside };
FROUDE_HD LevelRole level_role(const LevelRegion* own, const LevelRegion* finer, const double p[3]) {
  if (own) {
    const FineRole r = fine_role(*own, box_depth(*own, p));
    if (r == FineRole::outside) return LevelRole::outside;
    if (r == FineRole::buffer) return LevelRole::from_coarser;
  }
  if (finer && coarse_passive(box_depth(*finer, p))) return LevelRole::from_finer;
  return LevelRole::fluid;
}

// The k-th of ratio^dim daughters of a coarse particle of spacing dp at p: the fine lattice's
// sites of the coarse particle's cell (ratio 2: p +- dp/4 along each axis).
FROUDE_HD int daughter_count(int ratio, int dim) { return dim == 2 ? ratio * ratio : ratio * ratio * ratio; }
FROUDE_HD void daughter_position(const double p[3], double dp, int ratio, int dim, int k, double out[3]) {
  const double fine = dp / ratio;
  int rest = k;
  for (int a = 0; a < 3; ++a) {
    if (dim == 2 && a == 1) { out[a] = p[a]; continue; }
    const int i = rest % ratio;
    rest /= ratio;
    out[a] = p[a] - 0.5 * dp + (i + 0.5) * fine;
  }
}

} // namespace froude::sph
