#pragma once
// The hull's wetted surface and the spray of a tow run (docs/towing-tank.md), from the
// run's particle snapshots in the averaging window: the hull's surface samples (dp/2 apart) placed
// at the body's pose of each snapshot, each wetted and given its pressure by the footprint's
// criterion (solver/body_loads.hpp: where the fluid carries pressure onto it); on the bottom, the keel and chine wetted
// lengths, lambda, the stagnation line (the ridge of the hydrodynamic pressure)
// and its angle to the keel; the spray: fluid above the calm level ahead of the stagnation line
// (whisker spray) or outboard of the chine aft of where the stagnation line meets it (main
// spray), its mass, its flux off the chine, its planform edge and reach.
#include <string>
#include <vector>

#include "froude/geometry/surface_samples.hpp"
#include "froude/towtank/tank_case.hpp"
#include "froude/towtank/tow_statistics.hpp"

namespace froude {

// The planing bottom in the hull frame (x forward from the transom, y to port, z up from the keel).
struct PlaningBottom {
  std::vector<MeshSample> samples; // the hull's surface samples, hull frame
  std::vector<bool> bottom;        // the sample faces down (outward normal more than 60 deg below horizontal)
  std::vector<bool> keel, chine;   // on the keel line, on the chine (the bottom's outer edge of its section)
  double transom_x = 0;            // the hull's aftmost x
  double half_beam = 0;            // half the chine beam (m)
  double spacing = 0;
};
PlaningBottom planing_bottom(const TriangleMesh& hull, double half_beam, double spacing);

// One picture of the bottom: per sample wetted (0/1 or the window's fraction) and the pressure
// whose ridge is the stagnation line (Pa; the tow uses the hydrodynamic part, the total less the
// hydrostatic head of the sample's depth).
struct BottomState {
  std::vector<double> wet, pressure;
};

// Wetted lengths and the stagnation line from one bottom state (wetted: fraction >= 0.5).
struct WettedLengths {
  double keel = 0, chine = 0, lambda = 0; // L_K, L_C (m, forward of the transom, to the spray root), (L_K + L_C) / (2 b)
  double stagnation_angle_deg = 0;        // the stagnation line's angle to the keel (NaN if not found)
  double stagnation_keel_x = 0;           // where the fitted line meets the keel and the chine (x, m;
  double stagnation_chine_x = 0;          // NaN where the line's buttocks do not reach the chine)
  double stagnation_slope = 0;            // dx / d|y| of the line
  double stagnation_reach = 0;            // the outermost |y| of the buttocks it was fitted on (m)
  std::vector<std::array<double, 2>> stagnation_points; // (x, |y|) of each section's maximum
  double whisker_area = 0;                // wetted bottom ahead of the stagnation line (m^2)
};
WettedLengths wetted_lengths(const PlaningBottom& b, const BottomState& s);

// Everything the tow reports from the snapshots of one resistance run.
struct SurfaceResult {
  bool available = false;       // snapshots in the window were found
  std::string note;             // why not, when not
  WettedLengths mean;           // from the window's mean bottom state
  WindowStats keel, chine, lambda, stagnation_angle_deg, whisker_area, spray_mass, spray_flux;
  double main_spray_mass = 0, whisker_spray_mass = 0; // mean over the window (kg)
  double spray_height = 0, spray_reach = 0;           // highest above the calm water, farthest outboard of the chine (m)
  std::vector<std::array<double, 2>> spray_edge;      // (x, |y|) planform envelope of the spray, hull frame
  double savitsky_lk_minus_lc = 0, savitsky_stagnation_angle_deg = 0; // at the measured trim
};

// `pose_csv`: bodies/hull.csv; `snapshots`: the run's snapshots/ folder. Writes the window's mean
// bottom (hull_surface.csv), the per-snapshot numbers (planing.csv) and the last snapshot's spray
// and free surface near the hull (spray.csv) into run_dir.
SurfaceResult analyse_surface(const TowConfig& c, const TowHullModel& hull, const TankLayout& tank, const TowRun& run,
                              const std::string& run_dir, double trim_deg);

} // namespace froude
