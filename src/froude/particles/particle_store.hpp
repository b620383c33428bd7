#pragma once
// The particle store: the persistent state of every particle as a structure of arrays.
// Boundary particles occupy [0, boundary_count) and fluid particles [boundary_count, size()),
// so loops can address each set as one contiguous range. Positions are double (they are
// differenced before use in float pair terms); everything else is float.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "froude/sph/host_device.hpp"

namespace froude {

enum class ParticleKind : std::uint8_t {
  fluid = 0,
  fixed_wall = 1,
  level_leaving = 253,
  level_passive = 254,
  level_buffer = 255
};
// Kinds 2, 3, ... are open boundaries' buffer particles (2 + the zone's index): fluid that the
// zone drives (boundaries/open_boundary.hpp). Refinement levels (levels/): level_buffer, a finer
// level's particle in its buffer shell, held like a zone's buffer and given the coarser level's
// values; level_passive, a coarser level's particle inside a finer level's box, integrated as
// fluid and given the finer level's values at each coupling; level_leaving, a level's particle
// past its shell, held and dropped at the next sort (Simulation::edit_fluid).
FROUDE_HD bool is_buffer(std::uint8_t kind) { return kind >= 2 && kind != std::uint8_t(ParticleKind::level_passive); }
// A refinement level's buffer or passive particle (the other level's values on a whole
// neighbourhood; not one leaving).
FROUDE_HD bool is_level_particle(std::uint8_t kind) { return kind >= std::uint8_t(ParticleKind::level_passive); }
// Any of a refinement level's kinds (leaving ones too): not the level's own fluid.
FROUDE_HD bool is_level_kind(std::uint8_t kind) { return kind >= std::uint8_t(ParticleKind::level_leaving); }
// A fluid particle the next sort drops without counting it excluded: an open boundary removed it
// (zone_remove, by fluid index; null: none), or a level's coupling left it past its shell. Both
// backends' flag loops read the kind where it lies, so a device level needs no host copy for it.
FROUDE_HD bool dropped_at_sort(const std::uint8_t* zone_remove, std::size_t fluid_index, std::uint8_t kind) {
  return (zone_remove && zone_remove[fluid_index]) || kind == std::uint8_t(ParticleKind::level_leaving);
}

struct ParticleRecord {
  double x = 0, y = 0, z = 0;
  float vx = 0, vy = 0, vz = 0;
  float rho = 0;
  ParticleKind kind = ParticleKind::fluid;
  // Walls: unit normal of the wall surface pointing into the fluid, and the particle's distance
  // behind that surface (0, 0, 0 / 0 where no single face applies, e.g. corners).
  float wall_normal[3] = {0, 0, 0};
  float wall_dist = 0;
  int body = -1; // walls: the floating body it belongs to (index), -1 = fixed
};

// Raw views handed to the loops (no ownership, no bounds).
struct ParticleView {
  double* x;
  double* y;
  double* z;
  float* vx;
  float* vy;
  float* vz;
  float* rho;
  std::uint32_t* id;
  std::uint8_t* kind;
};

// Gathers v[begin + perm[k]] into v[begin + k] through a scratch buffer of doubles; used for the
// store's arrays and for any per-particle array a solver keeps in the same order.
template <class T>
void gather_range(std::vector<T>& v, std::size_t begin, std::span<const std::uint32_t> perm,
                  std::vector<double>& scratch);

class ParticleStore {
public:
  // Builds the store from boundary and fluid records; ids are assigned in that order. With
  // wall_surfaces, the walls' normals and distances are kept too (for the no-slip extrapolation).
  ParticleStore(const std::vector<ParticleRecord>& boundary, const std::vector<ParticleRecord>& fluid,
                bool wall_surfaces = false);
  ParticleStore() = default;

  std::size_t size() const { return x.size(); }
  std::size_t boundary_count() const { return n_boundary_; }
  std::size_t fluid_count() const { return size() - n_boundary_; }
  std::size_t fluid_begin() const { return n_boundary_; }

  ParticleView view();

  // Reorders the range [begin, begin + perm.size()): slot begin+k takes old slot begin+perm[k].
  // scratch is resized to perm.size() doubles and reused for every array.
  void permute(std::size_t begin, std::span<const std::uint32_t> perm, std::vector<double>& scratch);

  // Drops the last `count` fluid particles (the sort moves excluded particles there).
  void truncate_fluid(std::size_t count);

  std::size_t bytes_per_particle() const;

  // For a store filled array by array (checkpoints, subsets): the first nb particles are walls.
  // Throws std::invalid_argument if the arrays differ in length or nb exceeds it.
  void set_boundary_count(std::size_t nb);

