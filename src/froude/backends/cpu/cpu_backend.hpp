#pragma once
// The CPU backend: the stages of a step as OpenMP loops over the host store, the pair terms on
// the instruction set the machine has (interactions.hpp). Its arrays are the host arrays: the
// features above it work on them in place.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "froude/backends/backend.hpp"
#include "froude/backends/cpu/interactions.hpp"
#include "froude/sph/physics_params.hpp"

namespace froude::sph {
template <class P>
struct IntegratorArrays;
} // namespace froude::sph

namespace froude::cpu {

class CpuBackend final : public Backend {
public:
  // The store as built or saved (walls first); the walls are sorted by cell here.
  CpuBackend(const PhysicsParams& prm, const CellGrid& grid, ParticleStore store, VerletHistory previous);

  const char* name() const override { return "cpu"; }
  const char* instruction_set() const override { return isa_name(isa_); }
  std::string device_name() const override { return {}; }
  HostArrays host_arrays() const override;

  void sort_walls() override;
  bool flag_particles(const std::uint8_t* zone_remove) override;
  void keep_all() override;
  std::size_t sort_fluid(bool carry_start) override;
  PassStats pair_pass(const std::uint8_t* skip_column) override;
  float max_force_squared() const override;
  float max_fluid_speed() const override;
  void save_start() override;
  void update(UpdateStage stage, double dt) override;
  void wrap_periodic() override;
  void reflect_at_mirrors() override;
  std::vector<BodyCellLoad> body_cell_loads(const std::vector<BodyLoadFrame>& frames) const override;
  void move_bodies(const std::vector<RigidPose>& poses) override;
  float max_body_speed() const override;
  void hold_buffers() override;
  // The open boundaries' levels and buffers run on the host, on this backend's arrays
  // (boundaries/open_boundary.hpp).
  bool fluid_fractions(const std::vector<double>&, std::vector<double>&) override { return false; }
  bool assign_buffers(const std::vector<sph::BufferZone>&, const std::vector<double>&,
                      const sph::BufferConstants&) override {
    return false;
  }
  bool update_zones(const std::vector<sph::BufferZone>&, double, std::uint64_t, const sph::CreationOrder&,
                    sph::ZoneCounts&) override {
    return false;
  }
  // The host's correction runs on this backend's arrays (boundaries/mdbc.hpp, SIMD ghost sums).
  bool correct_boundaries(const std::vector<MdbcBodyFrame>&, MdbcCounts&) override { return false; }
  void take_host(unsigned) override {} // the host arrays are the state
  std::uint64_t host_copies() const override { return 0; }
  std::size_t owned_count() const override {
    return store_.size() - std::size_t(std::count(store_.ghost.begin(), store_.ghost.end(), std::uint8_t(1)));
  }
  double bytes_per_particle() const override;

  // One pass of the pair terms over the current state on instruction set `isa`, into `out` (size()
  // entries each); changes nothing else. Tests and benchmarks compare instruction sets with it.
  InteractionStats pair_pass(Isa isa, const InteractionOutput& out, const std::uint8_t* skip_column = nullptr) const;
  Isa isa() const { return isa_; }

private:
  sph::IntegratorArrays<double> integrator_arrays();
  // Mutable through host_arrays() const: the host arrays are the state itself.
  HostArrays arrays();

  PhysicsParams prm_;
  CellGrid grid_;
  Isa isa_;
  ParticleStore store_;
  CellSorter fluid_sorter_, wall_sorter_;
  CellRanges fluid_cells_, wall_cells_;
  std::vector<double> scratch_;
  std::vector<std::uint8_t> exclude_; // per fluid particle: a sph::GuardFlag
  BoundaryVelocities wall_v_;         // mDBC: per wall particle, for the pair terms
  std::vector<float> ax_, ay_, az_, drho_;
  // Integrator state kept in particle order: Symplectic start-of-step state, Verlet previous step.
  std::vector<double> x0_, y0_, z0_;
  std::vector<float> vx0_, vy0_, vz0_, rho0_;
};

} // namespace froude::cpu
