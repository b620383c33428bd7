#pragma once
// The levels of a case with refinement boxes (key `refinement`): each level built as a case of
// its own at dp / ratio^k, keeping the particles its region holds (levels/refined_simulation.hpp
// couples them). The coarsest level is the case as written; every level takes its c0 and its
// reference depth, so that all share one equation of state.
#include <vector>

#include "froude/setup/case_builder.hpp"
#include "froude/sph/level_region.hpp"

namespace froude {

struct BuiltLevels {
  std::vector<BuiltCase> levels;             // coarsest first
  std::vector<sph::LevelRegion> regions;     // regions[k]: level k + 1's box and shell
  std::vector<int> ratios;                   // ratios[k]: level k's dp over level k + 1's
  std::vector<double> det_thresholds;        // per region: the corrected interpolation's
};

// Throws InputError (the case file and key 'refinement') for a box that does not fit: it must lie
// inside the coarser level's box with that level's kernel support to spare beyond its own shell,
// hold no open boundary's buffer; no floating body may be in the case and the backend must be the
// CPU's (neither is supported yet), the lattice centred.
BuiltLevels build_levels(const CaseConfig& c);

// The case at level k (dp / ratios^k, the coarsest level's reference depth and speed).
CaseConfig level_case(const CaseConfig& c, int k, double reference_depth);

} // namespace froude