  std::vector<double> x, y, z;
  std::vector<float> vx, vy, vz, rho;
  std::vector<std::uint32_t> id;
  std::vector<std::uint8_t> kind;
  // Per wall particle (size boundary_count(), or empty when not needed): see ParticleRecord.
  std::vector<float> wall_nx, wall_ny, wall_nz, wall_dist;
  // Per wall particle when the case has floating bodies (else empty): body index + 1 (0 = fixed
  // wall), and the particle's position relative to the body's CoG in body axes.
  std::vector<std::uint16_t> body;
  std::vector<double> body_lx, body_ly, body_lz;
  bool has_bodies() const { return !body.empty(); }
  // Per particle when the store is one sub-domain of a partitioned run (else empty): 1 for a copy
  // of a particle another sub-domain owns (a ghost: a neighbour here, integrated by its owner).
  std::vector<std::uint8_t> ghost;
  bool is_ghost(std::size_t i) const { return !ghost.empty() && ghost[i] != 0; }

private:
  std::size_t n_boundary_ = 0;
};

// Which particles a field of the store covers, and when it is present.
enum class FieldSet : std::uint8_t {
  core,          // every particle, always
  ghost_marks,   // every particle, in one sub-domain of a partitioned run only
  wall_surfaces, // the walls only, where the case keeps their surfaces (no-slip, mDBC)
  wall_bodies,   // the walls only, where the case has floating bodies
};
inline bool walls_only(FieldSet s) { return s == FieldSet::wall_surfaces || s == FieldSet::wall_bodies; }

struct FieldInfo {
  const char* name; // as checkpoints store it (under "particles/")
  FieldSet set;
  bool saved;       // checkpoints keep it (ghost marks belong to a partition, not to the run)
  bool position = false; // x, y, z: double here, kept in another form by the device (cell offsets)
};

// The one list of the store's per-particle arrays, in checkpoint order: f(const FieldInfo&,
// std::vector<T>&...) for each, with that array of every store given (one store, or two to copy
// between). The store's own loops, checkpoints, the records sent between ranks and a continued
// run all walk it, so a new array is added here (and to ParticleRecord where the builder sets it)
// rather than in each of them. Each store is a ParticleStore, const or not, or a type with the same
// member names (the device backend's copy of the fields, backends/device/device_fields.hpp).
template <class F, class... Store>
void for_each_field_of(F&& f, Store&... s) {
  using enum FieldSet;
  f(FieldInfo{"x", core, true, true}, s.x...);
  f(FieldInfo{"y", core, true, true}, s.y...);
  f(FieldInfo{"z", core, true, true}, s.z...);
  f(FieldInfo{"vx", core, true}, s.vx...);
  f(FieldInfo{"vy", core, true}, s.vy...);
  f(FieldInfo{"vz", core, true}, s.vz...);
  f(FieldInfo{"rho", core, true}, s.rho...);
  f(FieldInfo{"id", core, true}, s.id...);
  f(FieldInfo{"kind", core, true}, s.kind...);
  f(FieldInfo{"wall_nx", wall_surfaces, true}, s.wall_nx...);
  f(FieldInfo{"wall_ny", wall_surfaces, true}, s.wall_ny...);
  f(FieldInfo{"wall_nz", wall_surfaces, true}, s.wall_nz...);
  f(FieldInfo{"wall_dist", wall_surfaces, true}, s.wall_dist...);
  f(FieldInfo{"body", wall_bodies, true}, s.body...);
  f(FieldInfo{"body_lx", wall_bodies, true}, s.body_lx...);
  f(FieldInfo{"body_ly", wall_bodies, true}, s.body_ly...);
  f(FieldInfo{"body_lz", wall_bodies, true}, s.body_lz...);
  f(FieldInfo{"ghost", ghost_marks, false}, s.ghost...);
}

template <class Store, class F>
void for_each_field(Store& s, F&& f) {
  for_each_field_of(f, s);
}

template <class T>
void gather_range(std::vector<T>& v, std::size_t begin, std::span<const std::uint32_t> perm,
                  std::vector<double>& scratch) {
  static_assert(sizeof(T) <= sizeof(double));
  if (scratch.size() < perm.size()) scratch.resize(perm.size());
  T* tmp = reinterpret_cast<T*>(scratch.data());
  const T* src = v.data() + begin;
  const std::size_t n = perm.size();
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < n; ++k) tmp[k] = src[perm[k]];
  T* dst = v.data() + begin;
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < n; ++k) dst[k] = tmp[k];
}

} // namespace froude
