#pragma once
// The validated content of a tow file (docs/towing-tank.md), SI units: a hull, its mass
// properties and towing point in the hull frame (x forward from the transom, y to port, z up from
// the keel), the speeds and resolutions of the sweep, the tank (in hull dimensions) and the time
// windows. Physics overrides are kept as YAML and checked by the case reader when the runs' cases
// are built.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "froude/towtank/planing_hulls.hpp"

namespace froude {

enum class HullSource { prismatic, fridsma, c1, mesh };

// A free hull rides on the rig (heave and pitch free); a captive one is held at a given attitude
// for the whole run (the ITTC captive model test): its fluid forces and moments are the result;
// equilibrium: a sequence of captive runs searching the attitude where lift = weight and the
// moment about the towing point vanishes (towtank/tow_equilibrium.hpp).
enum class HullMode { free, captive, equilibrium };
inline const char* hull_mode_name(HullMode m) {
  return m == HullMode::free ? "free" : m == HullMode::captive ? "captive" : "equilibrium";
}

struct TowHull {
  HullSource source = HullSource::prismatic;
  PrismaticHullSpec prismatic;
  FridsmaHullSpec fridsma;
  C1HullSpec c1;
  std::string mesh_file;                         // resolved against the tow file's folder
  double mesh_scale = 1;                         // STL units to metres
  double mass = 0;                               // kg, whole hull
  std::array<double, 3> cog{};                   // hull frame
  std::optional<std::array<double, 3>> gyration; // radii about the CoG, hull axes
  std::optional<std::array<double, 3>> towing_point; // hull frame; default: the CoG
  std::optional<double> deadrise;                // rad: Savitsky's deadrise (default: rule in docs)
  std::optional<double> beam;                    // m: Savitsky's chine beam (default: the hull's widest)
  HullMode mode = HullMode::free;
  // Captive: the trim (rad, bow up) and the CoG's rise above its static float (m), or Savitsky's
  // running attitude at each speed (captive_savitsky).
  double captive_trim = 0, captive_heave = 0;
  bool captive_savitsky = false;
  int max_iterations = 12; // equilibrium: captive runs at most per speed x dp
  // equilibrium: each run after the first continues the previous run's flow (its final
  // checkpoint) with the hull moved to the next attitude, for time.continued_length seconds.
  bool continue_flow = true;
  // The hull's particles in layers along its surface (case key geometry 'layout: conforming'),
  // not on the lattice: see geometry/conforming_layers.hpp and docs/validation.md. Default: along
  // the surface under mDBC, on the lattice under DBC (hull.particles).
  bool conforming_particles = false;
};

// A fine level round the hull (the case key `refinement`, levels/refined_simulation.hpp): the
// tow's `resolutions` name its dp, the tank's is `ratio` times coarser. The box reaches from the
// hull's extent at its start attitude by these margins (each at least the clearance the body
// needs from the box's faces: the coarse kernel support and two coarse dp), across the centre
// plane (the half tank's mirror), and down through the floor where the water under the box would
// be thinner than the coarse kernel support and shell.
struct TowRefinement {
  bool on = false;
  int ratio = 2;
  double ahead_loa = 0.1;      // ahead of the bow, in L_OA
  double behind_loa = 0.3;     // behind the transom (the wake hollow), in L_OA
  double outboard_beams = 0.5; // beyond the widest beam on each side (the spray root), in B
  double below_drafts = 1.0;   // under the keel, in T_max
  double above_loa = 0.05;     // above the hull's top (and the spray's first rise), in L_OA
};

// The tank in hull dimensions (seed section 4); an absolute value in metres replaces a ratio.
struct TowTank {
  double bow_to_inlet_loa = 0.2; // bow behind the inlet, in L_OA
  double length_loa = 2.0;       // inlet to outlet, in L_OA
  double width_beams = 5.0;      // periodic side walls, in B (rounded to a whole number of twice every
                                 // dp, so that the centre plane falls between particle columns)
  double depth_drafts = 3.0;     // water depth, in T_max
  std::optional<double> length, width, depth, bow_to_inlet;
  double air_loa = 0.3;          // room above the water (and the hull's top) for spray, in L_OA
  double inlet_ramp = 0;         // s: the inlet's velocity ramp (the fluid starts at the current's speed)
  bool floor_moving = true;      // the floor moves with the current (the hull's frame)
  double coefsound = 10;         // c0 = coefsound x max(V, sqrt(g d))
  bool symmetry = true;          // mirror planes at the centre plane and the side wall: half the tank
  bool mirror_output = true;     // with symmetry: snapshots hold both halves (twice the snapshot bytes)
  TowRefinement refinement;      // `refinement`: none (the uniform tank), auto or a map of margins
};

// The hull's attitude at the start of a resistance run, held until the release: Savitsky's
// running trim and wetted keel length at the run's speed (where his method applies: a trim found
// and no validity warning), else the static float of the mesh hydrostatics.
enum class StartAttitude { savitsky, static_float };

struct TowTime {
  double end = 5.0, average_from = 1.0;            // resistance runs (s)
  double hydrostatic_end = 2.0, hydrostatic_average_from = 1.0; // SPH hydrostatic test (s)
  double hold = 0.2, release_ramp = 0.3;           // hull held still, then released over the ramp (s)
  StartAttitude start_attitude = StartAttitude::savitsky;
  double output_interval = 0.1;                    // ParaView snapshots (s); 0 = none
  bool snapshot_near_hull = false;                 // snapshot_region: hull (only the particles near the hull)
  double body_output_interval = 0.005;             // bodies/, joints/, loads/ rows (s)
  double checkpoint_every = 0.5;                   // simulated seconds between checkpoints
  // An equilibrium search's continued runs: their length and the start of their averaging window,
  // from the continued run's start (s).
  double continued_length = 1.0, continued_average_from = 0.5;
};

// The instability guard of every run (the case's `guard`, docs/case-format.md). A towing tank
// throws spray: a droplet torn off the hull in tension (mDBC's suction at a ventilating transom or
// chine: the Fridsma hull at 5.99 m/s, dp 0.019 m, stopped at 0.76 s on one particle at 17 m/s and
// 689 kg/m3) is dropped and counted (excluded_particles in results.csv), as DualSPHysics does,
// rather than end the run; `stop` keeps the case's default.
struct TowGuard {
  bool exclude_density_outliers = true;
  bool clamp_dt = false;
};

// What the tow reports as its resistance: the rig's reaction (the SPH total, pressure and the
// particles' viscous force) or the SPH pressure resistance plus ITTC-57 friction on the wetted footprint.
enum class ResistanceModel { sph, pressure_plus_ittc57 };
inline const char* resistance_model_name(ResistanceModel m) {
  return m == ResistanceModel::sph ? "sph" : "pressure_plus_ittc57";
}

struct TowConfig {
  std::string file;               // for messages; relative paths are taken from its folder
  std::string name;
  TowHull hull;
  std::vector<double> speeds;          // m/s (empty when froude_numbers are given)
  std::vector<double> froude_numbers;  // Fr = V / sqrt(g L_WL) (resolved after the hydrostatics)
  std::vector<double> resolutions;     // dp (m), as given
  TowTank tank;
  TowTime time;
  YAML::Node physics;                  // overrides of the generated cases' physics keys (a map)
  TowGuard guard;
  // The pressure resistance plus ITTC-57 on the footprint came within 9-34 % of Savitsky's on the
  // Fridsma hull at dp 0.04 m, the rig's reaction 19-83 % below (docs/validation.md): the default.
  ResistanceModel resistance_model = ResistanceModel::pressure_plus_ittc57;
  double nu = 1.0e-6;                  // kinematic viscosity for ITTC-57 and Savitsky (m^2/s)
  bool device = false;                 // backend: device (the runs' cases name it; default cpu)
};

// The boundary model of a tow's runs when physics.boundary is not given: mDBC, with the tow's own
// mDBC defaults (tank_case.cpp: the gradient clone, the pressure floor at ambient), the setting
// that validates best (docs/validation.md, "The tow's defaults").
inline constexpr const char* kTowDefaultBoundary = "mdbc";
// Whether the tow's runs use mDBC (physics.boundary, or the default above).
bool tow_uses_mdbc(const TowConfig& c);

// Reads and validates a tow file; overrides are "dotted.key=value" (--set). Throws InputError
// naming the file and key.

TowConfig read_tow(const std::string& path, const std::vector<std::string>& overrides = {});
TowConfig parse_tow(const std::string& text, const std::string& file, const std::vector<std::string>& overrides = {});

} // namespace froude
