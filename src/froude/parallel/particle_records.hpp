#pragma once
// Particles as records in the messages between ranks. Two shapes: a fluid particle in the
// middle of a run (store fields plus the integrator state it carries), and any particle whole
// (walls with their surfaces, Verlet's history), for distributing a run over a new set of slabs.
#include <cstdint>
#include <vector>

#include "froude/parallel/comm.hpp"
#include "froude/particles/particle_store.hpp"
#include "froude/solver/simulation.hpp"
#include "froude/solver/subdomain_link.hpp"

namespace froude::parallel {

// Fluid particle i of s, with its values of the carried arrays.
void put_fluid(Bytes& b, const ParticleStore& s, std::size_t i, const CarriedState& carried);
// Appends one such record to the fluid end of s (ghost or owned), and its carried values (zeros
// for a ghost, which carries none).
void append_fluid(const Bytes& b, std::size_t& at, ParticleStore& s, bool ghost, const CarriedState& carried);

// Whole particles: walls and fluid kept apart (walls come first in a store), each with a ghost
// mark, Verlet's history when the run has one.
struct ParticleSet {
  ParticleStore store; // ghost marks set
  VerletHistory history;
};

// Collects whole-particle records and makes a store of them: walls, then fluid, each in id order
// (so the result does not depend on which rank sent what first).
class StoreAssembler {
public:
  // With `bodies`, the walls carry their floating body and body coordinates (ParticleStore::body).
  StoreAssembler(bool wall_surfaces, bool history, bool bodies = false)
      : surfaces_(wall_surfaces), history_(history), bodies_(bodies) {}
  static void put(Bytes& b, const ParticleStore& s, const VerletHistory& h, std::size_t i, bool ghost);
  void take(const Bytes& b); // every record of one message
  ParticleSet assemble();

private:
  struct Record {
    std::uint32_t id = 0;
    std::uint32_t fields = 0; // which of the store's fields the record holds
    bool ghost = false, history = false;
    std::size_t at = 0;       // where its fields begin in data_
  };
  void add(ParticleSet& out, const Record& r, bool wall) const;
  bool surfaces_, history_, bodies_;
  std::vector<Record> walls_, fluid_;
  Bytes data_;
};

} // namespace froude::parallel
