#pragma once
// Uniform cell grid over the domain with cell sides >= kernel support, and the counting sort that
// orders a particle range by cell so each cell's particles are contiguous. Cells are numbered
// ix + nx (iy + ny iz), so the three cells of a row ix-1..ix+1 form one contiguous range.
// Along a periodic axis the cells tile the period exactly (at least three of them) and the
// neighbour rows wrap around the seam, with the shift that brings the far side's particles next
// to the cell: no ghost copies. A mirror plane (a symmetry face of the domain) works the same way:
// the cells tile the axis exactly, and the row beyond the plane is the boundary row itself seen
// reflected (position 2 plane - x, the normal velocity reversed), so mirror images cost no memory.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "froude/sph/host_device.hpp"

namespace froude {

struct CellGrid {
  int dim = 3;
  double origin[3] = {0, 0, 0};
  double cell[3] = {1, 1, 1};      // cell side per axis (>= the requested minimum)
  double inv_cell[3] = {1, 1, 1};
  int n[3] = {1, 1, 1};
  bool periodic[3] = {false, false, false};
  double period[3] = {0, 0, 0};    // hi - lo along periodic axes
  bool mirror_lo[3] = {false, false, false}, mirror_hi[3] = {false, false, false}; // mirror planes at lo / hi
  double plane_lo[3] = {0, 0, 0}, plane_hi[3] = {0, 0, 0}; // the domain faces (lo, hi)

