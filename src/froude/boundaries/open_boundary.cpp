#include "froude/boundaries/open_boundary.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "froude/boundaries/corrected_interpolation.hpp"
#include "froude/boundaries/fluid_sampling.hpp"

namespace froude {
double TimeSeries::at(double t) const {
  if (points.empty()) return 0;
  if (t <= points.front().first) return points.front().second;
  if (t >= points.back().first) return points.back().second;
  const auto hi = std::upper_bound(points.begin(), points.end(), t,
                                   [](double v, const std::pair<double, double>& p) { return v < p.first; });
  const auto lo = hi - 1;
  return lo->second + (hi->second - lo->second) * (t - lo->first) / (hi->first - lo->first);
}

OpenBoundaries::OpenBoundaries(std::vector<OpenBoundarySpec> zones, const PhysicsParams& prm,
                               OpenBoundaryCounters counters)
    : zones_(std::move(zones)), prm_(prm), counters_(counters) {
  for (const auto& z : zones_) {
    thickness_.push_back(z.layers * prm.dp);
    levels_.push_back(z.level == ZoneLevel::series ? z.level_series.at(0) : z.z_level);
    profile_first_.push_back(int(profile_table_.size() / 2));
    if (z.velocity == ZoneVelocity::profile)
      for (const auto& [height, speed] : z.speed_series.points) profile_table_.insert(profile_table_.end(), {height, speed});
  }
}

// Imposed speeds rise smoothly from 0 over the ramp time.
double OpenBoundaries::ramp_factor(const OpenBoundarySpec& z, double t) const {
  return z.ramp_time > 0 && t < z.ramp_time ? 0.5 * (1 - std::cos(std::acos(-1.0) * t / z.ramp_time)) : 1.0;
}

void OpenBoundaries::update_particles(ParticleStore& s, double t, std::vector<std::uint8_t>& remove,
                                      const CellRanges& cells, const CreationOrder& order) {
  const std::size_t nb = s.boundary_count(), n = s.size();
  remove.assign(n - nb, 0);
  const std::vector<sph::BufferZone> zones = buffer_zones(t);
  struct NewParticle {
    double x[3];
    float vx, vy, vz, rho;
    std::uint8_t kind;
  };
  std::vector<NewParticle> created;
  std::vector<std::uint64_t> keys; // parent's (cell, id): increasing, as the store is in cell and id order
  sph::ZoneCounts c;
  // Serial and in particle order, so created ids do not depend on the thread count.
  for (std::size_t i = nb; i < n; ++i) {
    if (s.is_ghost(i)) continue; // its owner converts, creates and removes
    const double p[3] = {s.x[i], s.y[i], s.z[i]};
    const sph::ZoneStep st = sph::zone_step(zones.data(), int(zones.size()), s.kind[i], p, level_tolerance());
    switch (st.action) {
      case sph::zone_keeps: break;
      case sph::zone_removes: remove[i - nb] = 1; ++c.removed; break;
      case sph::zone_converts: s.kind[i] = buffer_kind(std::size_t(st.zone)); ++c.converted; break;
      case sph::zone_releases:
      case sph::zone_releases_and_creates: {
        const std::uint8_t kind = s.kind[i];
        s.kind[i] = std::uint8_t(ParticleKind::fluid);
        ++c.released;
        if (st.action == sph::zone_releases) break;
        NewParticle np{{0, 0, 0}, s.vx[i], s.vy[i], s.vz[i], s.rho[i], kind};
        sph::created_position(zones[std::size_t(st.zone)], p, np.x);
        created.push_back(np);
        const auto& fb = cells.begin;
        const auto cell = std::uint64_t(std::upper_bound(fb.begin(), fb.end(), std::uint32_t(i - nb)) - fb.begin() - 1);
        keys.push_back(cell << 32 | s.id[i]);
        break;
      }
    }
  }
  std::vector<std::uint64_t> index(created.size());
  for (std::size_t k = 0; k < index.size(); ++k) index[k] = k;
  c.created_everywhere = order ? order(keys, index) : created.size();
  for (std::size_t k = 0; k < created.size(); ++k) {
    const NewParticle& p = created[k];
    s.x.push_back(p.x[0]); s.y.push_back(p.x[1]); s.z.push_back(p.x[2]);
    s.vx.push_back(p.vx); s.vy.push_back(p.vy); s.vz.push_back(p.vz);
    s.rho.push_back(p.rho);
    s.id.push_back(std::uint32_t(counters_.next_id + index[k]));
    s.kind.push_back(p.kind);
    if (!s.ghost.empty()) s.ghost.push_back(0);
    remove.push_back(0);
  }
  count(c);
}

void OpenBoundaries::count(const sph::ZoneCounts& c) {
  counters_.particles_in += c.released;
  counters_.particles_out += c.converted;
  counters_.removed += c.removed;
  counters_.next_id += c.created_everywhere;
}

double OpenBoundaries::level_x(const OpenBoundarySpec& z, int axis) const {
  return z.point[axis] + 2.0 * prm_.h * z.normal[axis];
}

std::vector<double> OpenBoundaries::level_points(const CellGrid& grid) const {
  std::vector<double> pts;
  const LevelLine line{grid.origin[2], top(grid), 0.5 * prm_.dp};
  for (const OpenBoundarySpec& z : zones_) {
    if (z.level != ZoneLevel::extrapolated) continue;
    for (int i = 0; i < line.points(); ++i) pts.insert(pts.end(), {level_x(z, 0), level_x(z, 1), line.z(i)});
  }
  return pts;
}

void OpenBoundaries::set_levels(double t, const std::vector<double>& fractions, const CellGrid& grid) {
  const LevelLine line{grid.origin[2], top(grid), 0.5 * prm_.dp};
  std::size_t at = 0;
  for (std::size_t k = 0; k < zones_.size(); ++k) {
    const OpenBoundarySpec& z = zones_[k];
    if (z.level == ZoneLevel::fixed) levels_[k] = z.z_level;
    else if (z.level == ZoneLevel::series) levels_[k] = z.level_series.at(t);
    else {
      if (fractions.size() < at + std::size_t(line.points())) throw std::logic_error("fewer level samples than points");
      levels_[k] = line.level(fractions.data() + at);
      at += std::size_t(line.points());
    }
  }
}

std::vector<sph::BufferZone> OpenBoundaries::buffer_zones(double t) const {
  std::vector<sph::BufferZone> out;
  for (std::size_t k = 0; k < zones_.size(); ++k) {
    const OpenBoundarySpec& z = zones_[k];
    sph::BufferZone b;
    for (int a = 0; a < 3; ++a) { b.point[a] = z.point[a]; b.normal[a] = z.normal[a]; }
    b.ramp = ramp_factor(z, t);
    switch (z.velocity) {
      case ZoneVelocity::fixed: b.speed = z.speed * b.ramp; break;
      case ZoneVelocity::series: b.speed = z.speed_series.at(t) * b.ramp; break;
      case ZoneVelocity::profile:
        b.velocity = sph::BufferVelocity::profile;
        b.profile_first = profile_first_[k];
        b.profile_count = int(z.speed_series.points.size());
        break;
      case ZoneVelocity::extrapolated: b.velocity = sph::BufferVelocity::extrapolated; break;
    }
    b.smoothing = z.smoothing;
    b.density = z.density == ZoneDensity::fixed         ? sph::BufferDensity::fixed
                : z.density == ZoneDensity::hydrostatic ? sph::BufferDensity::hydrostatic
                                                        : sph::BufferDensity::extrapolated;
    b.rho = z.rho;
    b.level = levels_[k];
    b.det_threshold = z.det_threshold;
    b.thickness = thickness_[k];
    b.remove_entering_fluid = z.remove_entering_fluid;
    out.push_back(b);
  }
  return out;
}

sph::BufferConstants OpenBoundaries::buffer_constants() const {
  return {prm_.eos, std::fabs(double(prm_.gravity[2])), prm_.rho_min, prm_.rho_max, prm_.dim};
}

void OpenBoundaries::assign_buffers(ParticleStore& s, const CellGrid& grid, const CellRanges& cells, double t) const {
  const std::vector<sph::BufferZone> zones = buffer_zones(t);
  const sph::BufferConstants c = buffer_constants();
  const std::size_t nb = s.boundary_count(), n = s.size();
  // The buffers of each zone (a ghost's values come from its owner; a refinement level's buffers
  // are set by its coupling), their ghost nodes sampled at once, zone by zone (each its threshold).
  for (std::size_t k = 0; k < zones.size(); ++k) {
    const sph::BufferZone& z = zones[k];
    std::vector<std::size_t> mine;
    std::vector<std::array<double, 3>> ghosts;
    std::vector<std::uint8_t> sampled;
    for (std::size_t i = nb; i < n; ++i) {
      if (!is_buffer(s.kind[i]) || s.is_ghost(i) || std::size_t(s.kind[i] - 2) != k) continue;
      const double p[3] = {s.x[i], s.y[i], s.z[i]};
      const double d = sph::signed_distance(z, p);
      std::array<double, 3> ghost = {p[0], p[1], p[2]};
      if (sph::needs_ghost(z, d)) sph::ghost_node(z, p, d, ghost.data());
      mine.push_back(i);
      ghosts.push_back(ghost);
      sampled.push_back(sph::needs_ghost(z, d) ? 1 : 0);
    }
    // Only the ghost nodes that need it are summed (the others keep an empty sample).
    std::vector<std::array<double, 3>> asked;
    for (std::size_t q = 0; q < mine.size(); ++q)
      if (sampled[q]) asked.push_back(ghosts[q]);
    const std::vector<sph::CorrectedSample> got = corrected_interpolation(s, grid, cells, prm_, asked, z.det_threshold);
    std::vector<std::size_t> at(mine.size());
    for (std::size_t q = 0, a = 0; q < mine.size(); ++q) at[q] = sampled[q] ? a++ : got.size();
#pragma omp parallel for schedule(static)
    for (std::size_t q = 0; q < mine.size(); ++q) {
      const std::size_t i = mine[q];
      const double p[3] = {s.x[i], s.y[i], s.z[i]};
      const double d = sph::signed_distance(z, p);
      const sph::CorrectedSample g = at[q] < got.size() ? got[at[q]] : sph::CorrectedSample{};
      sph::buffer_state(z, c, profile_table_.data(), p, d, g, ghosts[q].data(), s.vx[i], s.vy[i], s.vz[i], s.rho[i]);
    }
  }
}

} // namespace froude
