#include "froude/towtank/tow_analysis.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "froude/io/atomic_file.hpp"
#include "froude/towtank/savitsky.hpp"

namespace froude {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = M_PI / 180;
const double kNaN = std::numeric_limits<double>::quiet_NaN();


std::vector<double> minus(const std::vector<double>& v, double s = 1, double offset = 0) {
  std::vector<double> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out[i] = s * v[i] + offset;
  return out;
}

// Window statistics of a column that older runs' files lack (NaN then).
WindowStats optional_stats(const CsvTable& t, const std::string& file, const std::string& column, double t0, double t1) {
  if (!t.columns.count(column)) {
    WindowStats w;
    w.mean = w.std = kNaN;
    return w;
  }
  return window_stats(t.column("time_s", file), t.column(column, file), t0, t1);
}

} // namespace

double ResistanceResult::pressure_plus_ittc57() const {
  return pressure.mean + ittc57_friction * std::cos(trim_deg.mean * kDeg);
}

const std::vector<double>& CsvTable::column(const std::string& name, const std::string& file) const {
  const auto it = columns.find(name);
  if (it == columns.end()) throw std::runtime_error(fmt::format("{}: no column '{}'", file, name));
  return it->second;
}

CsvTable read_csv_table(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot read", path));
  CsvTable t;
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(fmt::format("{}: empty", path));
  std::stringstream hs(line);
  for (std::string n; std::getline(hs, n, ',');) { t.names.push_back(n); t.columns[n]; }
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::stringstream ls(line);
    std::size_t i = 0;
    for (std::string cell; std::getline(ls, cell, ',') && i < t.names.size(); ++i)
      t.columns[t.names[i]].push_back(std::strtod(cell.c_str(), nullptr));
    for (; i < t.names.size(); ++i) t.columns[t.names[i]].push_back(kNaN);
  }
  return t;
}

double summary_number(const std::string& json, const std::string& key) {
  const std::string k = "\"" + key + "\":";
  const auto at = json.find(k);
  if (at == std::string::npos) return kNaN;
  return std::strtod(json.c_str() + at + k.size(), nullptr);
}

std::string summary_text(const std::string& json, const std::string& key) {
  const std::string k = "\"" + key + "\":";
  auto at = json.find(k);
  if (at == std::string::npos) return "";
  at = json.find('"', at + k.size());
  const auto end = json.find('"', at + 1);
  return at == std::string::npos || end == std::string::npos ? "" : json.substr(at + 1, end - at - 1);
}

double ittc57_cf(double re) { return re > 100 ? 0.075 / std::pow(std::log10(re) - 2, 2) : kNaN; }

HydrostaticResult analyse_hydrostatic(const TowConfig& c, const TowHullModel& hull, const std::string& dir, double dp) {
  HydrostaticResult r;
  r.dp = dp;
  const std::string bf = (fs::path(dir) / "bodies/hull.csv").string(), lf = (fs::path(dir) / "loads/hull.csv").string();
  const CsvTable b = read_csv_table(bf), l = read_csv_table(lf);
  const auto& t = b.column("time_s", bf);
  const auto& z = b.column("z_m", bf);
  const double t0 = c.time.hydrostatic_average_from, t1 = c.time.hydrostatic_end;
  r.sinkage = window_stats(t, minus(z, 1, z.empty() ? 0 : -z.front()), t0, t1);
  r.cog_z = window_stats(t, z, t0, t1).mean;
  r.trim_deg = window_stats(t, minus(b.column("pitch_deg", bf), 1, hull.hydro.trim / kDeg), t0, t1);
  r.weight = c.hull.mass * gravity_of(c);
  r.net_force = window_stats(t, minus(b.column("fz_N", bf), 1, -r.weight), t0, t1);
  r.wetted_area = window_stats(l.column("time_s", lf), l.column("wetted_area_m2", lf), t0, t1);
  r.pressure_lift = window_stats(l.column("time_s", lf), l.column("pressure_fz_N", lf), t0, t1);
  r.surface_lift = optional_stats(l, lf, "surface_pressure_fz_N", t0, t1);
  r.mesh_trim_deg = hull.hydro.trim / kDeg;
  r.mesh_wetted_surface = hull.hydro.wetted_surface;
  return r;
}

