#pragma once
// Mirror planes (key `symmetry`) checked against the rest of the case: each plane midway between
// two lattice planes (so the reflected lattice is the lattice), the domain at least one neighbour
// cell across, and every floating body the plane cuts held so that its motion keeps the symmetry
// (CoG on the plane, no sway, roll or yaw; joints, springs and imposed motions likewise). The
// bodies it cuts are marked (FloatingBodySpec::mirror_axes) and keep the surface samples on their
// domain side. Throws InputError with one line naming the key.
#include "froude/setup/case_config.hpp"
#include "froude/solver/floating_bodies.hpp"

namespace froude {

void check_symmetry_planes(const CaseConfig& c, const PhysicsParams& p, const Domain& d);
void cut_bodies_at_mirrors(const CaseConfig& c, const Domain& d, BodySystemSpec& s);

} // namespace froude
