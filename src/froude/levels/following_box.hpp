#pragma once
// A refinement box that follows a floating body (key `refinement.follow`): the box as built,
// moved by the body's CoG displacement along the followed axes at the end of every coarsest
// step. The coupling sorts particles by the box where it is, so the box moving over the fluid is
// the fluid crossing a fixed box: coarser particles coming into the shell spawn daughters, finer
// ones beyond it leave. The box stops where it would break the nesting that build_levels checked
// (its shell and the outer level's kernel support inside the box around it); the body coming
// near its faces then stops the run (refined_simulation).
#include "froude/sph/level_region.hpp"

namespace froude {

struct LevelFollow {
  int body = -1;                         // index among the finest level's bodies; -1: a fixed box
  bool axis[3] = {false, false, false}; // the axes it follows along
  bool follows() const { return body >= 0; }
};

// The box built as `base`, moved by `displacement` along f's axes, held inside `outer` with its
// shell and `margin` to spare (base itself is, as build_levels checked); `held` (if given) says
// whether that stopped it short along some axis.
inline sph::LevelRegion followed_region(const sph::LevelRegion& base, const LevelFollow& f,
                                        const double displacement[3], const sph::LevelRegion& outer, double margin,
                                        bool* held = nullptr) {
  sph::LevelRegion r = base;
  if (held) *held = false;
  if (!f.follows()) return r;
  const double spare = base.shell + margin;
  for (int a = 0; a < 3; ++a) {
    if (!f.axis[a]) continue;
    const double least = outer.lo[a] + spare - base.lo[a], most = outer.hi[a] - spare - base.hi[a];
    const double s = displacement[a] < least ? least : displacement[a] > most ? most : displacement[a];
    if (held && s != displacement[a]) *held = true;
    r.lo[a] = base.lo[a] + s;
    r.hi[a] = base.hi[a] + s;
  }
  return r;
}

// Everywhere a following box may go: unbounded along its axes (where its level keeps walls).
inline sph::LevelRegion swept_region(const sph::LevelRegion& base, const LevelFollow& f) {
  sph::LevelRegion r = base;
  for (int a = 0; a < 3; ++a)
    if (f.axis[a]) r.open_lo[a] = r.open_hi[a] = true;
  return r;
}

} // namespace froude
