#pragma once
// The one "particles within a radius of a point" query of the host code: point sampling and the
// open boundaries' levels, mDBC's scalar ghost interpolation, the body loads and footprint, the
// free-surface test and the tow's surface analysis all read their neighbours through it, so they
// agree on the radius test, on the distance vector's sign and on mirror and periodic images.
#include <cstddef>
#include <cstdint>

#include "froude/neighbours/cell_grid.hpp"

namespace froude {

// Calls visit(j, d, r2, image) for every particle j of a range sorted into the grid's cells (the
// slice of cell c is base + begin[c] .. base + begin[c + 1]; x, y, z are indexed like it) whose
// position, or its periodic or mirror image, lies strictly within `radius` of p: r2 < radius^2,
// with d = p - the image's position (d[1] = 0 in 2-D, where y does not count) and `image` how
// the particle appears (its velocity's signs). A particle on a mirror plane is its own image
// there, and that image is skipped, so that each particle of the whole problem is seen once. The
// particle at p itself, if p is one, is not skipped: a caller summing over the others skips
// j == i where !image.mirrored. The radius must not exceed the grid's cell side.
template <class Visit>
void for_each_near_point(const CellGrid& g, const std::uint32_t* begin, std::size_t base, const double* x,
                         const double* y, const double* z, const double p[3], double radius, Visit&& visit) {
  const double r2max = radius * radius;
  const int ix = g.coord(0, p[0]), iy = g.dim == 3 ? g.coord(1, p[1]) : 0, iz = g.coord(2, p[2]);
  for_each_neighbour_row(g, ix, iy, iz, begin, base, [&](std::size_t first, std::size_t last, const CellImage& im) {
    for (std::size_t j = first; j < last; ++j) {
      if (im.is_itself(x[j], y[j], z[j])) continue;
      const double d[3] = {p[0] - im.position(0, x[j]), g.dim == 3 ? p[1] - im.position(1, y[j]) : 0.0,
                           p[2] - im.position(2, z[j])};
      const double r2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
      if (r2 < r2max) visit(j, d, r2, im);
    }
  });
}

} // namespace froude
