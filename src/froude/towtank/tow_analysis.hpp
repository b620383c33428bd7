#pragma once
// From a tow run's output folder to its numbers (docs/towing-tank.md): window averages of the
// rig's reaction (drag positive), running trim (bow up positive) and CoG heave, the force split
// and wetted surface (loads/hull.csv), ITTC-57 friction on the wetted surface, the hydrostatic
// corrections and Savitsky beside; and the SPH hydrostatic test against the mesh hydrostatics.
#include <map>
#include <string>
#include <vector>

#include "froude/towtank/tank_case.hpp"
#include "froude/towtank/tow_statistics.hpp"
#include "froude/towtank/tow_surface.hpp"

namespace froude {

// Settling bands: resistance within 5 % of its mean, trim within 0.2 deg, heave within 0.2 dp,
// block means of kSettleBlock s (tow_statistics.hpp).
constexpr double kSettleResistance = 0.05, kSettleTrimDeg = 0.2, kSettleHeaveDp = 0.2;

// A CSV written by a run: header names and numeric columns.
struct CsvTable {
  std::vector<std::string> names;
  std::map<std::string, std::vector<double>> columns;
  const std::vector<double>& column(const std::string& name, const std::string& file) const;
};
CsvTable read_csv_table(const std::string& path); // throws std::runtime_error naming the file

struct HydrostaticResult {
  double dp = 0;
  WindowStats sinkage, trim_deg, net_force, wetted_area; // sinkage: CoG z minus its start (m)
  // The fluid's vertical force from the particles and from the surface pressure (-sum p n dA over
  // the wetted footprint): their agreement checks the particle force against the pressure it stands for.
  WindowStats pressure_lift, surface_lift;
  double cog_z = 0;           // mean CoG height over the window (world, m)
  double mesh_trim_deg = 0, mesh_wetted_surface = 0, weight = 0;
};

struct ResistanceResult {
  TowRun run;
  std::string status;         // the run's summary status (finished, unstable, ...)
  double froude_number = 0;
  WindowStats resistance, trim_deg, heave, pressure, viscous, wetted_area, wetted_length;
  WindowStats surface_pressure, pressure_lift, surface_lift; // -sum p n dA along x and z; the particles' z (N)
  WindowStats viscous_lift;   // the particles' viscous force along z: the artificial viscosity's share of the lift
  // The fluid's wrench on the hull (bodies/hull.csv): lift (N, up), pitch moment about the CoG and
  // about the towing point (N m, bow up positive). A captive run's results; a free run's for reference.
  WindowStats lift, pitch_moment_cog, pitch_moment_towing_point;
  HullMode mode = HullMode::free;
  // An equilibrium search's row (equilibrium_row: its converged run, else its best): how many
  // captive runs, which of them is the row (from 0), whether it converged, its residuals.
  int equilibrium_runs = 0, equilibrium_row_run = -1;
  bool equilibrium_converged = false;
  double lift_residual = 0, moment_residual = 0;
  double trim_change_deg = 0; // trim minus the SPH hydrostatic test's static trim (same dp)
  double start_trim_deg = 0;  // the attitude the run started from (HullPlacement)
  std::string start_attitude;
  double heave_m = 0;         // CoG height minus the SPH hydrostatic test's (same dp), positive up
  bool steady = false;        // |resistance drift between the window's halves| <= 2 %
  // When resistance, trim and heave settled (settling_time: within kSettle* of the window's
  // second-half means), counted from the run's own start; settled: before the averaging window starts.
  double settling_time_s = 0;
  bool settled = false;
  // ITTC-57 on the wetted footprint S: friction C_F(Re) q S, its horizontal part (cos trim) added
  // to the pressure resistance; Re on the mean wetted length S cos(beta) / b (Savitsky's lambda b).
  double ittc57_friction = 0, ittc57_cf = 0, reynolds = 0, friction_length = 0;
  double savitsky_resistance = 0, savitsky_trim_deg = 0, savitsky_spray = 0, savitsky_lambda = 0;
  double savitsky_keel_length = 0, savitsky_chine_length = 0; // L_K, L_C of Savitsky's solution (m)
  SurfaceResult surface;      // wetted lengths, stagnation line, spray (from the snapshots)
  std::string savitsky_warning;
  ResistanceModel model = ResistanceModel::sph;
  double reported_resistance = 0; // by the tow's resistance_model
  double pressure_plus_ittc57() const;
  double particles = 0, steps = 0, wall_time_s = 0, particle_steps_per_s = 0;
  double excluded = 0; // fluid particles the guard dropped (density outside its limits, lost)
  double diverged_at_s = 0; // status "diverged": when the hull's CoG went below the tank floor
};

// A number or string field of a flat summary.json (NaN / "" when absent).
double summary_number(const std::string& json, const std::string& key);
std::string summary_text(const std::string& json, const std::string& key);

HydrostaticResult analyse_hydrostatic(const TowConfig& c, const TowHullModel& hull, const std::string& run_dir, double dp);
ResistanceResult analyse_resistance(const TowConfig& c, const TowHullModel& hull, const TankLayout& tank, const TowRun& run,
                                    const std::string& run_dir, const HydrostaticResult* still);

// ITTC-1957 model-ship correlation line: C_F = 0.075 / (log10 Re - 2)^2.
double ittc57_cf(double reynolds);

} // namespace froude
