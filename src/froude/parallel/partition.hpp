#pragma once
// Cutting a run's particles into the ranks' sub-domains, and moving them to a new cut.
#include <span>
#include <vector>

#include "froude/neighbours/cell_grid.hpp"
#include "froude/parallel/comm.hpp"
#include "froude/parallel/particle_records.hpp"
#include "froude/parallel/slabs.hpp"

namespace froude::parallel {

// The load of each cell column of the grid: its fluid particles plus `wall_weight` per wall
// particle (a wall particle sums over its fluid neighbours only: cheaper than a fluid one).
std::vector<double> column_loads(const ParticleStore& s, const CellGrid& grid, double wall_weight = 0.3);

// This rank's sub-domain of a whole store (every rank holds the whole store: a fresh case or a
// merged checkpoint): the particles of its slab, then ghosts of the edge columns of its
// neighbours, in the store's order. Verlet's history (if any) follows. Floating bodies' particles
// are on every rank (each places them from the body's motion; the owner of their column computes
// them, the others hold them as ghosts).
ParticleSet cut_store(const ParticleStore& whole, const VerletHistory& history, const Slabs& slabs,
                      const CellGrid& grid, int rank);

// Moves the owned particles of every rank (ghost marks ignored) to the sub-domains of new slabs:
// each particle goes to its new owner and, as a ghost, to the ranks whose halo it lies in.
ParticleSet distribute(Comm& comm, const ParticleStore& mine, const VerletHistory& history, const Slabs& slabs,
                       const CellGrid& grid);

// The particles this rank owns (no ghosts), and their Verlet history.
ParticleSet owned_part(const ParticleStore& s, const VerletHistory& history);

// Every rank's owned particles, on every rank, in id order (walls first): for checks and tests.
ParticleSet gather_all(Comm& comm, const ParticleStore& s, const VerletHistory& history);

} // namespace froude::parallel