  // Throws std::invalid_argument if a periodic axis is shorter than three minimum cells, a
  // mirrored one shorter than one, or an axis is both periodic and mirrored.
  static CellGrid make(int dim, const double lo[3], const double hi[3], double min_cell,
                       const bool periodic[3] = nullptr, const bool mirror_lo[3] = nullptr,
                       const bool mirror_hi[3] = nullptr);
  bool mirrored(int axis) const { return mirror_lo[axis] || mirror_hi[axis]; }
  std::size_t cell_count() const { return std::size_t(n[0]) * n[1] * n[2]; }
  FROUDE_HD int coord(int axis, double v) const {
    int c = int((v - origin[axis]) * inv_cell[axis]);
    return c < 0 ? 0 : (c >= n[axis] ? n[axis] - 1 : c);
  }
  FROUDE_HD std::uint32_t index(int ix, int iy, int iz) const {
    return std::uint32_t(ix + n[0] * (iy + n[1] * iz));
  }
  FROUDE_HD std::uint32_t cell_of(double x, double y, double z) const {
    return index(coord(0, x), dim == 3 ? coord(1, y) : 0, coord(2, z));
  }
};

// A point (mDBC's ghost node) brought into the domain: beyond a periodic seam to its image inside,
// beyond a mirror plane to its reflection. Returns bit a set where it was reflected across the
// plane normal to axis a (the point's velocity there is reversed).
FROUDE_HD std::uint8_t point_into_domain(const CellGrid& g, double p[3]) {
  std::uint8_t flip = 0;
  for (int a = 0; a < 3; ++a) {
    if (g.dim == 2 && a == 1) continue;
    const double lo = g.plane_lo[a], hi = g.plane_hi[a];
    if (g.periodic[a]) {
      p[a] += p[a] < lo ? g.period[a] : (p[a] >= hi ? -g.period[a] : 0.0);
    } else if (g.mirror_lo[a] && p[a] < lo) {
      p[a] = 2 * lo - p[a];
      flip = std::uint8_t(flip | 1u << a);
    } else if (g.mirror_hi[a] && p[a] > hi) {
      p[a] = 2 * hi - p[a];
      flip = std::uint8_t(flip | 1u << a);
    }
  }
  return flip;
}

// begin[c] .. begin[c + 1] is the slice of the sorted range that lies in cell c.
struct CellRanges {
  std::vector<std::uint32_t> begin;
};

// How the particles of one neighbour range appear to the cell being visited: along each axis at
// sign x + shift, moving at sign v. The identity inside the grid; shift = +-period across a
// periodic seam; sign = -1, shift = 2 plane across a mirror plane.
struct CellImage {
  double shift[3] = {0, 0, 0};
  float sign[3] = {1.f, 1.f, 1.f};
  bool mirrored = false; // some sign is -1
  FROUDE_HD double position(int axis, double x) const { return double(sign[axis]) * x + shift[axis]; }
  // Whether this mirror image of a particle at (x, y, z) is a particle already seen: it lies on
  // every plane the image reflects it across (as a body particle on the centre plane of a body the
  // plane cuts does), so the reflection leaves it where it was, and the row with the same shifts
  // unreflected holds it (that row is visited too: a mirror row is the boundary row itself). Such a
  // particle is one particle of the whole problem, not two: its image must be skipped, also where
  // it is seen across a periodic seam at the same time.
  FROUDE_HD bool is_itself(double x, double y, double z) const {
    if (!mirrored) return false;
    const double p[3] = {x, y, z};
    for (int a = 0; a < 3; ++a)
      if (sign[a] < 0.f && !(std::fabs(double(sign[a]) * p[a] + shift[a] - p[a]) < kOnPlane)) return false;
    return true;
  }
  static constexpr double kOnPlane = 2e-9; // m: twice the distance to the plane
};

namespace detail {
// Maps a neighbour cell index along one axis into the grid: false if it falls outside a plain
// axis; across a periodic seam, wraps it and sets the shift; across a mirror plane, takes the
// boundary cell itself, reflected. Neighbours are one cell away, so c is in [-1, n].
FROUDE_HD bool wrap_cell(const CellGrid& g, int axis, int& c, double& shift, float& sign) {
  shift = 0;
  sign = 1.f;
  if (c >= 0 && c < g.n[axis]) return true;
  if (g.periodic[axis]) {
    shift = c < 0 ? -g.period[axis] : g.period[axis];
    c = c < 0 ? c + g.n[axis] : c - g.n[axis];
    return true;
  }
  if (c < 0 && g.mirror_lo[axis]) {
    c = 0;
    sign = -1.f;
    shift = 2 * g.plane_lo[axis];
    return true;
  }
  if (c >= g.n[axis] && g.mirror_hi[axis]) {
    c = g.n[axis] - 1;
    sign = -1.f;
    shift = 2 * g.plane_hi[axis];
    return true;
  }
  return false;
}
} // namespace detail

// Calls visit(first, last, image) for the contiguous index ranges (base + begin[...]) of the
// cells around cell (ix, iy, iz): one range per cell row ix-1..ix+1, split where a periodic x
// wraps or a mirror plane reflects. `image` says how those particles appear (CellImage).
template <class Visit>
FROUDE_HD void for_each_neighbour_row(const CellGrid& g, int ix, int iy, int iz, const std::uint32_t* begin,
                                   std::size_t base, Visit&& visit) {
  const int nx = g.n[0];
  const int yr = g.dim == 3 ? 1 : 0;
  // The x neighbours, mapped once: cell, shift and sign of ix-1, ix, ix+1 (those that exist).
  int xs[3];
  double shx[3];
  float sgx[3];
  int m = 0;
  for (int dx = -1; dx <= 1; ++dx) {
    int x = ix + dx;
    if (detail::wrap_cell(g, 0, x, shx[m], sgx[m])) xs[m++] = x;
  }
  for (int dz = -1; dz <= 1; ++dz) {
    int z = iz + dz;
    double sz;
    float gz;
    if (!detail::wrap_cell(g, 2, z, sz, gz)) continue;
    for (int dy = -yr; dy <= yr; ++dy) {
      int y = iy + dy;
      double sy;
      float gy;
      if (!detail::wrap_cell(g, 1, y, sy, gy)) continue;
      const std::size_t row = std::size_t(nx) * std::size_t(y + g.n[1] * z);
      // Consecutive unreflected cells with the same shift form one range.
      for (int i = 0; i < m;) {
        int j = i;
        while (j + 1 < m && sgx[i] > 0 && sgx[j + 1] > 0 && shx[j + 1] == shx[i] && xs[j + 1] == xs[j] + 1) ++j;
        const std::size_t first = base + begin[row + std::size_t(xs[i])];
        const std::size_t last = base + begin[row + std::size_t(xs[j]) + 1];
        if (first < last) {
          CellImage im;
          im.shift[0] = shx[i]; im.shift[1] = sy; im.shift[2] = sz;
          im.sign[0] = sgx[i]; im.sign[1] = gy; im.sign[2] = gz;
          im.mirrored = sgx[i] < 0 || gy < 0 || gz < 0;
          visit(first, last, im);
        }
        i = j + 1;
      }
    }
  }
}

// Calls visit(first, last, image, cell) for each cell around cell (ix, iy, iz) that holds
// particles (base + begin[...], one cell at a time, unlike the rows above), with the image its
// particles appear through and the cell's own coordinates: for loops that place each neighbour
// relative to its cell's corner (the device backend's positions are stored that way).
template <class Visit>
FROUDE_HD void for_each_neighbour_cell(const CellGrid& g, int ix, int iy, int iz, const std::uint32_t* begin,
                                       std::size_t base, Visit&& visit) {
  const int yr = g.dim == 3 ? 1 : 0;
  for (int dz = -1; dz <= 1; ++dz) {
    int z = iz + dz;
    CellImage im;
    if (!detail::wrap_cell(g, 2, z, im.shift[2], im.sign[2])) continue;
    for (int dy = -yr; dy <= yr; ++dy) {
      int y = iy + dy;
      if (!detail::wrap_cell(g, 1, y, im.shift[1], im.sign[1])) continue;
      for (int dx = -1; dx <= 1; ++dx) {
        int x = ix + dx;
        if (!detail::wrap_cell(g, 0, x, im.shift[0], im.sign[0])) continue;
        const std::uint32_t c = g.index(x, y, z);
        const std::size_t first = base + begin[c], last = base + begin[c + 1];
        if (first == last) continue;
        im.mirrored = im.sign[0] < 0 || im.sign[1] < 0 || im.sign[2] < 0;
        const int cell[3] = {x, y, z};
        visit(first, last, im, cell);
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
  // Returns the number of particles kept. With `ids`, the particles of each cell are in id order
  // rather than in their previous order: the order then depends only on where the particles are,
  // never on their history, so a sub-domain of a partitioned run holds each cell exactly as the
  // whole domain does (and its sums over neighbours come out bit for bit the same).
  std::size_t sort(const CellGrid& grid, const double* x, const double* y, const double* z,
                   std::size_t n, const std::uint8_t* excluded, CellRanges& ranges,
                   const std::uint32_t* ids = nullptr);

  std::span<const std::uint32_t> permutation() const { return perm_; }

private:
  void order_cells_by_id(const CellRanges& ranges, std::size_t ncell, const std::uint32_t* ids);
  std::vector<std::uint32_t> cell_;
  std::vector<std::uint32_t> perm_;
  std::vector<std::uint32_t> next_;
};

} // namespace froude
