#pragma once
// The run control's collective steps of a partitioned run: an output step that failed on one rank
// fails on all (so none waits on the others for ever), and a gauge sample made from every rank's
// part.
#include <string>

#include "froude/gauges/gauges.hpp"
#include "froude/io/output_error.hpp"
#include "froude/parallel/comm.hpp"
#include "froude/parallel/partitioned_simulation.hpp"
#include "froude/solver/body_loads.hpp"

namespace froude {

// Runs `write` on every rank; if it threw io::OutputError on any, throws one on every rank (the
// rank's own message where it failed; no_space if any rank ran out of space).
template <class F>
void agree_on_output(parallel::Comm& comm, F&& write) {
  std::string error;
  bool no_space = false;
  try {
    write();
  } catch (const io::OutputError& e) {
    error = e.what();
    no_space = e.no_space();
  }
  const double failed = comm.max(error.empty() ? 0.0 : (no_space ? 2.0 : 1.0));
  if (failed > 0) throw io::OutputError(error.empty() ? "output failed on another rank" : error, failed > 1.5);
}

// The message of the rank that found an instability (`found_here` on it), on every rank
// (collective); `mine` where none did.
std::string message_of_finder(parallel::Comm& comm, bool found_here, const std::string& mine);

// One sample of `g` over the whole domain (collective), as GaugeScope says; of one sub-domain's
// simulation cut by `slabs` (a refinement level's).
double sample_across_ranks(const Gauge& g, parallel::PartitionedSimulation& part);
double sample_across_ranks(const Gauge& g, parallel::Comm& comm, const Simulation& sim, const parallel::Slabs& slabs);
// The contributions of every rank to a gathered gauge (GaugeScope::gathered), joined (collective).
std::vector<double> contributions_across_ranks(const Gauge& g, parallel::Comm& comm, const Simulation& sim);
// A floating body's loads over the whole domain (collective): each rank's owned particles and the
// surface samples in its slab, summed (equal to one rank's to round-off: the order of the sum
// differs).
BodyLoads body_loads_across_ranks(parallel::PartitionedSimulation& part, std::size_t body);
BodyLoads body_loads_across_ranks(parallel::Comm& comm, const Simulation& sim, const parallel::Slabs& slabs,
                                  std::size_t body);

} // namespace froude
