#pragma once
// The decomposition: the domain cut into slabs of whole cell columns along x (a towing tank is
// long in x, and slabs keep every halo a plane of cells on two faces; see docs/architecture.md
// "Partitioned runs" for why not recursive bisection). Rank r owns the columns
// [cut[r], cut[r+1]); its halo is the `halo` columns on each side of its slab (across the periodic
// seam when x is periodic). One column holds every neighbour of every particle it owns because a
// cell is at least the kernel support plus the skin; mDBC's ghost nodes, mirrored a few dp into
// the fluid, read further (halo_columns_for).
#include <span>
#include <utility>
#include <vector>

namespace froude::parallel {

struct Slabs {
  std::vector<int> cut; // size ranks + 1: cut[0] = 0, cut[ranks] = columns
  bool periodic = false;
  int halo = 1; // columns of halo on each side of a slab

  int ranks() const { return int(cut.size()) - 1; }
  int columns() const { return cut.back(); }
  int owner(int column) const;
  // The ranks (other than the owner) for which `column` is a halo column, without repeats.
  std::vector<int> ghost_ranks(int column) const;
  // Per column, ghost_ranks(column): the table the exchanges look up.
  std::vector<std::vector<int>> ghost_table() const;
};

// Contiguous slabs with loads as even as whole columns allow: each cut at the column where the
// running load passes k / ranks of the total (every slab at least one column). Throws
// std::invalid_argument when there are fewer columns than ranks.
// `keep_whole`: column ranges [first, last] no cut may split (an open boundary's zone and the
// fluid its buffer reads): a cut that would is moved to the nearer end.
Slabs balance_slabs(std::span<const double> column_load, int ranks, bool periodic,
                    const std::vector<std::pair<int, int>>& keep_whole = {});

// The halo a run needs: one column, or with mDBC enough for every fluid particle within a support
// of a boundary particle's ghost node, whose offset from its particle is at most `ghost_reach`
// (twice the largest distance to the boundary interface): ceil((reach + support) / cell side).
int halo_columns_for(bool mdbc, double ghost_reach, double support, double cell_side);

// Largest load over the mean (1 = perfect balance).
double imbalance(std::span<const double> rank_load);

} // namespace froude::parallel