ResistanceResult analyse_resistance(const TowConfig& c, const TowHullModel& hull, const TankLayout& tank, const TowRun& run,
                                    const std::string& dir, const HydrostaticResult* still) {
  ResistanceResult r;
  r.run = run;
  const double g = gravity_of(c), rho = tow_case_physics(c).rho0;
  r.froude_number = run.speed / std::sqrt(g * hull.lwl);
  const std::string summary = io::read_file_or_empty((fs::path(dir) / "summary.json").string());
  r.status = summary_text(summary, "status");
  r.particles = summary_number(summary, "particles");
  r.steps = summary_number(summary, "steps");
  r.excluded = summary_number(summary, "excluded_particles");
  r.wall_time_s = summary_number(summary, "wall_time_s");
  r.particle_steps_per_s = summary_number(summary, "particle_steps_per_s");
  // Savitsky beside, whatever became of the run.
  const SavitskyPoint sp = tow_savitsky(c, hull, run.speed);
  r.savitsky_resistance = sp.resistance;
  r.savitsky_spray = sp.spray;
  r.savitsky_trim_deg = sp.trim_deg;
  r.savitsky_lambda = sp.lambda;
  r.savitsky_keel_length = sp.keel_length;
  r.savitsky_chine_length = sp.chine_length;
  r.savitsky_warning = sp.warning;
  const auto [t0, t1] = averaging_window(c, run);
  const std::string bf = (fs::path(dir) / "bodies/hull.csv").string(), jf = (fs::path(dir) / "joints/rig.csv").string();
  const std::string lf = (fs::path(dir) / "loads/hull.csv").string();
  const CsvTable b = read_csv_table(bf), j = read_csv_table(jf), l = read_csv_table(lf);
  const auto& tb = b.column("time_s", bf);
  // Free: the rig's reaction; captive (held, the rig carries nothing): the fluid's force itself.
  r.mode = c.hull.mode;
  const bool captive = hull_held(c.hull.mode, run);
  const std::vector<double> drag = captive ? b.column("fx_N", bf) : minus(j.column("fx_N", jf), -1);
  const std::vector<double>& td = captive ? tb : j.column("time_s", jf);
  r.resistance = window_stats(td, drag, t0, t1);
  // The start attitude: pitch is the rotation from it (bodies/hull.csv), trim the keel's to the calm water.
  const HullPlacement start = place_hull(c, hull, tank, run);
  {
    // M about the towing point = M about the CoG + (r_cog - r_tp) x F, y component (the start's lever).
    const double lx = start.cog[0] - start.towing_point[0], lz = start.cog[2] - start.towing_point[2];
    const auto& fx = b.column("fx_N", bf);
    const auto& fz = b.column("fz_N", bf);
    const auto& my = b.column("my_Nm", bf);
    std::vector<double> mtp(my.size());
    for (std::size_t i = 0; i < my.size(); ++i) mtp[i] = my[i] + lz * fx[i] - lx * fz[i];
    r.lift = window_stats(tb, fz, t0, t1);
    r.pitch_moment_cog = window_stats(tb, my, t0, t1);
    r.pitch_moment_towing_point = window_stats(tb, mtp, t0, t1);
  }
  r.start_trim_deg = start.trim / kDeg;
  r.start_attitude = start.attitude;
  const std::vector<double> trim = minus(b.column("pitch_deg", bf), 1, start.trim / kDeg);
  r.trim_deg = window_stats(tb, trim, t0, t1);
  const double z_still = still ? still->cog_z : b.column("z_m", bf).front();
  const std::vector<double> heave = minus(b.column("z_m", bf), 1, -z_still);
  r.heave = window_stats(tb, heave, t0, t1);
  r.heave_m = r.heave.mean;
  // A hull whose CoG went below the tank floor (z = 0) has no resistance to report (under mDBC at
  // 5.99 m/s, dp 0.019 m, the Fridsma hull pitched bow down from its release and fell through the
  // floor at 2.7 s): the run is marked diverged, its numbers kept for the record.
  const auto& zc = b.column("z_m", bf);
  for (std::size_t i = 0; i < zc.size() && r.status == "finished"; ++i)
    if (zc[i] < 0.0) {
      r.status = "diverged";
      r.diverged_at_s = tb[i];
    }
  r.trim_change_deg = r.trim_deg.mean - (still ? still->trim_deg.mean : hull.hydro.trim / kDeg);
  r.steady = is_steady(r.resistance);
  const double settled_at = std::max({settling_time(td, drag, r.resistance.second_half_mean,
                                                    kSettleResistance * std::fabs(r.resistance.mean)),
                                      settling_time(tb, trim, r.trim_deg.second_half_mean, kSettleTrimDeg),
                                      settling_time(tb, heave, r.heave.second_half_mean, kSettleHeaveDp * run.dp)});
  r.settled = settled_at <= t0 + 1e-9;
  // From the run's own start: a search's continued run's clock goes on from the run before it.
  r.settling_time_s = settled_at - run.start_time;
  const auto& tl = l.column("time_s", lf);
  r.pressure = window_stats(tl, l.column("pressure_fx_N", lf), t0, t1);
  r.viscous = window_stats(tl, l.column("viscous_fx_N", lf), t0, t1);
  r.wetted_area = window_stats(tl, l.column("wetted_area_m2", lf), t0, t1);
  r.wetted_length = window_stats(tl, l.column("wetted_length_m", lf), t0, t1);
  r.surface_pressure = optional_stats(l, lf, "surface_pressure_fx_N", t0, t1);
  r.pressure_lift = window_stats(tl, l.column("pressure_fz_N", lf), t0, t1);
  r.viscous_lift = window_stats(tl, l.column("viscous_fz_N", lf), t0, t1);
  r.surface_lift = optional_stats(l, lf, "surface_pressure_fz_N", t0, t1);
  // The wetted surface and the spray from the window's snapshots; a run without them still reports.
  try {
    r.surface = analyse_surface(c, hull, tank, run, dir, r.trim_deg.mean);
  } catch (const std::exception& e) {
    r.surface.note = e.what();
  }
  // Re on Savitsky's mean wetted length lambda b from the footprint itself, S = lambda b^2 / cos(beta):
  // defined whatever the hull does (the stagnation line's L_K, L_C are not when it plows bow down).
  const double footprint_length = r.wetted_area.mean * std::cos(hull.deadrise) / hull.savitsky_beam;
  r.friction_length = footprint_length > 0 ? footprint_length : hull.lwl;
  r.reynolds = run.speed * r.friction_length / c.nu;
  r.ittc57_cf = ittc57_cf(r.reynolds);
  r.ittc57_friction = 0.5 * rho * run.speed * run.speed * r.wetted_area.mean * r.ittc57_cf;
  r.model = c.resistance_model;
  r.reported_resistance = r.model == ResistanceModel::sph ? r.resistance.mean : r.pressure_plus_ittc57();
  return r;
}

} // namespace froude
