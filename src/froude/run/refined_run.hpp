#pragma once
// `froude run` of a case with refinement boxes (key `refinement`, levels/refined_simulation.hpp):
// the levels stepped together (each on its own dt), a snapshot of every level at each output time
// (snapshots/particles_NNNNN_levelK.vtp with a `level` field, all in snapshots/particles.pvd as the
// parts of one multiblock data set, so that ParaView shows them together), the gauges (each read
// where the finest level holds it, levels/refined_gauges.hpp), the floating bodies' series (on the
// finest level), checkpoints on the case's schedule (run/refined_checkpoint.hpp; --resume goes on
// bit for bit), run.log and summary.json with each level's particles, steps, particle-steps and
// interface counts. Under mpirun every level is cut into slabs (levels/partitioned_levels.hpp):
// each level's snapshot a .pvtp of the ranks' pieces, the checkpoint one file as on one rank (it
// resumes on any rank count), the results those of one rank to the bit.
#include "froude/run/run_loop.hpp"

namespace froude {

// run_case's path for a refined case. Throws InputError, before writing anything, for what a
// refined run does not do yet: a continued flow (and build_levels' own refusals, and what a
// partitioned run cannot take on several ranks).
RunReport run_refined_case(const CaseConfig& c, const RunOptions& o);

} // namespace froude
