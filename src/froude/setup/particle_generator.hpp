#pragma once
// Particle generation from the case's boxes and meshes on one lattice (origin + (i + s) dp,
// s = 1/2 for the centred lattice and 0 for the nodes lattice). Walls put their layers outside the
// box faces, obstacles inside (a mesh obstacle: layers inside its surface, or the whole solid);
// fluid is removed inside obstacles and voids, closer than dp/2 to a mesh obstacle, and where a
// wall particle sits on the same lattice site.
#include <string>
#include <vector>

#include "froude/geometry/conforming_layers.hpp"
#include "froude/particles/particle_store.hpp"
#include "froude/setup/case_config.hpp"

namespace froude {

// What a mesh obstacle became: its particles and how well the lattice holds its volume.
struct MeshSetReport {
  std::size_t item = 0; // index in the case's geometry
  std::string file;
  MeshFill fill = MeshFill::surface;
  int layers = 0;
  bool body = false; // a floating body's particles: one dp or more inside its surface (DBC)
  bool mdbc = false; // ... or from the first lattice site inside it (mDBC)
  bool conforming = false; // ... or in layers along its surface
  ConformingStats conforming_stats;
  MeshFillReport report;
};

struct GeneratedParticles {
  std::vector<ParticleRecord> walls;
  std::vector<ParticleRecord> fluid;   // fluid, then the open boundaries' buffer particles
  std::vector<double> zone_levels;     // per open boundary: the level its buffer was filled to
  std::vector<MeshSetReport> mesh_reports;
};

// Open boundaries (their layers resolved) carve their buffer out of the fluid boxes and fill it,
// across the domain and up to the zone's level (for an extrapolated level: the fluid's top).
// Throws InputError, before allocating, for a geometry too large for the lattice indices, the
// 32-bit particle ids or this machine's memory.
GeneratedParticles generate_particles(const CaseConfig& c);

// One line: the set's particles and its volume error.
std::string describe(const MeshSetReport& m);

} // namespace froude
