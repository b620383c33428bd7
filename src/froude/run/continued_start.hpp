#pragma once
// The start of a run that continues another run's flow (case key `continue_from`): the newest
// checkpoint of that run that reads back, merged with this case's bodies (run/continued_flow.hpp),
// on one rank or on every rank of a partitioned run together.
#include <string>
#include <vector>

#include "froude/parallel/comm.hpp"
#include "froude/run/continued_flow.hpp"

namespace froude {

struct ContinuedStart {
  ContinuedFlow flow;
  bool share = false; // flow.particles is this rank's share (a partitioned checkpoint's parts)
  std::string note;   // for run.log: what was carried over and removed
};

// Collective when comm has several ranks. Throws InputError (on every rank) when continue_from
// has no checkpoint that reads back, when end_time is not after it, or when its fixed walls are
// not this case's (another tank or dp). `built`: this case's particles.
ContinuedStart start_continued_flow(const CaseConfig& c, const ParticleStore& built, parallel::Comm& comm,
                                    std::vector<std::string>& warnings);

} // namespace froude
