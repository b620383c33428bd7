#include "froude/geometry/body_frame.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

namespace froude {
namespace {

// A principal axis has no sign of its own: it points the way the body reaches further from its
// centroid; where the body reaches as far both ways (a symmetric body), the way of the case axis
// it lies nearest to. Either way the sign moves with the body (the second for turns under 45 deg).
bool flip_axis(const TriangleMesh& mesh, const double* origin, const double* axis) {
  double lo = 0, hi = 0;
  for (const auto& v : mesh.vertices) {
    const double t = (v[0] - origin[0]) * axis[0] + (v[1] - origin[1]) * axis[1] + (v[2] - origin[2]) * axis[2];
    lo = std::min(lo, t);
    hi = std::max(hi, t);
  }
  if (std::fabs(hi + lo) > 1e-9 * (hi - lo)) return hi + lo < 0;
  int a = 0;
  for (int b = 1; b < 3; ++b)
    if (std::fabs(axis[b]) > std::fabs(axis[a])) a = b;
  return axis[a] < 0;
}

} // namespace

BodyFrame body_frame(const TriangleMesh& mesh, int dim) {
  const MeshProperties p = mesh_properties(mesh);
  BodyFrame f;
  for (int a = 0; a < 3; ++a) f.origin[a] = p.centroid[a];
  const auto& S = p.second_moment;
  constexpr double kDistinct = 1e-6; // relative gap between principal moments
  if (dim == 2) {
    f.origin[1] = 0;
    // The 2 x 2 moment in (x, z): its principal direction at angle phi from x.
    const double phi = 0.5 * std::atan2(2 * S[0][2], S[0][0] - S[2][2]);
    const double gap = std::hypot(S[0][0] - S[2][2], 2 * S[0][2]), size = std::fabs(S[0][0]) + std::fabs(S[2][2]);
    if (gap <= kDistinct * size) return f;
    double c = std::cos(phi), sn = std::sin(phi);
    const double x_axis[3] = {c, 0, sn};
    if (flip_axis(mesh, f.origin, x_axis)) { c = -c; sn = -sn; }
    const double ax[3][3] = {{c, 0, sn}, {0, 1, 0}, {-sn, 0, c}}; // right-handed: x cross y = z
    for (int k = 0; k < 3; ++k)
      for (int a = 0; a < 3; ++a) f.axis[k][a] = ax[k][a];
    return f;
  }
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = S[i][j];
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> e(m);
  const Eigen::Vector3d l = e.eigenvalues();
  if (l(1) - l(0) <= kDistinct * l(2) || l(2) - l(1) <= kDistinct * l(2)) return f;
  Eigen::Matrix3d v = e.eigenvectors();
  for (int k = 0; k < 2; ++k)
    if (flip_axis(mesh, f.origin, v.col(k).data())) v.col(k) = -v.col(k);
  if (v.determinant() < 0) v.col(2) = -v.col(2);
  for (int k = 0; k < 3; ++k)
    for (int a = 0; a < 3; ++a) f.axis[k][a] = v(a, k);
  return f;
}

} // namespace froude
