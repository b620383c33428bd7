#include "froude/backends/cpu/cpu_backend.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "froude/neighbours/domain.hpp"
#include "froude/sph/integrator_updates.hpp"
#include "froude/sph/particle_guard.hpp"

namespace froude::cpu {
namespace {

using enum sph::GuardFlag;

// An integrator's update over the walls, then over the fluid: one parallel loop each, so the
// fluid's loop carries no wall branch.
template <class Update>
void update_particles(const Update& u, std::size_t n) {
  const std::size_t nb = u.c.nb;
  if (u.c.dbc_walls) {
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < nb; ++i) u.wall(i);
  }
#pragma omp parallel for schedule(static)
  for (std::size_t i = nb; i < n; ++i) u.fluid(i);
}

sph::ParticleGuard guard_of(const PhysicsParams& prm, const CellGrid& g) {
  return sph::particle_guard(prm, g.plane_lo, g.plane_hi, g.periodic);
}

} // namespace

CpuBackend::CpuBackend(const PhysicsParams& prm, const CellGrid& grid, ParticleStore store, VerletHistory previous)
    : prm_(prm), grid_(grid), isa_(detect_isa()), store_(std::move(store)) {
  previous.check(store_.size());
  if (!previous.vx.empty()) {
    vx0_ = std::move(previous.vx); vy0_ = std::move(previous.vy); vz0_ = std::move(previous.vz);
    rho0_ = std::move(previous.rho);
  }
  // Fixed walls are sorted by cell once; with floating bodies, after every step.
  sort_walls();
}

HostArrays CpuBackend::arrays() {
  return {&store_, &fluid_cells_, &wall_cells_, &exclude_, &x0_, &y0_, &z0_, &vx0_, &vy0_, &vz0_, &rho0_,
          &ax_, &ay_, &az_, &drho_, &wall_v_};
}

HostArrays CpuBackend::host_arrays() const { return const_cast<CpuBackend*>(this)->arrays(); }

void CpuBackend::sort_walls() {
  const std::size_t nb = store_.boundary_count(), n = store_.size();
  wall_sorter_.sort(grid_, store_.x.data(), store_.y.data(), store_.z.data(), nb, nullptr, wall_cells_,
                    store_.id.data());
  const auto perm = wall_sorter_.permutation();
  store_.permute(0, perm, scratch_);
  // Integrator state kept for the boundary range follows the particles.
  if (x0_.size() == n)
    for (auto* v : {&x0_, &y0_, &z0_}) gather_range(*v, 0, perm, scratch_);
  if (vx0_.size() == n)
    for (auto* v : {&vx0_, &vy0_, &vz0_, &rho0_}) gather_range(*v, 0, perm, scratch_);
  // mDBC's boundary velocities of the last pass, still read at output (body loads).
  if (wall_v_.vx.size() == nb)
    for (auto* v : {&wall_v_.vx, &wall_v_.vy, &wall_v_.vz}) gather_range(*v, 0, perm, scratch_);
}

bool CpuBackend::flag_particles(const std::uint8_t* zone_remove) {
  const std::size_t nb = store_.boundary_count(), n = store_.size();
  exclude_.assign(n - nb, keep);
  const ParticleView p = store_.view();
  const sph::ParticleGuard guard = guard_of(prm_, grid_);
  int bad = 0;
#pragma omp parallel for schedule(static) reduction(| : bad)
  for (std::size_t i = nb; i < n; ++i) {
    const bool finite = sph::all_finite(p.x[i], p.y[i], p.z[i], p.vx[i], p.vy[i], p.vz[i], p.rho[i]);
    const std::uint8_t f = dropped_at_sort(zone_remove, i - nb, store_.kind[i])
                               ? open_boundary
                               : guard.flag(p.x[i], p.y[i], p.z[i], p.rho[i], finite);
    exclude_[i - nb] = f;
    bad |= int(guard.stops(f) && !store_.is_ghost(i));
  }
#pragma omp parallel for schedule(static) reduction(| : bad)
  for (std::size_t i = 0; i < nb; ++i) bad |= int(!std::isfinite(p.rho[i]) && !store_.is_ghost(i));
  return bad != 0;
}

void CpuBackend::keep_all() { exclude_.assign(store_.fluid_count(), keep); }

