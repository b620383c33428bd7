#pragma once
// The link between the sub-domains of a run cut into slabs (one per rank): it keeps each rank's
// ghosts, the particles of the neighbouring slabs' edge columns, current, and hands the particles
// that crossed a cut to their new owner. Every exchange is one message per neighbouring rank.
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "froude/neighbours/cell_grid.hpp"
#include "froude/parallel/comm.hpp"
#include "froude/parallel/slabs.hpp"
#include "froude/solver/subdomain_link.hpp"

namespace froude::parallel {

// Halo traffic of one rank since the link was made.
struct HaloStats {
  std::uint64_t refreshes = 0, exchanges = 0;
  std::uint64_t ghost_values_sent = 0;  // particles' values sent to refresh ghosts
  std::uint64_t particles_sent = 0;     // ghosts and migrants sent at re-sorts
  std::uint64_t migrants_sent = 0;
};

class SlabLink final : public SubdomainLink {
public:
  // The grid must be the whole domain's (every rank uses the same cells).
  SlabLink(Comm& comm, Slabs slabs, const CellGrid& grid);

  double max_over_all(double v) override { return comm_.max(v); }
  void refresh_ghosts(ParticleStore& s) override;
  void exchange(ParticleStore& s, std::vector<std::uint8_t>& flags, std::uint8_t handed_off,
                const CarriedState& carried) override;
  void sorted(const ParticleStore& s) override;
  void refresh_walls(ParticleStore& s, const WallVelocities& v) override;
  const std::vector<std::uint8_t>& ghost_columns() const override { return ghost_columns_; }
  std::vector<std::vector<double>> all_gather(const std::vector<double>& mine) override;

  const Slabs& slabs() const { return slabs_; }
  const HaloStats& stats() const { return stats_; }
  Comm& comm() { return comm_; }

private:
  int column(double x) const { return grid_.coord(0, x); }
  // The walls' send lists and ghost slots; with `mark`, first the ghost marks of every wall from
  // its cell column (floating bodies' particles change owner as their body moves).
  void index_walls(ParticleStore& s, bool mark);
  // The owned walls' densities (and with `v` their pair-term velocities) for the ranks whose halo
  // holds them, and the ghost walls' from their owners.
  void put_wall_densities(const ParticleStore& s, std::vector<Bytes>& out, const WallVelocities* v = nullptr) const;
  void take_wall_densities(const Bytes& b, std::size_t& at, std::uint64_t count, ParticleStore& s,
                           const WallVelocities* v = nullptr) const;

  Comm& comm_;
  Slabs slabs_;
  CellGrid grid_;
  int me_;
  std::vector<std::vector<int>> ghost_ranks_; // per column: the ranks it is a halo column of
  std::vector<std::uint8_t> ghost_columns_;   // per column: 1 if another rank owns it
  std::vector<std::vector<std::uint32_t>> send_; // per rank: slots of the owned fluid it keeps ghosts of
  std::unordered_map<std::uint32_t, std::uint32_t> ghost_slot_; // fluid ghost id -> slot
  bool walls_indexed_ = false; // fixed walls never move: indexed once (with bodies: at every exchange)
  std::vector<std::vector<std::uint32_t>> wall_send_;
  std::unordered_map<std::uint32_t, std::uint32_t> wall_slot_;
  HaloStats stats_;
};

} // namespace froude::parallel
