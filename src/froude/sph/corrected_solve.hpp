#pragma once
// The solve of the first-order corrected interpolation (Liu and Liu 2006; the moments in
// kernel_moments.hpp): Gaussian elimination with partial pivoting for a small system with several
// right-hand sides, and a density's corrected value from kernel moments summed elsewhere (mDBC's
// ghost nodes, on either backend). FROUDE_HD: the device engine solves its ghosts with these lines.
#include <cmath>

#include "froude/sph/host_device.hpp"
#include "froude/sph/kernel_moments.hpp"

namespace froude::sph {

// Solves the n x n system a x = b (n <= N) for Q right-hand sides at once (b[q], overwritten by
// the solutions); returns the determinant (0 if singular).
template <int N, int Q>
FROUDE_HD double solve_small(double a[N][N], double b[Q][N], int n) {
  double det = 1;
  for (int c = 0; c < n; ++c) {
    int piv = c;
    for (int r = c + 1; r < n; ++r)
      if (std::fabs(a[r][c]) > std::fabs(a[piv][c])) piv = r;
    if (a[piv][c] == 0) return 0;
    if (piv != c) {
      for (int k = 0; k < n; ++k) { const double t = a[c][k]; a[c][k] = a[piv][k]; a[piv][k] = t; }
      for (int q = 0; q < Q; ++q) { const double t = b[q][c]; b[q][c] = b[q][piv]; b[q][piv] = t; }
      det = -det;
    }
    det *= a[c][c];
    for (int r = c + 1; r < n; ++r) {
      const double m = a[r][c] / a[c][c];
      for (int k = c; k < n; ++k) a[r][k] -= m * a[c][k];
      for (int q = 0; q < Q; ++q) b[q][r] -= m * b[q][c];
    }
  }
  for (int q = 0; q < Q; ++q)
    for (int r = n - 1; r >= 0; --r) {
      double v = b[q][r];
      for (int k = r + 1; k < n; ++k) v -= a[r][k] * b[q][k];
      b[q][r] = v / a[r][r];
    }
  return det;
}

// One field's first-order corrected value (the density's, as its departure from rho0) from
// kernel moments: Shepard's value where |det| < det_threshold or with too few neighbours.
struct CorrectedValue {
  double value = 0;
  double gradient[3] = {0, 0, 0}; // world axes; zero when not first order
  bool first_order = false;
};
FROUDE_HD CorrectedValue corrected_density(const KernelMoments& m, int dim, double det_threshold) {
  const int axes[3] = {0, dim == 3 ? 1 : 2, 2};
  const int n = dim + 1;
  double a[4][4] = {}, b[1][4] = {};
  a[0][0] = m.w;
  b[0][0] = m.rho_w;
  for (int p = 0; p < dim; ++p) {
    a[0][1 + p] = m.wr[axes[p]];
    a[1 + p][0] = m.fr[axes[p]];
    b[0][1 + p] = m.rho_fr[axes[p]];
    for (int q = 0; q < dim; ++q) a[1 + p][1 + q] = m.frr[frr_index(axes[p], axes[q])];
  }
  CorrectedValue out;
  if (!(m.w > 0)) return out;
  const double det = int(m.count) > dim ? solve_small<4, 1>(a, b, n) : 0.0;
  out.first_order = std::fabs(det) >= det_threshold;
  out.value = out.first_order ? b[0][0] : double(m.rho_w) / double(m.w);
  if (out.first_order)
    for (int p = 0; p < dim; ++p) out.gradient[axes[p]] = b[0][1 + p];
  return out;
}

} // namespace froude::sph
