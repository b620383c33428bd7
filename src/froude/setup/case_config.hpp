#pragma once
// The validated content of a case file, in SI units (degrees never appear here).
#include <array>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "froude/geometry/mesh_particles.hpp"
#include "froude/geometry/stl_mesh.hpp"

#include "froude/boundaries/open_boundary.hpp"
#include "froude/gauges/gauge_spec.hpp"
#include "froude/neighbours/domain.hpp"
#include "froude/solver/floating_bodies.hpp"
#include "froude/sph/physics_params.hpp"

namespace froude {

struct Box {
  double min[3] = {0, 0, 0};
  double max[3] = {0, 0, 0};
};

// Faces of a box, named as seen in the x-z plane: left/right = -x/+x, bottom/top = -z/+z,
// front/back = -y/+y (3-D only).
enum Face : unsigned { face_left = 1, face_right = 2, face_front = 4, face_back = 8, face_bottom = 16, face_top = 32 };

enum class GeometryKind { fluid, wall, obstacle, cut };

// A floating body's particles: on the lattice, or in layers along its surface
// (geometry/conforming_layers.hpp says why).
enum class ParticleLayout { lattice, conforming };

struct GeometryItem {
  GeometryKind kind = GeometryKind::fluid;
  Box box;                  // a mesh's bounding box when `mesh` is set
  unsigned faces = 0;       // wall / obstacle box: faces that carry particles
  int layers = 1;           // wall / obstacle: particle layers (mesh: 0 = cover the kernel support)
  // Obstacle or void from a closed mesh, already placed (transforms applied) and checked.
  std::shared_ptr<const TriangleMesh> mesh;
  std::string mesh_file;
  MeshFill fill = MeshFill::surface; // obstacle mesh: surface layers or the whole solid
  int body = -1;            // obstacle: the floating body it makes (index in CaseConfig::bodies)
  ParticleLayout layout = ParticleLayout::lattice; // body: where its particles sit
  // Conforming body: its own mirror image across the plane coordinate symmetric_axis =
  // symmetric_at (key symmetric_about; -1: not said), so its layers are made for one half and mirrored.
  int symmetric_axis = -1;
  double symmetric_at = 0;
  double velocity[3] = {0, 0, 0}; // fluid: initial velocity; wall / obstacle: surface velocity
};

enum class Lattice { centred, nodes };

// When to write checkpoints (a finished or interrupted run always writes one).
struct CheckpointSpec {
  double every = 0;                // simulated seconds between checkpoints; 0 = not by simulated time
  double every_wall_minutes = 30;  // wall-clock minutes between checkpoints; 0 = not by wall clock
  int keep = 3;                    // newest checkpoints kept
};

// A floating body as the case gives it; its mass properties are resolved by build_case.
struct BodyCase {
  std::string name;
  std::size_t geometry = 0;                       // its item in CaseConfig::geometry
  std::optional<double> mass, density;            // kg (2-D: kg per metre), kg/m^3
  std::optional<std::array<double, 3>> cog, gyration;
  double velocity[3] = {0, 0, 0}, omega[3] = {0, 0, 0}; // at t = 0
  bool translate[3] = {true, true, true}, rotate[3] = {true, true, true}; // free degrees of freedom
  bool dofs_given = false;
  bool imposed = false;                           // motion: {velocity | series | file}
  double imposed_velocity[3] = {0, 0, 0};
  std::vector<double> motion_t;                   // a velocity history (empty: constant)
  std::vector<std::array<double, 3>> motion_v;
};

struct JointCase {
  std::string name;
  int type = 0;                                   // bodies::JointType
  int body = 0, parent = -1;                      // indices in CaseConfig::bodies; -1 = the world
  double point[3] = {0, 0, 0};
  double axis[3] = {0, 0, 1}, axis2[3] = {0, 1, 0};
};

// A refinement level (key `refinement`, levels/ and docs/case-format.md): a box where the
// particles are `ratio` times finer than the level around it; the next box lies inside it.
struct RefinementSpec {
  Box box;
  int ratio = 2;
  int buffer_layers = 0;         // the level's buffer shell in its own dp; 0 = the kernel support, plus one
  double det_threshold = 1e-3;   // the levels' corrected interpolation falls back to Shepard below it
  std::string follow;            // a floating body whose CoG the box follows (empty: fixed in the domain)
  std::uint8_t follow_axes = 0;  // bit a: it follows along axis a; 0 = every axis the box has faces along
};

struct CaseConfig {
  std::string file;              // where the case came from (for messages)
  std::string name;
  int dim = 2;
  double dp = 0.01;
  double end_time = 1.0;
  double output_interval = 0.1;  // snapshot interval (s); 0 = no snapshots
  bool output_mirror = false;    // output.mirror: snapshots hold the mirror images too
  std::optional<Box> output_region; // output.region: snapshots hold only the particles inside it
  bool output_free_surface_only = false; // output.only: free_surface
  Lattice lattice = Lattice::centred;
  double lattice_origin[3] = {0, 0, 0};
  std::optional<Domain> domain;

