#pragma once
// Uniform cell grid over the domain with cell sides >= kernel support, and the counting sort that
// orders a particle range by cell so each cell's particles are contiguous. Cells are numbered
// ix + nx (iy + ny iz), so the three cells of a row ix-1..ix+1 form one contiguous range.
// Along a periodic axis the cells tile the period exactly (at least three of them) and the
// neighbour rows wrap around the seam, with the shift that brings the far side's particles next
// to the cell: no ghost copies.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace froude {

struct CellGrid {
  int dim = 3;
  double origin[3] = {0, 0, 0};
  double cell[3] = {1, 1, 1};      // cell side per axis (>= the requested minimum)
  double inv_cell[3] = {1, 1, 1};
  int n[3] = {1, 1, 1};
  bool periodic[3] = {false, false, false};
  double period[3] = {0, 0, 0};    // hi - lo along periodic axes

  // Throws std::invalid_argument if a periodic axis is shorter than three minimum cells.
  static CellGrid make(int dim, const double lo[3], const double hi[3], double min_cell,
                       const bool periodic[3] = nullptr);
  std::size_t cell_count() const { return std::size_t(n[0]) * n[1] * n[2]; }
  int coord(int axis, double v) const {
    int c = int((v - origin[axis]) * inv_cell[axis]);
    return c < 0 ? 0 : (c >= n[axis] ? n[axis] - 1 : c);
  }
  std::uint32_t index(int ix, int iy, int iz) const {
    return std::uint32_t(ix + n[0] * (iy + n[1] * iz));
  }
  std::uint32_t cell_of(double x, double y, double z) const {
    return index(coord(0, x), dim == 3 ? coord(1, y) : 0, coord(2, z));
  }
};

// begin[c] .. begin[c + 1] is the slice of the sorted range that lies in cell c.
struct CellRanges {
  std::vector<std::uint32_t> begin;
};

namespace detail {
// Maps a neighbour cell index along one axis into the grid: false if it falls outside a
// non-periodic axis; for a periodic one, wraps it and sets the coordinate shift.
inline bool wrap_cell(const CellGrid& g, int axis, int& c, double& shift) {
  shift = 0;
  if (c >= 0 && c < g.n[axis]) return true;
  if (!g.periodic[axis]) return false;
  shift = c < 0 ? -g.period[axis] : g.period[axis];
  c = c < 0 ? c + g.n[axis] : c - g.n[axis];
  return true;
}
} // namespace detail

// Calls visit(first, last, shift) for the contiguous index ranges (base + begin[...]) of the
// cells around cell (ix, iy, iz): one range per cell row ix-1..ix+1, split in two where a
// periodic x wraps. shift[3] is added to those particles' coordinates (0 unless across a seam).
template <class Visit>
inline void for_each_neighbour_row(const CellGrid& g, int ix, int iy, int iz, const std::uint32_t* begin,
                                   std::size_t base, Visit&& visit) {
  const int nx = g.n[0];
  const int yr = g.dim == 3 ? 1 : 0;
  for (int dz = -1; dz <= 1; ++dz) {
    int z = iz + dz;
    double sz;
    if (!detail::wrap_cell(g, 2, z, sz)) continue;
    for (int dy = -yr; dy <= yr; ++dy) {
      int y = iy + dy;
      double sy;
      if (!detail::wrap_cell(g, 1, y, sy)) continue;
      const std::size_t row = std::size_t(nx) * std::size_t(y + g.n[1] * z);
      auto cells = [&](int x0, int x1, double sx) { // cells x0..x1 of this row, one range
        const std::size_t first = base + begin[row + std::size_t(x0)], last = base + begin[row + std::size_t(x1) + 1];
        const double shift[3] = {sx, sy, sz};
        if (first < last) visit(first, last, shift);
      };
      if (!g.periodic[0] || (ix > 0 && ix < nx - 1)) {
        cells(std::max(ix - 1, 0), std::min(ix + 1, nx - 1), 0.0);
      } else if (ix == 0) {
        cells(nx - 1, nx - 1, -g.period[0]);
        cells(0, 1, 0.0);
      } else {
        cells(nx - 2, nx - 1, 0.0);
        cells(0, 0, g.period[0]);
      }
    }
  }
}

// Counting sort of one particle range by cell. Reuses its buffers from step to step.
class CellSorter {
public:
  // Computes the cell of each of the n particles, the permutation that sorts them (stable, so the
  // result does not depend on the thread count) and the cell ranges. Particles flagged in
  // `excluded` (may be null) go after all cells, so truncating the range drops them.
  // Returns the number of particles kept.
  std::size_t sort(const CellGrid& grid, const double* x, const double* y, const double* z,
                   std::size_t n, const std::uint8_t* excluded, CellRanges& ranges);

  std::span<const std::uint32_t> permutation() const { return perm_; }

private:
  std::vector<std::uint32_t> cell_;
  std::vector<std::uint32_t> perm_;
  std::vector<std::uint32_t> next_;
};

} // namespace froude
