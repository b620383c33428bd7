#pragma once
// What one sub-domain of a partitioned run (one MPI rank) needs from the others while it steps; a
// Simulation without a link is the whole domain. Ghosts (ParticleStore::ghost) are copies of
// particles another sub-domain owns that lie within reach of this one: neighbours here, never
// integrated here (the owner's values overwrite them before every force pass).
#include <array>
#include <cstdint>
#include <vector>

#include "froude/particles/particle_store.hpp"

namespace froude {

// Per-particle arrays a simulation keeps beside its store in particle order (integrator state):
// a particle handed to another sub-domain takes its values along. Only arrays as long as the
// store are carried.
struct CarriedState {
  std::vector<std::vector<double>*> doubles;
  std::vector<std::vector<float>*> floats;
};

// Per boundary particle, in wall order: the x, y, z components of a velocity (mDBC's pair-term one).
using WallVelocities = std::array<float*, 3>;

class SubdomainLink {
public:
  virtual ~SubdomainLink() = default;
  // The largest value over all sub-domains: every one gets the same number, so all take the same
  // decisions (the time step, the skin test, stopping on an instability).
  virtual double max_over_all(double v) = 0;
  // Ghosts take their owners' current position, velocity, density and kind, wall ghosts their
  // density (between the two force passes of a Symplectic step, and after a refinement level's
  // coupling edited the owners).
  virtual void refresh_ghosts(ParticleStore& s) = 0;
  // Before a re-sort: flags (per fluid particle, from the first) every ghost and every owned
  // particle that now lies in another sub-domain with `handed_off`, so the sort drops them, and
  // appends the particles this sub-domain now owns and its new ghosts, with their carried values
  // (zeros for ghosts); refreshes the wall ghosts.
  virtual void exchange(ParticleStore& s, std::vector<std::uint8_t>& flags, std::uint8_t handed_off,
                        const CarriedState& carried) = 0;
  // mDBC, once the owners have set their walls from the ghost nodes: wall ghosts take their
  // owners' density and pair-term velocity `v`.
  virtual void refresh_walls(ParticleStore& s, const WallVelocities& v) = 0;
  // After the re-sort: the link learns where the particles it exchanges now lie.
  virtual void sorted(const ParticleStore& s) = 0;
  // Per cell column along x: 1 where the cells hold only ghosts (the pair pass skips them as
  // targets).
  virtual const std::vector<std::uint8_t>& ghost_columns() const = 0;
  // Every sub-domain's numbers, in sub-domain order, on every sub-domain.
  virtual std::vector<std::vector<double>> all_gather(const std::vector<double>& mine) = 0;
};

} // namespace froude
