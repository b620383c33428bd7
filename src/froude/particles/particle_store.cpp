#include "froude/particles/particle_store.hpp"

#include <stdexcept>

namespace froude {

ParticleStore::ParticleStore(const std::vector<ParticleRecord>& boundary,
                             const std::vector<ParticleRecord>& fluid, bool wall_surfaces)
    : n_boundary_(boundary.size()) {
  if (wall_surfaces)
    for (const auto& r : boundary) {
      wall_nx.push_back(r.wall_normal[0]); wall_ny.push_back(r.wall_normal[1]);
      wall_nz.push_back(r.wall_normal[2]); wall_dist.push_back(r.wall_dist);
    }
  bool bodies = false;
  for (const auto& r : boundary) bodies = bodies || r.body >= 0;
  if (bodies)
    for (const auto& r : boundary) {
      body.push_back(std::uint16_t(r.body + 1));
      body_lx.push_back(0); body_ly.push_back(0); body_lz.push_back(0); // set by the floating bodies
    }
  const std::size_t n = boundary.size() + fluid.size();
  x.reserve(n); y.reserve(n); z.reserve(n);
  vx.reserve(n); vy.reserve(n); vz.reserve(n); rho.reserve(n);
  id.reserve(n); kind.reserve(n);
  auto push = [&](const ParticleRecord& r) {
    id.push_back(std::uint32_t(x.size()));
    x.push_back(r.x); y.push_back(r.y); z.push_back(r.z);
    vx.push_back(r.vx); vy.push_back(r.vy); vz.push_back(r.vz);
    rho.push_back(r.rho);
    kind.push_back(std::uint8_t(r.kind));
  };
  for (const auto& r : boundary) push(r);
  for (const auto& r : fluid) push(r);
}

ParticleView ParticleStore::view() {
  return {x.data(), y.data(), z.data(), vx.data(), vy.data(), vz.data(), rho.data(), id.data(), kind.data()};
}

void ParticleStore::permute(std::size_t begin, std::span<const std::uint32_t> perm,
                            std::vector<double>& scratch) {
  gather_range(x, begin, perm, scratch); gather_range(y, begin, perm, scratch);
  gather_range(z, begin, perm, scratch); gather_range(vx, begin, perm, scratch);
  gather_range(vy, begin, perm, scratch); gather_range(vz, begin, perm, scratch);
  gather_range(rho, begin, perm, scratch); gather_range(id, begin, perm, scratch);
  gather_range(kind, begin, perm, scratch);
  if (!ghost.empty()) gather_range(ghost, begin, perm, scratch);
  if (!wall_nx.empty() && begin + perm.size() <= n_boundary_)
    for (auto* v : {&wall_nx, &wall_ny, &wall_nz, &wall_dist}) gather_range(*v, begin, perm, scratch);
  if (!body.empty() && begin + perm.size() <= n_boundary_) {
    gather_range(body, begin, perm, scratch);
    for (auto* v : {&body_lx, &body_ly, &body_lz}) gather_range(*v, begin, perm, scratch);
  }
}

void ParticleStore::truncate_fluid(std::size_t count) {
  const std::size_t w = size() - count;
  for (auto* v : {&x, &y, &z}) v->resize(w);
  for (auto* v : {&vx, &vy, &vz, &rho}) v->resize(w);
  id.resize(w);
  kind.resize(w);
  if (!ghost.empty()) ghost.resize(w);
}

std::size_t ParticleStore::bytes_per_particle() const {
  return 3 * sizeof(double) + 4 * sizeof(float) + sizeof(std::uint32_t) + sizeof(std::uint8_t) +
         (ghost.empty() ? 0 : sizeof(std::uint8_t));
}

void ParticleStore::set_boundary_count(std::size_t nb) {
  const std::size_t n = x.size();
  for (std::size_t len : {y.size(), z.size(), vx.size(), vy.size(), vz.size(), rho.size(), id.size(), kind.size()})
    if (len != n) throw std::invalid_argument("particle arrays differ in length");
  if (!ghost.empty() && ghost.size() != n) throw std::invalid_argument("particle arrays differ in length");
  if (nb > n) throw std::invalid_argument("boundary count exceeds the particle count");
  for (std::size_t len : {wall_nx.size(), wall_ny.size(), wall_nz.size(), wall_dist.size()})
    if (len != 0 && len != nb) throw std::invalid_argument("wall surface arrays differ from the boundary count");
  for (std::size_t len : {body.size(), body_lx.size(), body_ly.size(), body_lz.size()})
    if (len != 0 && len != nb) throw std::invalid_argument("body arrays differ from the boundary count");
  n_boundary_ = nb;
}

} // namespace froude
