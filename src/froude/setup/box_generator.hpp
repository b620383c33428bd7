#pragma once
// Particle generation from the case's boxes on one lattice (origin + (i + s) dp, s = 1/2 for the
// centred lattice and 0 for the nodes lattice). Walls put their layers outside the box faces,
// obstacles inside; fluid is removed inside obstacles and void boxes and where a wall particle
// sits on the same lattice site.
#include <vector>

#include "froude/particles/particle_store.hpp"
#include "froude/setup/case_config.hpp"

namespace froude {

struct GeneratedParticles {
  std::vector<ParticleRecord> walls;
  std::vector<ParticleRecord> fluid;   // fluid, then the open boundaries' buffer particles
  std::vector<double> zone_levels;     // per open boundary: the level its buffer was filled to
};

// Open boundaries (their layers resolved) carve their buffer out of the fluid boxes and fill it,
// across the domain and up to the zone's level (for an extrapolated level: the fluid's top).
// Throws InputError, before allocating, for a geometry too large for the lattice indices, the
// 32-bit particle ids or this machine's memory.
GeneratedParticles generate_box_particles(const CaseConfig& c);

} // namespace froude