std::size_t CpuBackend::sort_fluid(bool carry_start) {
  const std::size_t nb = store_.boundary_count();
  const std::size_t nf = store_.fluid_count();
  const std::size_t kept = fluid_sorter_.sort(grid_, store_.x.data() + nb, store_.y.data() + nb,
                                              store_.z.data() + nb, nf, exclude_.data(), fluid_cells_,
                                              store_.id.data() + nb);
  const auto perm = fluid_sorter_.permutation();
  store_.permute(nb, perm, scratch_);
  const bool carry_previous = carry_start || prm_.integrator == IntegratorType::verlet;
  std::vector<std::vector<double>*> doubles;
  std::vector<std::vector<float>*> floats;
  if (carry_start) doubles = {&x0_, &y0_, &z0_};
  if (carry_previous && !vx0_.empty()) floats = {&vx0_, &vy0_, &vz0_, &rho0_};
  for (auto* v : doubles) gather_range(*v, nb, perm, scratch_);
  for (auto* v : floats) gather_range(*v, nb, perm, scratch_);
  std::size_t lost = 0;
  if (kept < nf) {
    // Open-boundary removals are counted there; particles handed to another sub-domain are not lost.
    const std::size_t not_lost = std::size_t(std::count_if(exclude_.begin(), exclude_.end(), [](std::uint8_t f) {
      return f == open_boundary || f == handed_off;
    }));
    lost = nf - kept - std::min(not_lost, nf - kept);
    store_.truncate_fluid(nf - kept);
  }
  if (kept < nf || carry_start) {
    for (auto* v : doubles) v->resize(store_.size());
    for (auto* v : floats) v->resize(store_.size());
  }
  return lost;
}

InteractionStats CpuBackend::pair_pass(Isa isa, const InteractionOutput& out, const std::uint8_t* skip_column) const {
  ParticleStore& s = const_cast<ParticleStore&>(store_); // the loops read it through a mutable view
  InteractionInput in{s.view(), s.boundary_count(), s.size(),
                      &fluid_cells_, &wall_cells_, &grid_,
                      {s.wall_nx.data(), s.wall_ny.data(), s.wall_nz.data(), s.wall_dist.data()}};
  if (s.has_bodies()) in.body = s.body.data();
  in.skip_column = skip_column; // ghosts' sums are their owners' work
  if (prm_.boundary == BoundaryModel::mdbc && wall_v_.vx.size() == s.boundary_count()) {
    in.wall_vx = wall_v_.vx.data(); in.wall_vy = wall_v_.vy.data(); in.wall_vz = wall_v_.vz.data();
  }
  return compute_interactions(isa, prm_, in, out);
}

PassStats CpuBackend::pair_pass(const std::uint8_t* skip_column) {
  const std::size_t n = store_.size();
  for (auto* v : {&ax_, &ay_, &az_, &drho_}) v->resize(n);
  const InteractionStats st = pair_pass(isa_, {ax_.data(), ay_.data(), az_.data(), drho_.data()}, skip_column);
  return {st.max_visc_dt, st.pairs, st.lanes};
}

float CpuBackend::max_force_squared() const {
  const std::size_t nb = store_.boundary_count(), n = store_.size();
  const float gx = prm_.gravity[0], gy = prm_.gravity[1], gz = prm_.gravity[2];
  const std::uint8_t* ghost = store_.ghost.empty() ? nullptr : store_.ghost.data();
  float f2max = 0.f;
#pragma omp parallel for schedule(static) reduction(max : f2max)
  for (std::size_t i = nb; i < n; ++i) {
    const float fx = ax_[i] + gx, fy = ay_[i] + gy, fz = az_[i] + gz;
    // A ghost's forces here are partial (its owner computes them whole).
    if (!ghost || !ghost[i]) f2max = std::max(f2max, fx * fx + fy * fy + fz * fz);
  }
  return f2max;
}

float CpuBackend::max_fluid_speed() const {
  const std::size_t nb = store_.boundary_count(), n = store_.size();
  const std::uint8_t* ghost = store_.ghost.empty() ? nullptr : store_.ghost.data();
  float v2 = 0.f;
#pragma omp parallel for schedule(static) reduction(max : v2)
  for (std::size_t i = nb; i < n; ++i)
    if (!ghost || !ghost[i])
      v2 = std::max(v2, store_.vx[i] * store_.vx[i] + store_.vy[i] * store_.vy[i] + store_.vz[i] * store_.vz[i]);
  return std::sqrt(v2);
}

