#pragma once
// A run that starts from another run's flow (case key `continue_from`): the fluid, the open
// boundaries' buffers, the fixed walls' state and the clock of that run's newest checkpoint, with
// the floating bodies where this case puts them (an equilibrium search's next captive attitude,
// towtank/tow_equilibrium.hpp). The fluid the moved bodies now cover is removed: inside a body's
// surface, or nearer to one of its particles than the contact distance, the nearest any fluid
// particle came to the bodies' particles in the checkpoint (at least dp/2, at most dp). So a body
// that has not moved removes nothing, and a moved one leaves the fluid no nearer than it was:
// removing the fluid within dp/2 of the surface, the generator's rule for lattice sites, took
// half of the settled fluid lying against it and set a held box in still water ringing (its lift
// 123 N/m became 88 and then 195 in 0.05 s). The bodies start afresh (their particles from this
// case's build, numbered after the checkpoint's particles), so a held body is held from the first
// step of the continued run.
#include <array>
#include <cstddef>
#include <vector>

#include "froude/run/checkpoint.hpp"
#include "froude/setup/case_config.hpp"

namespace froude {

struct ContinuedFlow {
  ParticleStore particles;
  SimulationClock clock;
  std::size_t removed = 0;     // fluid particles the bodies now cover
  double contact = 0;          // the contact distance used (m)
  std::size_t fixed_walls = 0; // the checkpoint's fixed wall particles (this share of them) ...
  std::size_t foreign_walls = 0; // ... and those that are not this case's (another tank or dp)
  bool ids_exhausted = false;    // the bodies' new ids do not fit 32 bits
};

// `built`: this case's particles (every one, as build_case made them); `previous`: the
// checkpoint's particles (all of them, or one rank's share); with_bodies: add the bodies' particles
// (false on every rank but one when each holds a share). A fixed wall of the checkpoint that is
// not one of this case's (same id and position) is counted, not kept: the caller refuses the run.
ContinuedFlow continue_flow(const CaseConfig& c, const ParticleStore& built, const CheckpointData& previous,
                            bool with_bodies, double contact);

// The positions of a store's body particles.
std::vector<std::array<double, 3>> body_points(const ParticleStore& s);
// The contact distance: the nearest any fluid particle of `s` is to one of the body particles
// `bodies`, at most dp (dp without bodies). A partitioned run gathers every rank's body particles
// and takes the least over its ranks' fluid.
double contact_distance(const ParticleStore& s, const std::vector<std::array<double, 3>>& bodies, double dp);

// The fixed wall particles of a store (as build_case makes them: every particle not a body's).
std::size_t fixed_wall_count(const ParticleStore& s);

} // namespace froude
