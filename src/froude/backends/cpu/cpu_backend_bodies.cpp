// The CPU backend's stages for floating bodies and open boundaries' buffers.
#include <algorithm>
#include <cmath>

#include "froude/backends/cpu/cpu_backend.hpp"

namespace froude::cpu {

// Per (cell, body) partial sums in store order (cell order, id order within a cell).
std::vector<BodyCellLoad> CpuBackend::body_cell_loads(const std::vector<BodyLoadFrame>& frames) const {
  const ParticleStore& s = store_;
  std::vector<BodyCellLoad> parts;
  if (!s.has_bodies()) return parts;
  std::vector<std::ptrdiff_t> at(frames.size(), -1); // the current cell's entry per body
  std::uint32_t current = ~0u;
  const auto& wb = wall_cells_.begin;
  for (std::uint32_t i = 0; i < s.boundary_count(); ++i) {
    if (s.body[i] == 0 || s.is_ghost(i)) continue;
    const std::uint32_t b = s.body[i] - 1u;
    const auto cell = std::uint32_t(std::upper_bound(wb.begin(), wb.end(), i) - wb.begin()) - 1u;
    if (cell != current) { current = cell; std::fill(at.begin(), at.end(), -1); }
    if (at[b] < 0) {
      at[b] = std::ptrdiff_t(parts.size());
      parts.push_back({cell, b, {0, 0, 0}, {0, 0, 0}});
    }
    BodyCellLoad& w = parts[std::size_t(at[b])];
    const double l[3] = {s.body_lx[i], s.body_ly[i], s.body_lz[i]}, p[3] = {s.x[i], s.y[i], s.z[i]};
    add_particle_load(frames[b], l, p, ax_[i], ay_[i], az_[i], w.f, w.m);
  }
  return parts;
}

void CpuBackend::move_bodies(const std::vector<RigidPose>& poses) {
  ParticleStore& s = store_;
  if (!s.has_bodies()) return;
  const std::size_t nb = s.boundary_count();
  const bool two_d = prm_.dim == 2;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < nb; ++i) {
    if (s.body[i] == 0) continue;
    const double l[3] = {s.body_lx[i], s.body_ly[i], s.body_lz[i]};
    double p[3];
    float v[3];
    rigid_point(poses[s.body[i] - 1u], l, two_d, p, v);
    s.x[i] = p[0]; s.y[i] = p[1]; s.z[i] = p[2];
    s.vx[i] = v[0]; s.vy[i] = v[1]; s.vz[i] = v[2];
  }
}

float CpuBackend::max_body_speed() const {
  const ParticleStore& s = store_;
  float v2 = 0.f;
  if (!s.has_bodies()) return 0.f;
  for (std::size_t i = 0; i < s.boundary_count(); ++i)
    if (s.body[i] != 0) v2 = std::max(v2, s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i] + s.vz[i] * s.vz[i]);
  return std::sqrt(v2);
}

void CpuBackend::hold_buffers() {
  const std::uint8_t* kind = store_.kind.data();
  const float gx = prm_.gravity[0], gy = prm_.gravity[1], gz = prm_.gravity[2];
  const std::size_t n = store_.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = store_.boundary_count(); i < n; ++i)
    if (is_buffer(kind[i])) { ax_[i] = -gx; ay_[i] = -gy; az_[i] = -gz; drho_[i] = 0.f; }
}

} // namespace froude::cpu
