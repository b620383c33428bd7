#include "froude/boundaries/open_boundary.hpp"

#include <algorithm>
#include <cmath>

#include "froude/boundaries/corrected_interpolation.hpp"
#include "froude/boundaries/fluid_sampling.hpp"

namespace froude {
namespace {

// (x - P) . n: positive inside the fluid domain, negative in the buffer.
double signed_distance(const OpenBoundarySpec& z, double x, double y, double zc) {
  return (x - z.point[0]) * z.normal[0] + (y - z.point[1]) * z.normal[1] + (zc - z.point[2]) * z.normal[2];
}

} // namespace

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
  }
}

double OpenBoundaries::imposed_speed(const OpenBoundarySpec& z, double height, double t) const {
  double u = z.velocity == ZoneVelocity::fixed    ? z.speed
             : z.velocity == ZoneVelocity::series ? z.speed_series.at(t)
                                                  : z.speed_series.at(height); // profile: speed against z
  if (z.ramp_time > 0 && t < z.ramp_time) u *= 0.5 * (1 - std::cos(std::acos(-1.0) * t / z.ramp_time));
  return u;
}

void OpenBoundaries::update_particles(ParticleStore& s, double t, std::vector<std::uint8_t>& remove,
                                      const CellRanges& cells, const CreationOrder& order) {
  (void)t;
  const std::size_t nb = s.boundary_count(), n = s.size();
  remove.assign(n - nb, 0);
  struct NewParticle {
    double x, y, z;
    float vx, vy, vz, rho;
    std::uint8_t kind;
  };
  std::vector<NewParticle> created;
  std::vector<std::uint64_t> keys; // parent's (cell, id): increasing, as the store is in cell and id order
  // Serial and in particle order, so created ids do not depend on the thread count.
  for (std::size_t i = nb; i < n; ++i) {
    if (s.is_ghost(i)) continue; // its owner converts, creates and removes
    const std::uint8_t kind = s.kind[i];
    if (kind == std::uint8_t(ParticleKind::fluid)) {
      for (std::size_t k = 0; k < zones_.size(); ++k) {
        if (signed_distance(zones_[k], s.x[i], s.y[i], s.z[i]) >= 0) continue;
        if (zones_[k].remove_entering_fluid) {
          remove[i - nb] = 1;
          ++counters_.removed;
        } else {
          s.kind[i] = buffer_kind(k);
          ++counters_.particles_out;
        }
        break;
      }
      continue;
    }
    if (!is_buffer(kind)) continue;
    const std::size_t k = std::size_t(kind - 2);
    const OpenBoundarySpec& z = zones_[k];
    const double d = signed_distance(z, s.x[i], s.y[i], s.z[i]);
    if (d >= 0) {
      // Into the domain: it becomes fluid, and the buffer gets a new particle one buffer
      // thickness behind it (the lattice pattern repeats), if that is below the zone's level.
      s.kind[i] = std::uint8_t(ParticleKind::fluid);
      ++counters_.particles_in;
      const double T = thickness_[k];
      NewParticle p{s.x[i] - T * z.normal[0], s.y[i] - T * z.normal[1], s.z[i] - T * z.normal[2],
                    s.vx[i], s.vy[i], s.vz[i], s.rho[i], kind};
      if (p.z <= levels_[k] + 1e-6 * prm_.dp) {
        created.push_back(p);
        const auto& fb = cells.begin;
        const auto cell = std::uint64_t(std::upper_bound(fb.begin(), fb.end(), std::uint32_t(i - nb)) - fb.begin() - 1);
        keys.push_back(cell << 32 | s.id[i]);
      }
    } else if (d < -thickness_[k]) {
      remove[i - nb] = 1; // out through the back of the buffer
      ++counters_.removed;
    }
  }
  std::vector<std::uint64_t> index(created.size());
  for (std::size_t k = 0; k < index.size(); ++k) index[k] = k;
  const std::uint64_t total = order ? order(keys, index) : created.size();
  for (std::size_t k = 0; k < created.size(); ++k) {
    const NewParticle& p = created[k];
    s.x.push_back(p.x); s.y.push_back(p.y); s.z.push_back(p.z);
    s.vx.push_back(p.vx); s.vy.push_back(p.vy); s.vz.push_back(p.vz);
    s.rho.push_back(p.rho);
    s.id.push_back(std::uint32_t(counters_.next_id + index[k]));
    s.kind.push_back(p.kind);
    if (!s.ghost.empty()) s.ghost.push_back(0);
    remove.push_back(0);
  }
  counters_.next_id += total;
}

