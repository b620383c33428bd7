#pragma once
// An open boundary's buffer particle: the velocity and density its zone gives it, imposed or
// extrapolated from the fluid at its ghost node (the particle mirrored through the threshold into
// the fluid; Tafuni et al. 2018). FROUDE_HD: the host's OpenBoundaries::assign_buffers and the
// device's buffer stage set every buffer particle with these lines.
#include <cstdint>
#include <functional>
#include <vector>

#include "froude/sph/corrected_sample.hpp"
#include "froude/sph/eos.hpp"
#include "froude/sph/host_device.hpp"

namespace froude::sph {

enum class BufferVelocity : std::uint8_t { imposed, profile, extrapolated };
enum class BufferDensity : std::uint8_t { fixed, hydrostatic, extrapolated };

// One zone at one time (OpenBoundaries::buffer_zones sets it each step).
struct BufferZone {
  double point[3] = {0, 0, 0};  // a point of the threshold plane
  double normal[3] = {1, 0, 0}; // unit normal into the fluid domain
  BufferVelocity velocity = BufferVelocity::imposed;
  double speed = 0;             // imposed: the speed along the normal now (its ramp applied)
  double ramp = 1;              // profile: the ramp factor now, applied to the profile's speed at z
  int profile_first = 0, profile_count = 0; // profile: its (z, speed) pairs in the zones' table
  double smoothing = 0;         // imposed velocity blends into the fluid's over this depth (m)
  BufferDensity density = BufferDensity::hydrostatic;
  double rho = 1000;            // fixed density
  double level = 0;             // the zone's free-surface level now (hydrostatic density, creation)
  double det_threshold = 1e-3;  // below it the corrected interpolation falls back to Shepard
  double thickness = 0;         // the buffer's depth behind the threshold (m)
  bool remove_entering_fluid = true; // fluid crossing into the buffer: removed, else converted
};

// What every zone shares: the fluid's equation of state, gravity and the density limits.
struct BufferConstants {
  TaitEos eos;
  double gz = 9.81; // |g_z|
  float rho_min = 0, rho_max = 0;
  int dim = 3;
};

// (p - P) . n of a zone's threshold (point P, normal n): positive inside the fluid domain,
// negative in the buffer.
FROUDE_HD double signed_distance(const double point[3], const double normal[3], const double p[3]) {
  return (p[0] - point[0]) * normal[0] + (p[1] - point[1]) * normal[1] + (p[2] - point[2]) * normal[2];
}
FROUDE_HD double signed_distance(const BufferZone& z, const double p[3]) { return signed_distance(z.point, z.normal, p); }

// Linear interpolation in n (x, value) pairs, x increasing, held constant outside.
FROUDE_HD double table_at(const double* xv, int n, double x) {
  if (n <= 0) return 0;
  if (x <= xv[0]) return xv[1];
  if (x >= xv[2 * (n - 1)]) return xv[2 * (n - 1) + 1];
  int k = 1;
  while (xv[2 * k] <= x) ++k; // the first point above x
  const double x0 = xv[2 * (k - 1)], v0 = xv[2 * (k - 1) + 1], x1 = xv[2 * k], v1 = xv[2 * k + 1];
  return v0 + (v1 - v0) * (x - x0) / (x1 - x0);
}

// The imposed velocity's weight at signed distance d: 1 deeper than the smoothing depth, falling
// linearly to 0 at the threshold.
FROUDE_HD double imposed_weight(const BufferZone& z, double d) {
  if (!(z.smoothing > 0)) return 1.0;
  const double w = -d / z.smoothing;
  return w < 1.0 ? w : 1.0;
}

// Whether the particle at signed distance d reads the fluid at its ghost node, and the node.
FROUDE_HD bool needs_ghost(const BufferZone& z, double d) {
  return z.velocity == BufferVelocity::extrapolated || z.density == BufferDensity::extrapolated ||
         imposed_weight(z, d) < 1.0;
}
FROUDE_HD void ghost_node(const BufferZone& z, const double p[3], double d, double g[3]) {
  for (int a = 0; a < 3; ++a) g[a] = p[a] - 2 * d * z.normal[a];
}

// What a zone does to a particle after the particles moved (OpenBoundaries::update_particles).
enum ZoneAction : std::uint8_t {
  zone_keeps = 0,
  zone_removes = 1,  // fluid entering a zone that removes it, or a buffer particle out through the back
  zone_converts = 2, // fluid entering a zone that converts it: now a buffer particle of that zone
  zone_releases = 3, // a buffer particle into the domain: now fluid
  zone_releases_and_creates = 4, // and a new buffer particle a buffer thickness behind it
};
struct ZoneStep {
  ZoneAction action = zone_keeps;
  int zone = -1;
};

// The step of a particle of `kind` at p among n zones (the first whose buffer a fluid particle
// entered; a buffer particle's own zone). A particle is created only below the zone's level
// (within `level_tolerance`).
FROUDE_HD ZoneStep zone_step(const BufferZone* zones, int n, std::uint8_t kind, const double p[3],
                             double level_tolerance) {
  ZoneStep st;
  if (kind == 0) { // fluid
    for (int k = 0; k < n; ++k) {
      if (signed_distance(zones[k], p) >= 0) continue;
      st.action = zones[k].remove_entering_fluid ? zone_removes : zone_converts;
      st.zone = k;
      return st;
    }
    return st;
  }
  if (kind < 2 || kind - 2 >= n) return st; // a wall, or a refinement level's buffer (no zone's)
  st.zone = kind - 2;
  const BufferZone& z = zones[st.zone];
  const double d = signed_distance(z, p);
  if (d >= 0)
    st.action = p[2] - z.thickness * z.normal[2] <= z.level + level_tolerance ? zone_releases_and_creates : zone_releases;
  else if (d < -z.thickness)
    st.action = zone_removes;
  return st;
}

// Where a released particle's new buffer particle goes: a buffer thickness behind it (the
// lattice pattern repeats).
FROUDE_HD void created_position(const BufferZone& z, const double p[3], double out[3]) {
  for (int a = 0; a < 3; ++a) out[a] = p[a] - z.thickness * z.normal[a];
}

// What one update of the zones did, for their counters.
struct ZoneCounts {
  std::uint64_t released = 0, converted = 0, removed = 0;
  std::uint64_t created_everywhere = 0; // by every sub-domain (the next ids taken)
};

// A partitioned run's numbering of created particles: given this rank's keys of the particles it
// creates (their parents' cell and id, increasing), sets each one's index among every rank's keys
// in key order and returns how many all ranks create. Null: this rank's alone.
using CreationOrder = std::function<std::uint64_t(const std::vector<std::uint64_t>& keys,
                                                  std::vector<std::uint64_t>& index)>;

// The particle at p (signed distance d) from its zone and the fluid sampled at its ghost node
// (g, ghost: unused where needs_ghost is false); a field the zone extrapolates keeps its value
// where the ghost found no fluid. table: the zones' profile pairs.
FROUDE_HD void buffer_state(const BufferZone& z, const BufferConstants& c, const double* table, const double p[3],
                            double d, const CorrectedSample& g, const double ghost[3], float& vx, float& vy, float& vz,
                            float& rho) {
  const bool three = c.dim == 3;
  if (z.velocity != BufferVelocity::extrapolated) {
    const double u = z.velocity == BufferVelocity::profile
                         ? z.ramp * table_at(table + 2 * z.profile_first, z.profile_count, p[2])
                         : z.speed;
    const double w_imposed = imposed_weight(z, d);
    const bool blend = w_imposed < 1.0 && g.neighbours > 0;
    const double fluid[3] = {blend ? g.value[0] : 0.0, blend ? g.value[1] : 0.0, blend ? g.value[2] : 0.0};
    const double w = blend ? w_imposed : 1.0;
    vx = float(w * u * z.normal[0] + (1 - w) * fluid[0]);
    vy = three ? float(w * u * z.normal[1] + (1 - w) * fluid[1]) : 0.f;
    vz = float(w * u * z.normal[2] + (1 - w) * fluid[2]);
  } else if (g.neighbours > 0) {
    vx = float(g.at(0, ghost, p));
    vy = three ? float(g.at(1, ghost, p)) : 0.f;
    vz = float(g.at(2, ghost, p));
  }
  if (z.density == BufferDensity::fixed) {
    rho = float(z.rho);
  } else if (z.density == BufferDensity::hydrostatic) {
    const double dh = double(c.eos.rho0) * c.gz * (z.level - p[2]);
    rho = float(c.eos.density(dh > 0.0 ? dh : 0.0));
  } else if (g.neighbours > 0) {
    const double r = g.at(3, ghost, p);
    rho = float(r < double(c.rho_min) ? double(c.rho_min) : r > double(c.rho_max) ? double(c.rho_max) : r);
  }
}

} // namespace froude::sph
