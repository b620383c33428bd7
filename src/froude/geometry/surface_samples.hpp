#pragma once
// Points spread over a triangle mesh's surface at most `spacing` apart, each with the area it
// stands for and its triangle's unit normal (outward for an outward-oriented mesh): every
// triangle halved across its longest edge until no edge exceeds `spacing`, one sample at each
// piece's centroid. The wetted surface of a floating body and the hull's pressure map are sums over these.
#include <array>
#include <vector>

#include "froude/geometry/stl_mesh.hpp"

namespace froude {

struct MeshSample {
  std::array<double, 3> p{}; // position
  std::array<double, 3> n{}; // unit normal of its triangle
  double area = 0;
};

void add_triangle_samples(const double* a, const double* b, const double* c, double spacing, std::vector<MeshSample>& out);
std::vector<MeshSample> mesh_samples(const TriangleMesh& m, double spacing);

} // namespace froude
