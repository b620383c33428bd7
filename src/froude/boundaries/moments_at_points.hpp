#pragma once
// The fluid's kernel moments at a set of points that are not particles (mDBC's ghost nodes, or the
// dry boundary particles' own positions): the points sorted by cell and summed the way the pair
// pass sums, with the buffers reused from step to step.
#include <cstdint>
#include <span>
#include <vector>

#include "froude/backends/cpu/interactions.hpp"
#include "froude/neighbours/cell_grid.hpp"
#include "froude/particles/particle_store.hpp"
#include "froude/sph/kernel_moments.hpp"
#include "froude/sph/physics_params.hpp"

namespace froude {

class MomentsAtPoints {
public:
  // Sums the fluid's moments at the n points (x, y, z), inside the domain, but those flagged in
  // `skip` (may be null). Returns how many were summed: moments()[k] belongs to point
  // permutation()[k] for k below that.
  std::size_t sum(cpu::Isa isa, const PhysicsParams& prm, ParticleStore& s, const CellGrid& grid,
                  const CellRanges& fluid_cells, const double* x, const double* y, const double* z, std::size_t n,
                  const std::uint8_t* skip);
  std::span<const sph::KernelMoments> moments() const { return moments_; }
  std::span<const std::uint32_t> permutation() const { return sorter_.permutation(); }
  double bytes() const;

private:
  CellSorter sorter_;
  CellRanges cells_;
  std::vector<double> sorted_x_, sorted_y_, sorted_z_;
  std::vector<sph::KernelMoments> moments_;
  std::size_t most_points_ = 0; // the sorter's keys and permutation are sized by the points
};

} // namespace froude
