#pragma once
// Uniform cell grid over the domain with cell side >= kernel support, and the counting sort that
// orders a particle range by cell so each cell's particles are contiguous. Cells are numbered
// ix + nx (iy + ny iz), so the three cells of a row ix-1..ix+1 form one contiguous range.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace froude {

struct CellGrid {
  int dim = 3;
  double origin[3] = {0, 0, 0};
  double cell_size = 1;
  double inv_cell = 1;
  int n[3] = {1, 1, 1};

  static CellGrid make(int dim, const double lo[3], const double hi[3], double cell_size);
  std::size_t cell_count() const { return std::size_t(n[0]) * n[1] * n[2]; }
  int coord(int axis, double v) const {
    int c = int((v - origin[axis]) * inv_cell);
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
