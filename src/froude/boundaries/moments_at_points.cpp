#include "froude/boundaries/moments_at_points.hpp"

#include <algorithm>

#include "froude/backends/cpu/ghost_moments.hpp"

namespace froude {

std::size_t MomentsAtPoints::sum(cpu::Isa isa, const PhysicsParams& prm, ParticleStore& s, const CellGrid& grid,
                                 const CellRanges& fluid_cells, const double* x, const double* y, const double* z,
                                 std::size_t n, const std::uint8_t* skip) {
  most_points_ = std::max(most_points_, n);
  const std::size_t kept = sorter_.sort(grid, x, y, z, n, skip, cells_);
  const auto perm = sorter_.permutation();
  for (auto* v : {&sorted_x_, &sorted_y_, &sorted_z_}) v->resize(kept);
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < kept; ++k) {
    sorted_x_[k] = x[perm[k]]; sorted_y_[k] = y[perm[k]]; sorted_z_[k] = z[perm[k]];
  }
  moments_.resize(kept);
  const cpu::GhostInput in{s.view(),          s.boundary_count(), &fluid_cells, &grid, sorted_x_.data(),
                           sorted_y_.data(),  sorted_z_.data(),   &cells_};
  cpu::compute_ghost_moments(isa, prm, in, moments_.data());
  return kept;
}

double MomentsAtPoints::bytes() const {
  auto b = [](const auto& v) { return double(v.capacity() * sizeof(v[0])); };
  // the sorter's cell keys and permutation: 4 bytes each per point
  return b(sorted_x_) + b(sorted_y_) + b(sorted_z_) + b(moments_) + b(cells_.begin) + 8.0 * double(most_points_);
}

} // namespace froude
