#pragma once
// Turns a validated case into what a simulation starts from: particles with their initial
// density, the derived physical constants and the domain.
#include "froude/particles/particle_store.hpp"
#include "froude/setup/case_config.hpp"
#include "froude/setup/particle_generator.hpp"
#include "froude/sph/physics_params.hpp"
#include "froude/solver/simulation.hpp"

namespace froude {

// Geometric facts of the initial fluid that gauges and diagnostics use as references.
struct FluidExtent {
  double x_min = 0, x_max = 0, z_floor = 0, z_surface = 0;
  double height() const { return z_surface - z_floor; }
};

struct BuiltCase {
  PhysicsParams physics;
  ParticleStore particles;
  Domain domain;
  FluidExtent fluid;
  double reference_depth = 0; // H used for c0
  std::vector<OpenBoundarySpec> open_boundaries; // resolved: layers set, initial levels known
  std::vector<MeshSetReport> mesh_reports;       // per mesh obstacle: particles, volume error
  BodySystemSpec bodies;                         // floating bodies and joints (empty: none)
};

BuiltCase build_case(const CaseConfig& c);

// The constants a step needs, from the case's physics; depth is the H of c0 = coefsound
// max(sqrt(g H), reference_speed, the imposed speeds). build_case calls it with the fluid's depth.
PhysicsParams derive_physics(const CaseConfig& c, double depth);

} // namespace froude
