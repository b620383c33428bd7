#pragma once
// A body's own frame: the centroid of its volume and its principal axes (2-D: in the x-z plane,
// y kept), right-handed. Both move with the body, so what is laid out in this frame (the
// conforming layers' proposal lattice) stands the same way relative to the body wherever it is
// placed and however it is turned. Where two principal moments agree (a cube, a sphere) the axes
// are not defined by the body: the case's axes are taken.
#include "froude/geometry/stl_mesh.hpp"

namespace froude {

struct BodyFrame {
  double origin[3] = {0, 0, 0};
  double axis[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}; // axis[k]: body axis k in case coordinates
  void to_body(const double* p, double* out) const {
    for (int k = 0; k < 3; ++k)
      out[k] = axis[k][0] * (p[0] - origin[0]) + axis[k][1] * (p[1] - origin[1]) + axis[k][2] * (p[2] - origin[2]);
  }
  void to_case(const double* q, double* out, bool direction = false) const {
    for (int a = 0; a < 3; ++a)
      out[a] = (direction ? 0.0 : origin[a]) + q[0] * axis[0][a] + q[1] * axis[1][a] + q[2] * axis[2][a];
  }
};

BodyFrame body_frame(const TriangleMesh& mesh, int dim);

} // namespace froude
