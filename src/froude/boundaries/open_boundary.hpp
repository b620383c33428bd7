#pragma once
// Open-boundary zones (inlets and outlets): a plane (3-D) or line (2-D) with an inward normal and
// a buffer of particle layers behind it whose velocity, density and free-surface level are
// imposed or extrapolated from the fluid (seed section 2.4; Tafuni et al. 2018). Buffer particles
// are kind 2 + zone index in the fluid range of the store: fluid sees them as neighbours, the
// integrator leaves them alone, and this class moves them between fluid, buffer and nothing.
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "froude/neighbours/cell_grid.hpp"
#include "froude/particles/particle_store.hpp"
#include "froude/sph/buffer_zone.hpp"
#include "froude/sph/physics_params.hpp"

namespace froude {

// A quantity given as a time series (linear interpolation, held constant outside).
struct TimeSeries {
  std::vector<std::pair<double, double>> points; // (t, value), t increasing
  double at(double t) const;
};

enum class ZoneVelocity { fixed, series, profile, extrapolated };
enum class ZoneDensity { fixed, hydrostatic, extrapolated };
enum class ZoneLevel { fixed, series, extrapolated };

struct OpenBoundarySpec {
  std::string name;
  double point[3] = {0, 0, 0};   // a point of the threshold plane
  double normal[3] = {1, 0, 0};  // unit normal into the fluid domain
  int layers = 0;                // buffer thickness in dp; 0 = enough for the kernel support
  ZoneVelocity velocity = ZoneVelocity::fixed;
  double speed = 0;              // fixed: speed along the normal (m/s)
  TimeSeries speed_series;       // series: speed against time; profile: speed against z
  double ramp_time = 0;          // imposed speeds rise smoothly from 0 over this time (s)
  double smoothing = 0;          // imposed velocity blends into the fluid's over this depth behind the threshold (m)
  ZoneDensity density = ZoneDensity::hydrostatic;
  double rho = 1000;             // fixed density (kg/m3)
  ZoneLevel level = ZoneLevel::fixed;
  double z_level = 0;            // fixed level (m)
  TimeSeries level_series;
  bool remove_entering_fluid = true; // fluid crossing into the buffer: removed (inlet) or converted
  double det_threshold = 1e-3;   // below it the first-order correction falls back to Shepard
};

// The particle kind of a zone's buffer particles.
inline std::uint8_t buffer_kind(std::size_t zone) { return std::uint8_t(2 + zone); }

// Counters a checkpoint carries.
struct OpenBoundaryCounters {
  std::uint64_t next_id = 0;       // id of the next particle created
  std::uint64_t particles_in = 0;  // buffer particles that became fluid (entered the domain)
  std::uint64_t particles_out = 0; // fluid particles that crossed into an outlet buffer
  std::uint64_t removed = 0;       // particles removed (left a buffer, or fluid entering an inlet)
};

using sph::CreationOrder; // a partitioned run's numbering of created particles

class OpenBoundaries {
public:
  OpenBoundaries() = default;
  OpenBoundaries(std::vector<OpenBoundarySpec> zones, const PhysicsParams& prm, OpenBoundaryCounters counters);

  bool empty() const { return zones_.empty(); }
  const std::vector<OpenBoundarySpec>& zones() const { return zones_; }
  const OpenBoundaryCounters& counters() const { return counters_; }
  double thickness(std::size_t zone) const { return thickness_[zone]; }

  // After the particles moved (time t): fluid entering a buffer is converted or flagged for
  // removal, buffer particles entering the domain become fluid and a new buffer particle is
  // created a buffer thickness behind each (below the zone's level), buffer particles leaving the
  // back of the buffer are flagged. remove[i - nb] is set for fluid-range particle i to remove;
  // created particles are appended to the store (remove grows with them). Their ids follow their
  // parents' (cell, id) order over the whole domain (`cells`: the fluid's sort; `order`: a
  // partitioned run's), so they are the same on any rank count. Ghosts are left to their owners.
  void update_particles(ParticleStore& s, double t, std::vector<std::uint8_t>& remove, const CellRanges& cells,
                        const CreationOrder& order = {});
  // What an update on a backend did (the backend ran sph::zone_step over its particles).
  void count(const sph::ZoneCounts& c);
  // How far above a zone's level a released particle's new one may be and still be created.
  double level_tolerance() const { return 1e-6 * prm_.dp; }

  // The zones' levels at time t, before the buffers are set: fixed, a series, or measured on a
  // vertical line two smoothing lengths inside the threshold, where the fluid fraction is sampled
  // at level_points (x, y, z triplets, the zones in order; none where no zone measures).
  std::vector<double> level_points(const CellGrid& grid) const;
  void set_levels(double t, const std::vector<double>& fractions, const CellGrid& grid);

  // Each zone at time t as a buffer particle's update sees it (sph/buffer_zone.hpp), with the
  // levels set last; the profiles' (z, speed) table; what all zones share.
  std::vector<sph::BufferZone> buffer_zones(double t) const;
  const std::vector<double>& profile_table() const { return profile_table_; }
  sph::BufferConstants buffer_constants() const;

  // Sets every buffer particle's velocity and density (imposed or extrapolated from the fluid
  // around its ghost node) for time t on the host; the store must be sorted into `fluid_cells`.
  void assign_buffers(ParticleStore& s, const CellGrid& grid, const CellRanges& fluid_cells, double t) const;

private:
  double ramp_factor(const OpenBoundarySpec& z, double t) const;
  double level_x(const OpenBoundarySpec& z, int axis) const; // the measuring line's x or y
  static double top(const CellGrid& grid) { return grid.origin[2] + grid.n[2] * grid.cell[2]; }

  std::vector<OpenBoundarySpec> zones_;
  std::vector<double> thickness_;
  std::vector<double> levels_; // per zone, as of the last set_levels
  std::vector<double> profile_table_;
  std::vector<int> profile_first_; // per zone: its first pair in the table
  PhysicsParams prm_;
  OpenBoundaryCounters counters_;
};

} // namespace froude
