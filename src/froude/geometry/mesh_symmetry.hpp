#pragma once
// Whether a mesh is its own mirror image across a plane normal to a coordinate axis: each vertex
// has a vertex at its reflection (within tol). A symmetric body's conforming layers are made for
// one half and mirrored (setup/particle_generator.cpp), so that a body cut by a symmetry plane
// and the whole body get the same particles.
#include "froude/geometry/stl_mesh.hpp"

namespace froude {

bool mirror_symmetric(const TriangleMesh& mesh, int axis, double at, double tol);

} // namespace froude
