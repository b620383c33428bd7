#include "froude/neighbours/cell_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace froude {

CellGrid CellGrid::make(int dim, const double lo[3], const double hi[3], double min_cell, const bool periodic[3],
                        const bool mirror_lo[3], const bool mirror_hi[3]) {
  CellGrid g;
  g.dim = dim;
  for (int a = 0; a < 3; ++a) {
    g.origin[a] = lo[a];
    g.plane_lo[a] = lo[a];
    g.plane_hi[a] = hi[a];
    const bool used = a != 1 || dim == 3;
    const double len = hi[a] - lo[a];
    g.periodic[a] = used && periodic && periodic[a];
    g.mirror_lo[a] = used && mirror_lo && mirror_lo[a];
    g.mirror_hi[a] = used && mirror_hi && mirror_hi[a];
    if (g.periodic[a] && g.mirrored(a)) throw std::invalid_argument("an axis cannot be both periodic and mirrored");
    if (g.mirrored(a)) {
      // Whole cells, so both faces fall on cell faces: only the boundary row has images.
      g.n[a] = int(std::floor(len / min_cell * (1 + 1e-12)));
      if (g.n[a] < 1) throw std::invalid_argument("mirrored axis shorter than one cell");
      g.cell[a] = len / g.n[a];
    } else if (g.periodic[a]) {
      // Whole cells over the period, so the seam falls on a cell face.
      g.n[a] = int(std::floor(len / min_cell * (1 + 1e-12)));
      if (g.n[a] < 3) throw std::invalid_argument("periodic axis shorter than three cells");
      g.cell[a] = len / g.n[a];
      g.period[a] = len;
    } else {
      g.n[a] = used ? std::max(1, int(std::ceil(len / min_cell))) : 1;
      g.cell[a] = min_cell;
    }
    g.inv_cell[a] = 1.0 / g.cell[a];
  }
  return g;
}

// Insertion sort of each cell's slice of the permutation by id: the slices are short and, from one
// step to the next, nearly in order already (only the particles that changed cell move), so this
// costs about one pass.
void CellSorter::order_cells_by_id(const CellRanges& ranges, std::size_t ncell, const std::uint32_t* ids) {
  std::uint32_t* perm = perm_.data();
#pragma omp parallel for schedule(static, 256)
  for (std::size_t c = 0; c < ncell; ++c) {
    const std::uint32_t b = ranges.begin[c], e = ranges.begin[c + 1];
    for (std::uint32_t k = b + 1; k < e; ++k) {
      const std::uint32_t v = perm[k], key = ids[v];
      std::uint32_t j = k;
      for (; j > b && ids[perm[j - 1]] > key; --j) perm[j] = perm[j - 1];
      perm[j] = v;
    }
  }
}

std::size_t CellSorter::sort(const CellGrid& grid, const double* x, const double* y, const double* z,
                             std::size_t n, const std::uint8_t* excluded, CellRanges& ranges,
                             const std::uint32_t* ids) {
  const std::size_t ncell = grid.cell_count();
  cell_.resize(n);
  perm_.resize(n);
  // One extra bucket (index ncell) collects the excluded particles after every real cell.
  ranges.begin.assign(ncell + 2, 0);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    cell_[i] = (excluded && excluded[i]) ? std::uint32_t(ncell) : grid.cell_of(x[i], y[i], z[i]);
  // Histogram, exclusive prefix sum, stable scatter: O(n + cells), deterministic.
  std::uint32_t* count = ranges.begin.data() + 1;
  for (std::size_t i = 0; i < n; ++i) ++count[cell_[i]];
  for (std::size_t c = 0; c <= ncell; ++c) ranges.begin[c + 1] += ranges.begin[c];
  next_.assign(ranges.begin.begin(), ranges.begin.end() - 1);
  for (std::size_t i = 0; i < n; ++i) perm_[next_[cell_[i]]++] = std::uint32_t(i);
  if (ids) order_cells_by_id(ranges, ncell, ids);
  return ranges.begin[ncell];
}

} // namespace froude
