#include "froude/boundaries/mdbc.hpp"

#include <stdexcept>

#include "froude/boundaries/corrected_interpolation.hpp"

namespace froude {
double MdbcBoundaries::bytes() const {
  auto b = [](const auto& v) { return double(v.capacity() * sizeof(v[0])); };
  return b(gx_) + b(gy_) + b(gz_) + b(sx_) + b(sy_) + b(sz_) + b(no_ghost_) + b(flip_) + ghosts_.bytes() + b(dry_) +
         b(dry_index_) + b(dry_x_) + b(dry_y_) + b(dry_z_) + at_dry_.bytes();
}

MdbcCounts MdbcBoundaries::apply(cpu::Isa isa, const PhysicsParams& prm, ParticleStore& s, const CellGrid& grid,
                                 const CellRanges& fluid_cells, const std::vector<MdbcBodyFrame>& bodies,
                                 BoundaryVelocities& out) {
  const std::size_t nb = s.boundary_count();
  if (nb > 0 && s.wall_nx.size() != nb) throw std::invalid_argument("mDBC needs the boundary particles' surfaces");
  for (auto* v : {&out.vx, &out.vy, &out.vz}) v->resize(nb);
  for (auto* v : {&gx_, &gy_, &gz_}) v->resize(nb);
  for (auto* v : {&sx_, &sy_, &sz_}) v->resize(nb);
  no_ghost_.resize(nb);
  flip_.resize(nb);
  dry_.assign(nb, 0);
  const bool three = prm.dim == 3;
  // 1. Every boundary particle's ghost node, from its interface vector (rotated with its body).
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < nb; ++i) {
    const int body = s.has_bodies() ? int(s.body[i]) - 1 : -1;
    const float sl[3] = {s.wall_nx[i] * s.wall_dist[i], s.wall_ny[i] * s.wall_dist[i], s.wall_nz[i] * s.wall_dist[i]};
    float sv[3] = {sl[0], sl[1], sl[2]};
    if (body >= 0) {
      const MdbcBodyFrame& f = bodies.at(std::size_t(body));
      for (int a = 0; a < 3; ++a) sv[a] = float(f.R[a][0] * sl[0] + f.R[a][1] * sl[1] + f.R[a][2] * sl[2]);
    }
    if (!three) sv[1] = 0.f;
    sx_[i] = sv[0]; sy_[i] = sv[1]; sz_[i] = sv[2];
    // A particle with no interface (deep inside a solid) or another sub-domain's has no ghost here.
    no_ghost_[i] = std::uint8_t(!(sv[0] * sv[0] + sv[1] * sv[1] + sv[2] * sv[2] > 0.f) || s.is_ghost(i));
    const double rb[3] = {s.x[i], three ? s.y[i] : 0.0, s.z[i]};
    double g[3];
    sph::mdbc_ghost(rb, sv, g);
    flip_[i] = point_into_domain(grid, g);
    gx_[i] = g[0]; gy_[i] = g[1]; gz_[i] = g[2];
  }
  // 2. The fluid's moments at the ghosts, summed the way the pair pass sums.
  const std::size_t kept =
      ghosts_.sum(isa, prm, s, grid, fluid_cells, gx_.data(), gy_.data(), gz_.data(), nb, no_ghost_.data());
  const auto perm = ghosts_.permutation();
  const auto moments = ghosts_.moments();
  // 3. Each boundary particle from its ghost: density by the pressure clone, velocity by the slip mode.
  const sph::MdbcSettings set = sph::mdbc_settings(prm);
  std::uint64_t first = 0, shep = 0, dry = 0;
#pragma omp parallel for schedule(static) reduction(+ : first, shep, dry)
  for (std::size_t k = 0; k < nb; ++k) {
    const std::size_t i = perm[k];
    if (s.is_ghost(i)) continue;
    const float vw[3] = {s.vx[i], three ? s.vy[i] : 0.f, s.vz[i]};
    double acc[3] = {0, 0, 0};
    const int body = s.has_bodies() ? int(s.body[i]) - 1 : -1;
    if (body >= 0) {
      const double p[3] = {s.x[i], three ? s.y[i] : 0.0, s.z[i]};
      bodies[std::size_t(body)].point_acceleration(p, acc);
    }
    const float sv[3] = {sx_[i], sy_[i], sz_[i]};
    float vb[3];
    const sph::MdbcOutcome o =
        sph::mdbc_from_ghost(set, k < kept ? &moments[k] : nullptr, sv, flip_[i], vw, acc, s.rho[i], vb);
    out.vx[i] = vb[0]; out.vy[i] = vb[1]; out.vz[i] = vb[2];
    first += o == sph::mdbc_first_order;
    shep += o == sph::mdbc_shepard;
    dry += o == sph::mdbc_dry;
    dry_[i] = o == sph::mdbc_dry;
  }
  const bool move = prm.mdbc_dry_moves_with_fluid && prm.wall_slip != WallSlip::own && dry > 0;
  const std::uint64_t moved = move ? move_dry_with_fluid(isa, prm, s, grid, fluid_cells, out) : 0;
  return {first, shep, dry, moved};
}

// 4. The dry particles with fluid within their own support take its Shepard velocity (their
// density stays rho0): the same moments, summed at the particles rather than at their ghosts.
std::uint64_t MdbcBoundaries::move_dry_with_fluid(cpu::Isa isa, const PhysicsParams& prm, ParticleStore& s,
                                                  const CellGrid& grid, const CellRanges& fluid_cells, BoundaryVelocities& out) {
  const bool three = prm.dim == 3;
  dry_index_.clear();
  for (std::size_t i = 0; i < dry_.size(); ++i)
    if (dry_[i] && !s.is_ghost(i)) dry_index_.push_back(std::uint32_t(i));
  const std::size_t n = dry_index_.size();
  for (auto* v : {&dry_x_, &dry_y_, &dry_z_}) v->resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = dry_index_[k];
    dry_x_[k] = s.x[i]; dry_y_[k] = three ? s.y[i] : 0.0; dry_z_[k] = s.z[i];
  }
  const std::size_t kept = at_dry_.sum(isa, prm, s, grid, fluid_cells, dry_x_.data(), dry_y_.data(), dry_z_.data(), n, nullptr);
  const auto perm = at_dry_.permutation();
  const auto moments = at_dry_.moments();
  std::uint64_t moved = 0;
  for (std::size_t k = 0; k < kept; ++k) {
    const sph::KernelMoments& m = moments[k];
    if (!(m.w > 0.f)) continue; // no fluid within its support: its wall's velocity, as set
    const std::size_t i = dry_index_[perm[k]];
    out.vx[i] = m.v_w[0] / m.w; out.vy[i] = three ? m.v_w[1] / m.w : 0.f; out.vz[i] = m.v_w[2] / m.w;
    ++moved;
  }
  return moved;
}

} // namespace froude
