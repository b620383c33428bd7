#include "froude/setup/case_builder.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "froude/setup/body_builder.hpp"
#include "froude/setup/particle_generator.hpp"
#include "froude/io/input_error.hpp"
#include "froude/setup/symmetry_check.hpp"

namespace froude {
namespace {

FluidExtent measure_fluid(const CaseConfig& c, const std::vector<ParticleRecord>& fluid) {
  FluidExtent e;
  double xmin = std::numeric_limits<double>::max(), xmax = -xmin, zmin = xmin, zmax = -xmin;
  for (const auto& r : fluid) {
    if (r.kind != ParticleKind::fluid) continue; // open-boundary buffers are not the initial fluid
    xmin = std::min(xmin, r.x); xmax = std::max(xmax, r.x);
    zmin = std::min(zmin, r.z); zmax = std::max(zmax, r.z);
  }
  // Centred lattice: particles sit dp/2 inside the faces. Nodes lattice (DualSPHysics' layout):
  // walls lie on the faces, the first fluid particle one dp off them, and the free surface and
  // far face pass through the outermost fluid particles.
  const bool centred = c.lattice == Lattice::centred;
  const double inset = centred ? 0.5 * c.dp : c.dp;
  const double outset = centred ? 0.5 * c.dp : 0.0;
  e.x_min = xmin - inset;
  e.x_max = xmax + outset;
  e.z_floor = zmin - inset;
  e.z_surface = zmax + outset;
  return e;
}

double norm3(const double* v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

// The largest speed the case imposes: fluid and wall velocities, open-boundary inflows (fixed,
// series, profile), bodies' initial and imposed velocities. c0 must exceed it whether or not
// `reference_speed` was given (otherwise a fast current runs at a high Mach number unnoticed).
double imposed_speed(const CaseConfig& c) {
  double u = 0;
  for (const auto& g : c.geometry) u = std::max(u, norm3(g.velocity));
  for (const auto& z : c.open_boundaries) {
    if (z.velocity == ZoneVelocity::fixed) u = std::max(u, std::fabs(z.speed));
    if (z.velocity == ZoneVelocity::series || z.velocity == ZoneVelocity::profile)
      for (const auto& [t, v] : z.speed_series.points) u = std::max(u, std::fabs(v));
  }
  for (const auto& b : c.bodies) {
    u = std::max({u, norm3(b.velocity), norm3(b.imposed_velocity)});
    for (const auto& v : b.motion_v) u = std::max(u, norm3(v.data()));
  }
  return u;
}

// Hydrostatic density below the initial surface: P = rho0 |g_z| (z_s - z), rho from Tait.
void set_hydrostatic(const PhysicsParams& p, double z_surface, std::vector<ParticleRecord>& rs) {
  const double gz = std::fabs(double(p.gravity[2]));
  for (auto& r : rs) {
    const double press = std::max(0.0, double(p.eos.rho0) * gz * (z_surface - r.z));
    r.rho = float(p.eos.density(press));
  }
}

Domain default_domain(const CaseConfig& c, const GeneratedParticles& g, double h) {
  Domain d;
  for (int a = 0; a < 3; ++a) { d.lo[a] = std::numeric_limits<double>::max(); d.hi[a] = -d.lo[a]; }
  auto grow = [&](const ParticleRecord& r) {
    const double p[3] = {r.x, r.y, r.z};
    for (int a = 0; a < 3; ++a) { d.lo[a] = std::min(d.lo[a], p[a]); d.hi[a] = std::max(d.hi[a], p[a]); }
  };
  for (const auto& r : g.walls) grow(r);
  for (const auto& r : g.fluid) grow(r);
  // Margin: 10 % of the extent (at least two kernel supports) on every side, so splashes stay in.
  for (int a = 0; a < 3; ++a) {
    const double m = std::max(0.1 * (d.hi[a] - d.lo[a]), 4.0 * h);
    d.lo[a] -= m;
    d.hi[a] += m;
  }
  if (c.dim == 2) { d.lo[1] = -1; d.hi[1] = 1; }
  return d;
}

// A period must hold a whole number of particle spacings (or the lattice would not join at the
// seam) and at least three neighbour cells.
void check_periodic(const CaseConfig& c, const PhysicsParams& p, const Domain& d) {
  const char* axis[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    if (!d.periodic[a]) continue;
    const double len = d.hi[a] - d.lo[a];
    const double k = len / c.dp;
    if (std::fabs(k - std::round(k)) > 1e-6 * std::max(1.0, k))
      throw InputError(fmt::format("{}: key 'periodic': the domain's length along {} ({} m) must be a whole number of "
                                   "particle spacings (dp = {} m)",
                                   c.file, axis[a], len, c.dp));
    if (len < 3 * p.min_cell_side() * (1 - 1e-12))
      throw InputError(fmt::format("{}: key 'periodic': the domain's length along {} ({} m) must be at least three "
                                   "neighbour cells, {:.6g} m (3 x 1.04 x 2h)",
                                   c.file, axis[a], len, 3 * p.min_cell_side()));
  }
}

// A joint point outside the domain is a typing error (a point given in the wrong frame, say).
void check_joint_points(const CaseConfig& c, const Domain& d) {
  for (std::size_t j = 0; j < c.joints.size(); ++j) {
    const double* p = c.joints[j].point;
    for (int a = 0; a < 3; ++a) {
      if (c.dim == 2 && a == 1) continue;
      if (!(p[a] >= d.lo[a] && p[a] <= d.hi[a]))
        throw InputError(fmt::format("{}: key 'joints.{}.point': expected a point inside the domain [{:.6g}, {:.6g}] x "
                                     "[{:.6g}, {:.6g}] x [{:.6g}, {:.6g}] m, got [{}, {}, {}]",
                                     c.file, j, d.lo[0], d.hi[0], d.lo[1], d.hi[1], d.lo[2], d.hi[2], p[0], p[1], p[2]));
    }
  }
}

} // namespace

PhysicsParams derive_physics(const CaseConfig& c, double depth) {
  PhysicsParams p;
  p.dim = c.dim;
  p.dp = c.dp;
  p.h = c.smoothing_length();
  p.kernel = c.kernel;
  const double g = std::sqrt(c.gravity[0] * c.gravity[0] + c.gravity[1] * c.gravity[1] + c.gravity[2] * c.gravity[2]);
  const double uref = std::max({std::sqrt(g * depth), c.reference_speed, imposed_speed(c)});
  const double c0 = c.coefsound * uref;
  if (!(c0 > 0))
    throw InputError(fmt::format("{}: key 'physics.reference_speed': expected a positive speed when there "
                                 "is no gravity (c0 = coefsound x reference speed)", c.file));
  p.eos = sph::TaitEos::make(c.rho0, c0, c.gamma);
  for (int a = 0; a < 3; ++a) p.gravity[a] = float(c.gravity[a]);
  const double vol = std::pow(c.dp, c.dim);
  p.mass_fluid = float(c.rho0 * vol);
  p.mass_boundary = float(c.rho0 * vol);
  p.viscosity = c.viscosity;
  p.alpha = float(c.alpha);
  p.nu = float(c.nu);
  p.wall_viscosity_factor = float(c.wall_viscosity_factor);
  p.boundary = c.boundary;
  p.wall_slip = c.wall_slip;
  p.mdbc_clone = c.mdbc_clone;
  p.mdbc_dry_moves_with_fluid = c.mdbc_dry_moves_with_fluid;
  p.mdbc_floor_request = float(c.mdbc_pressure_floor);
  p.eta2 = float(0.01 * p.h * p.h);
  p.morris_no_slip = c.morris_no_slip && c.viscosity == ViscosityType::laminar;
  p.wall_viscosity_normal_only = c.wall_viscosity_normal_only;
  p.diffusion = c.diffusion;
  p.delta = float(c.delta);
  p.diffusion_with_walls = c.diffusion_with_walls;
  p.integrator = c.integrator;
  p.backend = c.backend;
  p.verlet_euler_every = c.verlet_euler_every;
  p.cfl = c.cfl;
  p.dtmin = c.dtmin;
  p.fixed_dt = c.fixed_dt;
  p.rho_min = float(c.rho_min);
  p.rho_max = float(c.rho_max);
  p.stop_on_density_limits = c.stop_on_density_limits;
  p.stop_on_dt_below_min = c.stop_on_dt_below_min;
  return p;
}

BuiltCase build_case(const CaseConfig& c_in) {
  // Open boundaries' default buffer: enough layers to cover the kernel support, plus one.
  CaseConfig c = c_in;
  const double h = derive_physics(c_in, 1.0).h;
  const int support_layers = int(std::ceil(2.0 * h / c.dp - 1e-9));
  for (auto& z : c.open_boundaries)
    if (z.layers == 0) z.layers = support_layers + 1;
  // Mesh obstacles' default: as many layers as the kernel support needs; with mDBC box bodies too
  // (a fluid particle at the interface must see boundary particles across its whole support).
  for (auto& g : c.geometry)
    if ((g.mesh || (g.body >= 0 && c.boundary == BoundaryModel::mdbc)) && g.layers == 0) g.layers = support_layers;
  // A conforming solid body relaxes the layers the kernel support needs; deeper, the lattice's sites.
  for (auto& g : c.geometry)
    if (g.body >= 0 && g.layout == ParticleLayout::conforming && g.fill == MeshFill::solid)
      g.layers = std::min(std::max(g.layers, 1), support_layers);
  GeneratedParticles g = generate_particles(c);
  if (g.fluid.empty())
    throw InputError(fmt::format("{}: key 'geometry': expected at least one fluid box that yields particles "
                                 "at dp = {} (after walls, obstacles and voids are removed)", c.file, c.dp));
  BuiltCase b;
  b.fluid = measure_fluid(c, g.fluid);
  b.reference_depth = c.reference_depth > 0 ? c.reference_depth : b.fluid.height();
  b.physics = derive_physics(c, b.reference_depth);
  if (c.hydrostatic_fluid) set_hydrostatic(b.physics, b.fluid.z_surface, g.fluid);
  if (c.hydrostatic_walls) set_hydrostatic(b.physics, b.fluid.z_surface, g.walls);
  b.domain = c.domain ? *c.domain : default_domain(c, g, b.physics.h);
  check_periodic(c, b.physics, b.domain);
  check_symmetry_planes(c, b.physics, b.domain);
  b.particles = ParticleStore(g.walls, g.fluid, b.physics.morris_no_slip || b.physics.wall_viscosity_normal_only ||
                                                    b.physics.boundary == BoundaryModel::mdbc);
  b.open_boundaries = c.open_boundaries;
  b.mesh_reports = g.mesh_reports;
  b.bodies = build_bodies(c);
  cut_bodies_at_mirrors(c, b.domain, b.bodies);
  check_joint_points(c, b.domain);
  for (std::size_t k = 0; k < b.open_boundaries.size(); ++k)
    if (b.open_boundaries[k].level == ZoneLevel::extrapolated) b.open_boundaries[k].z_level = g.zone_levels[k];
  return b;
}

} // namespace froude