  // Physics as given (PhysicsParams is derived from these and the particles).
  sph::KernelType kernel = sph::KernelType::wendland;
  double coefh = 0;              // h = coefh sqrt(dim) dp, if > 0
  double h_over_dp = 2.0;        // otherwise h = h_over_dp dp
  double rho0 = 1000;
  double gamma = 7;
  double coefsound = 10;
  double reference_speed = 0;    // m/s; c0 = coefsound max(sqrt(g H), reference_speed)
  double reference_depth = 0;    // H (m); 0 = height of the fluid
  double gravity[3] = {0, 0, -9.81};
  ViscosityType viscosity = ViscosityType::artificial;
  double alpha = 0.01;
  double nu = 1e-6;
  double wall_viscosity_factor = 1.0;
  BoundaryModel boundary = BoundaryModel::dbc; // physics.boundary: dbc | mdbc
  WallSlip wall_slip = WallSlip::free_slip;    // physics.wall_slip (mDBC): free_slip | no_slip | own
  MdbcClone mdbc_clone = MdbcClone::hydrostatic; // physics.mdbc_clone (mDBC): hydrostatic | gradient
  bool mdbc_dry_moves_with_fluid = true;         // physics.mdbc_dry_velocity (mDBC): fluid | wall
  double mdbc_pressure_floor = -INFINITY;        // physics.mdbc_pressure_floor (mDBC, Pa); none: tension allowed
  bool morris_no_slip = true;    // physics.wall_no_slip: morris | dbc
  bool wall_viscosity_normal_only = false; // physics.wall_viscosity: full | normal
  DiffusionType diffusion = DiffusionType::fourtakas;
  double delta = 0.1;
  bool diffusion_with_walls = false;
  IntegratorType integrator = IntegratorType::symplectic;
  BackendKind backend = BackendKind::cpu; // top-level `backend`
  int verlet_euler_every = 40;
  double cfl = 0.2;
  double dtmin = 1e-9;
  double fixed_dt = 0;
  double rho_min = 700, rho_max = 1300;
  bool hydrostatic_fluid = true;
  bool hydrostatic_walls = false;
  bool stop_on_density_limits = true; // guard.density_outside_limits: stop | exclude
  bool stop_on_dt_below_min = true;   // guard.dt_below_min: stop | clamp
  CheckpointSpec checkpoints;

  std::vector<GeometryItem> geometry;
  std::vector<GaugeSpec> gauges;
  // Open boundaries; layers = 0 and the level of extrapolated zones are resolved by build_case.
  std::vector<OpenBoundarySpec> open_boundaries;
  std::vector<RefinementSpec> refinement; // nested, coarsest first (empty: one uniform level)
  double finest_dp() const { // the finest level's dp: dp over every box's ratio
    double d = dp;
    for (const RefinementSpec& r : refinement) d /= r.ratio;
    return d;
  }
  std::vector<BodyCase> bodies;
  std::vector<JointCase> joints;
  std::vector<SpringSpec> springs;
  double body_hold = 0, body_ramp = 0, body_output_interval = 0; // key `floating`
  // Key `continue_from`: a run folder whose newest checkpoint's flow this run starts from, with
  // its own bodies (run/continued_flow.hpp); relative to the case file's folder. Empty: none.
  std::string continue_from;

  // The smoothing length: coefh sqrt(dim) dp where coefh is given, else h_over_dp dp.
  double smoothing_length() const { return coefh > 0 ? coefh * std::sqrt(double(dim)) * dp : h_over_dp * dp; }
};

} // namespace froude
