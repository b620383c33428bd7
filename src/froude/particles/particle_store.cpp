#include "froude/particles/particle_store.hpp"

#include <fmt/format.h>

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
  const bool in_walls = begin + perm.size() <= n_boundary_;
  for_each_field(*this, [&](const FieldInfo& f, auto& v) {
    if (!v.empty() && (in_walls || !walls_only(f.set))) gather_range(v, begin, perm, scratch);
  });
}

void ParticleStore::truncate_fluid(std::size_t count) {
  const std::size_t w = size() - count;
  for_each_field(*this, [&](const FieldInfo& f, auto& v) {
    if (!walls_only(f.set) && !v.empty()) v.resize(w);
  });
}

std::size_t ParticleStore::bytes_per_particle() const {
  std::size_t bytes = 0;
  for_each_field(*this, [&](const FieldInfo& f, const auto& v) {
    if (f.set == FieldSet::core || (f.set == FieldSet::ghost_marks && !v.empty())) bytes += sizeof(v[0]);
  });
  return bytes;
}

void ParticleStore::set_boundary_count(std::size_t nb) {
  const std::size_t n = x.size();
  if (nb > n) throw std::invalid_argument("boundary count exceeds the particle count");
  for_each_field(*this, [&](const FieldInfo& f, const auto& v) {
    const std::size_t expected = walls_only(f.set) ? nb : n;
    if (v.size() != expected && (f.set == FieldSet::core || !v.empty()))
      throw std::invalid_argument(fmt::format("particle array '{}' holds {} values where {} were expected", f.name,
                                              v.size(), expected));
  });
  n_boundary_ = nb;
}

} // namespace froude