double OpenBoundaries::level(std::size_t k, const ParticleStore& s, const CellGrid& grid, const CellRanges& cells,
                             double t) const {
  const OpenBoundarySpec& z = zones_[k];
  if (z.level == ZoneLevel::fixed) return z.z_level;
  if (z.level == ZoneLevel::series) return z.level_series.at(t);
  // Measured on the vertical line two smoothing lengths inside the threshold.
  const double in = 2.0 * prm_.h;
  const double x = z.point[0] + in * z.normal[0], y = z.point[1] + in * z.normal[1];
  const double z_lo = grid.origin[2], z_hi = grid.origin[2] + grid.n[2] * grid.cell[2];
  return water_level(FluidField{s, grid, cells, prm_}, x, y, z_lo, z_hi, 0.5 * prm_.dp);
}

void OpenBoundaries::assign_buffers(ParticleStore& s, const CellGrid& grid, const CellRanges& cells, double t) {
  for (std::size_t k = 0; k < zones_.size(); ++k) levels_[k] = level(k, s, grid, cells, t);
  const std::size_t nb = s.boundary_count(), n = s.size();
  const double gz = std::fabs(double(prm_.gravity[2]));
#pragma omp parallel for schedule(dynamic, 64)
  for (std::size_t i = nb; i < n; ++i) {
    if (!is_buffer(s.kind[i]) || s.is_ghost(i)) continue; // a ghost's values come from its owner
    const std::size_t k = std::size_t(s.kind[i] - 2);
    const OpenBoundarySpec& z = zones_[k];
    const double p[3] = {s.x[i], s.y[i], s.z[i]};
    const double d = signed_distance(z, p[0], p[1], p[2]);
    // Imposed velocity blended into the fluid's near the threshold: weight 1 deeper than
    // `smoothing`, falling linearly to 0 at the threshold.
    const double w_imposed = z.smoothing > 0 ? std::min(1.0, -d / z.smoothing) : 1.0;
    const bool need_ghost = z.velocity == ZoneVelocity::extrapolated || z.density == ZoneDensity::extrapolated ||
                            w_imposed < 1.0;
    GhostSample g;
    double ghost[3] = {p[0], p[1], p[2]};
    if (need_ghost) {
      // The ghost node: the particle mirrored through the threshold into the fluid.
      for (int a = 0; a < 3; ++a) ghost[a] = p[a] - 2 * d * z.normal[a];
      g = corrected_interpolation(s, grid, cells, prm_, ghost, z.det_threshold);
    }
    if (z.velocity != ZoneVelocity::extrapolated) {
      const double u = imposed_speed(z, p[2], t);
      const bool blend = w_imposed < 1.0 && g.neighbours > 0;
      const double fluid[3] = {blend ? g.value[0] : 0.0, blend ? g.value[1] : 0.0, blend ? g.value[2] : 0.0};
      const double w = blend ? w_imposed : 1.0;
      s.vx[i] = float(w * u * z.normal[0] + (1 - w) * fluid[0]);
      s.vy[i] = prm_.dim == 3 ? float(w * u * z.normal[1] + (1 - w) * fluid[1]) : 0.f;
      s.vz[i] = float(w * u * z.normal[2] + (1 - w) * fluid[2]);
    } else if (g.neighbours > 0) {
      s.vx[i] = float(g.at(0, ghost, p));
      s.vy[i] = prm_.dim == 3 ? float(g.at(1, ghost, p)) : 0.f;
      s.vz[i] = float(g.at(2, ghost, p));
    }
    if (z.density == ZoneDensity::fixed) {
      s.rho[i] = float(z.rho);
    } else if (z.density == ZoneDensity::hydrostatic) {
      const double press = std::max(0.0, double(prm_.eos.rho0) * gz * (levels_[k] - p[2]));
      s.rho[i] = float(prm_.eos.density(press));
    } else if (g.neighbours > 0) {
      s.rho[i] = float(std::clamp(g.at(3, ghost, p), double(prm_.rho_min), double(prm_.rho_max)));
    }
  }
}

} // namespace froude
