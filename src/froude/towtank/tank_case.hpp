#pragma once
// The numerical towing tank of a tow (seed section 4): a current along +x from an inlet at x = 0
// to an outlet at x = length, periodic side walls, a floor moving with the current, the hull
// placed bow to the inlet at its start attitude (Savitsky's running trim and wetted length, or
// its static waterline and trim), on a slider-plus-hinge rig at the towing point; and the SPH hydrostatic test (seed 5.1): still water, periodic in x and y, the
// hull in the middle. Each run is written as an ordinary case file, so any run can be rerun or
// inspected with `froude run` / `froude check`.
#include <array>
#include <string>
#include <vector>

#include "froude/setup/case_config.hpp"
#include "froude/sph/physics_params.hpp"
#include "froude/towtank/tow_config.hpp"
#include "froude/towtank/savitsky.hpp"
#include "froude/towtank/tow_hull.hpp"

namespace froude {

enum class TowRunKind { hydrostatic, resistance };

struct TowRun {
  TowRunKind kind = TowRunKind::resistance;
  double speed = 0; // m/s (0 for the hydrostatic test)
  double dp = 0;
  std::string id;   // its folder under DIR/runs/
  // Held for the whole run at this attitude (a captive run: trim in rad, bow up; the CoG's rise
  // above its static float in m), or free from the tow's start attitude.
  bool held = false;
  double trim = 0, heave = 0;
  int iteration = -1; // an equilibrium search's captive run (0, 1, ...)
  // A run that continues another run's flow (an equilibrium search's later runs: the id of the
  // previous run's folder) from start_time (s); empty: a run from rest at t = 0.
  std::string continue_from = {};
  double start_time = 0;
};

// The run's end and averaging window (s): time.end and average_from (the hydrostatic test's own),
// or for a run that continues another's flow start_time + time.continued_length and
// start_time + time.continued_average_from.
double run_end_time(const TowConfig& c, const TowRun& r);
std::array<double, 2> averaging_window(const TowConfig& c, const TowRun& r);

// Whether the run holds the hull for its whole length (captive, or an equilibrium search's run).
inline bool hull_held(HullMode mode, const TowRun& r) {
  return r.kind == TowRunKind::resistance && (r.held || mode != HullMode::free);
}

// Tank dimensions (m), rounded so that every dp of the sweep fits them whole.
struct TankLayout {
  double length = 0, width = 0, depth = 0, bow_x = 0;
  double hydrostatic_length = 0; // the periodic still-water tank
  double unit = 0;               // the common multiple of every dp the sizes are rounded to
  std::vector<std::string> notes;// what was rounded, said to the user
};

TankLayout layout_tank(const TowConfig& c, const TowHullModel& hull);

// The speeds of the sweep (m/s): as given, or from the Froude numbers with the static L_WL.
std::vector<double> sweep_speeds(const TowConfig& c, const TowHullModel& hull);
// The tow's physics (its defaults, then the tow file's `physics` over them) read as a case reads
// its physics: the one source of the tow's rho0, g and h before its cases are written. InputError
// naming the tow file and the key where a key is wrong.
CaseConfig tow_case_physics(const TowConfig& c);
// g (m/s^2) of the tow's physics; InputError unless gravity is vertical [0, 0, -g].
double gravity_of(const TowConfig& c);
// The frame of a run folder's generated case (its case.yaml: dimensions, dp, domain with its
// mirror faces, physics): what the analysis of that run takes its physics and mirror planes from.
CaseConfig run_case_frame(const std::string& run_dir);

// Every run of the sweep: the hydrostatic test per dp first, then speed x dp (coarse first).
std::vector<TowRun> sweep_runs(const TowConfig& c, const TowHullModel& hull);

// The hull STL as a sweep's run names it: DIR/hull.stl from DIR/runs/ID/case.yaml.
inline const std::string kRunHullPath = "../../hull.stl";

// Whether the run folder `run_dir` holds a case.yaml other than `text` (made by another tow file,
// another version of froude or another step of a search); false where it holds none.
bool run_folder_differs(const std::string& run_dir, const std::string& text);

// The case file of one run; `hull_path` is the hull STL relative to the case file's folder.
std::string tank_case_text(const TowConfig& c, const TowHullModel& hull, const TankLayout& tank, const TowRun& run,
                           const std::string& hull_path);

// Where the hull's CoG and towing point are in the run's world at t = 0.
struct HullPlacement {
  double trim = 0;                 // rad, bow up positive: the start attitude's (time.start_attitude)
  std::string attitude;            // how it was chosen, said in the case file and the report
  double origin[3] = {0, 0, 0};    // world position of the hull frame's origin
  double cog[3] = {0, 0, 0}, towing_point[3] = {0, 0, 0};
  // world = origin + Ry(trim) Rz(pi) p_hull: bow to -x (the inlet), port to -y.
  void to_world(const double p[3], double out[3]) const;
  // The inverse: a world point (or, with `vector`, a world direction) in the hull frame.
  void to_hull(const double w[3], double out[3], bool vector = false) const;
};

// The smoothing length over dp of the tow's runs (CaseConfig::smoothing_length at dp 1).
double tow_h_over_dp(const TowConfig& c);
// The hydrostatic test: the static float. A resistance run: the tow's start attitude.
HullPlacement place_hull(const TowConfig& c, const TowHullModel& hull, const TankLayout& tank, const TowRun& run);
// Savitsky's prediction for the tow's hull at a speed (the same inputs the report compares with).
SavitskyPoint tow_savitsky(const TowConfig& c, const TowHullModel& hull, double speed);

} // namespace froude
