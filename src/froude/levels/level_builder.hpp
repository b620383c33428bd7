#pragma once
// The levels of a case with refinement boxes (key `refinement`): each level built as a case of
// its own at dp / ratio^k, keeping the particles its region holds (levels/refined_simulation.hpp
// couples them). The coarsest level is the case as written; every level takes its c0 and its
// reference depth, so that all share one equation of state.
#include <vector>

#include "froude/levels/following_box.hpp"
#include "froude/setup/case_builder.hpp"
#include "froude/sph/level_region.hpp"

namespace froude {

struct BuiltLevels {
  std::vector<BuiltCase> levels;             // coarsest first
  std::vector<sph::LevelRegion> regions;     // regions[k]: level k + 1's box and shell
  std::vector<int> ratios;                   // ratios[k]: level k's dp over level k + 1's
  std::vector<double> det_thresholds;        // per region: the corrected interpolation's
  std::vector<LevelFollow> follows;          // per region: the body it follows, if any
  sph::LevelRegion domain_region;            // the coarsest level's domain (faces open where mirrored or periodic)
};

// Throws InputError (the case file and key 'refinement') for a box that does not fit: it must lie
// inside the coarser level's box with that level's kernel support to spare beyond its own shell
// (a face may reach across a symmetry plane, the box span a periodic axis), hold no open
// boundary's buffer, and the floating bodies deep inside the finest box (they live on the finest
// level alone); the backend must be the CPU's, the lattice centred. A box may follow a body
// (key 'follow', in a case without open boundaries) along the axes it has faces along; a box
// inside a following one must follow the same body along the same axes.
BuiltLevels build_levels(const CaseConfig& c);

// A floating body lives on the finest level, at least the coarser level's kernel support plus its
// dp inside the box (least), so that the coarser fluid and the passive particles it sees never
// reach it: the body particle nearest the faces (or beyond them) where one is nearer than that.
struct BodyClearance {
  static constexpr std::size_t none = std::size_t(-1);
  std::size_t index = none; // in the store; none: every body particle is deep enough
  double depth = 0, least = 0; // its depth in the box (negative: outside); the depth needed
};
BodyClearance body_too_close(const ParticleStore& s, const sph::LevelRegion& box, const PhysicsParams& coarser);

// The case at level k (dp / ratios^k, the coarsest level's reference depth and speed).
CaseConfig level_case(const CaseConfig& c, int k, double reference_depth);

} // namespace froude
