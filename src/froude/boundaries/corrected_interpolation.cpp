#include "froude/boundaries/corrected_interpolation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include "froude/sph/corrected_solve.hpp"
#include "froude/sph/kernels.hpp"

namespace froude {
namespace {

constexpr int kF = sph::kSampleFields;
constexpr int kLanes = 8; // neighbours summed side by side (vector lanes), then lane by lane

bool contributes(std::uint8_t kind, bool level_particles) {
  // Not open-boundary buffers; refinement levels' particles where asked.
  return kind == std::uint8_t(ParticleKind::fluid) || (level_particles && is_level_particle(kind));
}

// The contributing particles around one cell as its points see them, in the order of the cell
// rows (neighbours/cell_grid.hpp): image positions, signed fields and volumes, in arrays that the
// distance test runs along. A particle on a mirror plane is its own image there and is seen once.
struct Candidates {
  std::vector<double> x, y, z, vol;
  std::vector<double> f[kF];
  void gather(const ParticleStore& s, const CellGrid& grid, const CellRanges& cells, double mass, int ix, int iy,
              int iz, bool level_particles) {
    for (auto* v : {&x, &y, &z, &vol, &f[0], &f[1], &f[2], &f[3]}) v->clear();
    for_each_neighbour_row(grid, ix, iy, iz, cells.begin.data(), s.boundary_count(),
                           [&](std::size_t first, std::size_t last, const CellImage& im) {
      for (std::size_t j = first; j < last; ++j) {
        if (im.is_itself(s.x[j], s.y[j], s.z[j]) || !contributes(s.kind[j], level_particles)) continue;
        x.push_back(im.position(0, s.x[j]));
        y.push_back(grid.dim == 3 ? im.position(1, s.y[j]) : 0.0);
        z.push_back(im.position(2, s.z[j]));
        vol.push_back(mass / double(s.rho[j]));
        f[0].push_back(im.sign[0] * s.vx[j]);
        f[1].push_back(im.sign[1] * s.vy[j]);
        f[2].push_back(im.sign[2] * s.vz[j]);
        f[3].push_back(s.rho[j]);
      }
    });
  }
};

// One point's neighbours (strictly within the support) and their terms, padded with zeros to
// whole lanes: r from the point to the neighbour along the dim axes in use, w = W V, g = |grad W| / r V.
struct Neighbours {
  std::vector<double> r2, r[3], w, g, f[kF];
  std::vector<std::uint32_t> hit;
  std::size_t count = 0;
  template <class Kernel>
  void find(const Kernel& kern, const Candidates& c, const double p[3], int dim, double r2max) {
    const std::size_t m = c.x.size();
    r2.resize(m);
    const double py = dim == 3 ? p[1] : 0.0;
    for (std::size_t j = 0; j < m; ++j) {
      const double dx = p[0] - c.x[j], dy = py - c.y[j], dz = p[2] - c.z[j];
      r2[j] = dx * dx + dy * dy + dz * dz;
    }
    const std::size_t most = m + kLanes;
    for (auto* v : {&r[0], &r[1], &r[2], &w, &g, &f[0], &f[1], &f[2], &f[3]}) v->resize(most);
    const double* axis[3] = {c.x.data(), dim == 3 ? c.y.data() : c.z.data(), c.z.data()};
    const double at[3] = {p[0], dim == 3 ? p[1] : p[2], p[2]};
    // The neighbours' indices without a branch (about one candidate in six is one: a branch
    // would mispredict every few).
    hit.resize(m);
    count = 0;
    for (std::size_t j = 0; j < m; ++j) {
      hit[count] = std::uint32_t(j);
      count += r2[j] < r2max ? 1 : 0;
    }
    for (std::size_t q = 0; q < count; ++q) {
      const std::size_t j = hit[q];
      const double dist = std::sqrt(r2[j]);
      for (int a = 0; a < dim; ++a) r[a][q] = axis[a][j] - at[a];
      w[q] = double(kern.w(float(dist))) * c.vol[j];
      g[q] = dist > 0 ? double(kern.grad_factor(float(dist))) * c.vol[j] : 0.0;
      for (int k = 0; k < kF; ++k) f[k][q] = c.f[k][j];
    }
    for (std::size_t q = count; q < (count + kLanes - 1) / kLanes * kLanes; ++q) { // zero terms
      for (int a = 0; a < 3; ++a) r[a][q] = 0;
      w[q] = g[q] = 0;
      for (int k = 0; k < kF; ++k) f[k][q] = 0;
    }
  }
};

// The moments of sph::CorrectedSums::add, lane by lane over the neighbours, then added up.
template <int Dim>
void sum_moments(const Neighbours& nb, double det_threshold, sph::CorrectedSample& out) {
  constexpr int n = Dim + 1;
  double a[n][n][kLanes] = {}, b[kF][n][kLanes] = {};
  const std::size_t blocks = (nb.count + kLanes - 1) / kLanes;
  for (std::size_t k = 0; k < blocks; ++k) {
    const std::size_t o = k * kLanes;
    for (int l = 0; l < kLanes; ++l) {
      const double w = nb.w[o + l], g = nb.g[o + l];
      double r[Dim];
      for (int p = 0; p < Dim; ++p) r[p] = nb.r[p][o + l];
      a[0][0][l] += w;
      for (int p = 0; p < Dim; ++p) {
        a[0][1 + p][l] += r[p] * w;
        a[1 + p][0][l] += g * r[p];
        for (int q = 0; q < Dim; ++q) a[1 + p][1 + q][l] += r[q] * g * r[p];
      }
      for (int q = 0; q < kF; ++q) {
        const double fq = nb.f[q][o + l];
        b[q][0][l] += fq * w;
        for (int p = 0; p < Dim; ++p) b[q][1 + p][l] += fq * g * r[p];
      }
    }
  }
  double am[4][4] = {}, bm[kF][4] = {};
  for (int l = 0; l < kLanes; ++l) {
    for (int p = 0; p < n; ++p)
      for (int q = 0; q < n; ++q) am[p][q] += a[p][q][l];
    for (int q = 0; q < kF; ++q)
      for (int p = 0; p < n; ++p) bm[q][p] += b[q][p][l];
  }
  sph::CorrectedSums sums(Dim);
  if (nb.count > 0) sums.add_moments(am, bm, int(nb.count));
  out = sums.solve(det_threshold);
}

template <class Kernel>
void interpolate_many(const Kernel& kern, const ParticleStore& s, const CellGrid& grid, const CellRanges& cells,
                      const PhysicsParams& prm, const std::vector<std::array<double, 3>>& points, double det_threshold,
                      bool level_particles, std::vector<sph::CorrectedSample>& out) {
  const std::size_t n = points.size();
  std::vector<std::pair<std::uint32_t, std::uint32_t>> by_cell(n); // (cell, point)
  for (std::size_t i = 0; i < n; ++i)
    by_cell[i] = {grid.cell_of(points[i][0], points[i][1], points[i][2]), std::uint32_t(i)};
  std::sort(by_cell.begin(), by_cell.end());
  std::vector<std::size_t> first; // where each cell's points start in by_cell
  for (std::size_t i = 0; i < n; ++i)
    if (i == 0 || by_cell[i].first != by_cell[i - 1].first) first.push_back(i);
  first.push_back(n);
  const double r2max = prm.support() * prm.support();
  const std::size_t groups = first.size() - 1;
#pragma omp parallel if (n > 64)
  {
    Candidates c;
    Neighbours nb;
#pragma omp for schedule(dynamic, 1)
    for (std::size_t gi = 0; gi < groups; ++gi) {
      const double* p0 = points[by_cell[first[gi]].second].data();
      const int ix = grid.coord(0, p0[0]), iy = grid.dim == 3 ? grid.coord(1, p0[1]) : 0, iz = grid.coord(2, p0[2]);
      c.gather(s, grid, cells, prm.mass_fluid, ix, iy, iz, level_particles);
      for (std::size_t q = first[gi]; q < first[gi + 1]; ++q) {
        const std::uint32_t i = by_cell[q].second;
        nb.find(kern, c, points[i].data(), prm.dim, r2max);
        if (prm.dim == 3) sum_moments<3>(nb, det_threshold, out[i]);
        else sum_moments<2>(nb, det_threshold, out[i]);
      }
    }
  }
}

} // namespace

sph::CorrectedSample corrected_interpolation(const ParticleStore& s, const CellGrid& grid, const CellRanges& fluid_cells,
                                             const PhysicsParams& prm, const double point[3], double det_threshold,
                                             bool level_particles) {
  return corrected_interpolation(s, grid, fluid_cells, prm, {{point[0], point[1], point[2]}}, det_threshold,
                                 level_particles)[0];
}

std::vector<sph::CorrectedSample> corrected_interpolation(const ParticleStore& s, const CellGrid& grid,
                                                          const CellRanges& fluid_cells, const PhysicsParams& prm,
                                                          const std::vector<std::array<double, 3>>& points,
                                                          double det_threshold, bool level_particles) {
  std::vector<sph::CorrectedSample> out(points.size());
  if (points.empty()) return out;
  sph::with_kernel(prm.kernel, prm.dim, prm.h, [&](const auto& kern) {
    interpolate_many(kern, s, grid, fluid_cells, prm, points, det_threshold, level_particles, out);
    return 0;
  });
  return out;
}

} // namespace froude