void CpuBackend::save_start() {
  const std::size_t n = store_.size();
  x0_ = store_.x; y0_ = store_.y; z0_ = store_.z;
  vx0_.resize(n); vy0_.resize(n); vz0_.resize(n); rho0_.resize(n);
  std::copy(store_.vx.begin(), store_.vx.end(), vx0_.begin());
  std::copy(store_.vy.begin(), store_.vy.end(), vy0_.begin());
  std::copy(store_.vz.begin(), store_.vz.end(), vz0_.begin());
  std::copy(store_.rho.begin(), store_.rho.end(), rho0_.begin());
}

sph::IntegratorArrays<double> CpuBackend::integrator_arrays() {
  ParticleStore& s = store_;
  return {s.x.data(),   s.y.data(),   s.z.data(),   s.vx.data(),   s.vy.data(), s.vz.data(), s.rho.data(),
          x0_.data(),   y0_.data(),   z0_.data(),   vx0_.data(),   vy0_.data(), vz0_.data(), rho0_.data(),
          ax_.data(),   ay_.data(),   az_.data(),   drho_.data()};
}

void CpuBackend::update(UpdateStage stage, double dt) {
  const std::size_t n = store_.size();
  const sph::UpdateConstants c = sph::update_constants(prm_, store_.boundary_count(), dt);
  switch (stage) {
    case UpdateStage::symplectic_predict:
      return update_particles(sph::SymplecticPredict<double>{integrator_arrays(), c}, n);
    case UpdateStage::symplectic_correct:
      return update_particles(sph::SymplecticCorrect<double>{integrator_arrays(), c}, n);
    case UpdateStage::verlet:
    case UpdateStage::verlet_euler:
      if (vx0_.size() != n) { // first step: the previous state is the initial one
        vx0_ = store_.vx; vy0_ = store_.vy; vz0_ = store_.vz; rho0_ = store_.rho;
      }
      return update_particles(sph::VerletUpdate<double>{integrator_arrays(), c, stage == UpdateStage::verlet_euler}, n);
  }
}

void CpuBackend::wrap_periodic() {
  const std::size_t nb = store_.boundary_count(), n = store_.size();
  double* pos[3] = {store_.x.data(), store_.y.data(), store_.z.data()};
  for (int a = 0; a < 3; ++a) {
    if (!grid_.periodic[a]) continue;
    const double lo = grid_.plane_lo[a], hi = grid_.plane_hi[a];
    double* q = pos[a];
#pragma omp parallel for schedule(static)
    for (std::size_t i = nb; i < n; ++i) q[i] += periodic_shift(q[i], lo, hi);
  }
}

void CpuBackend::reflect_at_mirrors() {
  const std::size_t nb = store_.boundary_count(), n = store_.size();
  double* pos[3] = {store_.x.data(), store_.y.data(), store_.z.data()};
  float* vel[3] = {store_.vx.data(), store_.vy.data(), store_.vz.data()};
  const bool history = vx0_.size() == n && prm_.integrator == IntegratorType::verlet;
  float* vel0[3] = {vx0_.data(), vy0_.data(), vz0_.data()};
  for (int a = 0; a < 3; ++a) {
    if (!grid_.mirrored(a)) continue;
    const bool mlo = grid_.mirror_lo[a], mhi = grid_.mirror_hi[a];
    const double lo = grid_.plane_lo[a], hi = grid_.plane_hi[a];
    double* q = pos[a];
    float* v = vel[a];
    float* v0 = history ? vel0[a] : nullptr;
#pragma omp parallel for schedule(static)
    for (std::size_t i = nb; i < n; ++i) {
      if (!reflect_at_mirror(q[i], lo, hi, mlo, mhi)) continue;
      v[i] = -v[i];
      if (v0) v0[i] = -v0[i];
    }
  }
}

double CpuBackend::bytes_per_particle() const {
  const double n = double(std::max<std::size_t>(store_.size(), 1));
  const double nf = double(std::max<std::size_t>(store_.fluid_count(), 1));
  auto bytes = [](const auto& v) { return double(v.capacity() * sizeof(v[0])); };
  double total = double(store_.bytes_per_particle()) * n;
  for (const auto* v : {&ax_, &ay_, &az_, &drho_, &vx0_, &vy0_, &vz0_, &rho0_}) total += bytes(*v);
  for (const auto* v : {&x0_, &y0_, &z0_, &scratch_}) total += bytes(*v);
  total += bytes(exclude_) + 2.0 * 4.0 * nf; // sorter: cell keys and permutation
  total += bytes(fluid_cells_.begin) + bytes(wall_cells_.begin);
  total += bytes(wall_v_.vx) + bytes(wall_v_.vy) + bytes(wall_v_.vz);
  return total / n;
}

} // namespace froude::cpu
