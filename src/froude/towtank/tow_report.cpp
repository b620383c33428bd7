#include "froude/towtank/tow_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "froude/towtank/tow_equilibrium.hpp"

namespace froude {
namespace {

constexpr double kDeg = M_PI / 180;

std::string num(double v) { return std::isfinite(v) ? fmt::format("{:.6g}", v) : ""; }
std::string jnum(double v) { return std::isfinite(v) ? fmt::format("{:.10g}", v) : "null"; }

std::string quote(const std::string& s) {
  std::string o = "\"";
  for (char ch : s) o += ch == '"' ? std::string("\\\"") : std::string(1, ch);
  return o + "\"";
}

double quantity(const ResistanceResult& r, const std::string& q) {
  if (q == "resistance_N") return r.reported_resistance; // the headline number, by the resistance model
  if (q == "trim_deg") return r.trim_deg.mean;
  return r.heave_m;
}

// Captive runs: the fluid's forces and moments at the held attitude, the residuals of equilibrium.
std::string captive_section(const TowConfig& c, const TowHullModel& hull, const TowResults& t) {
  if (c.hull.mode == HullMode::free) return "";
  const bool search = c.hull.mode == HullMode::equilibrium;
  const double weight = c.hull.mass * gravity_of(c);
  std::string s = search ? "\n## Equilibrium search (captive runs until lift = weight and no moment about the towing point; "
                           "each run in equilibrium.csv)\n\n"
                         : "\n## Captive runs (held at the attitude; the fluid's forces and moments)\n\n";
  s += "| V (m/s) | dp (m) | attitude | trim (deg) | heave (mm) | drag (N) | lift (N) | lift - weight (N) | "
       "pitch moment about the CoG (N m) | about the towing point (N m) | runs |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : t.resistance) {
    if (r.status != "finished") continue;
    const std::string runs =
        !search ? "1"
        : r.equilibrium_converged
            ? fmt::format("{} (converged)", r.equilibrium_runs)
            : fmt::format("{} (NOT converged; the row is run {}, the smallest residuals)", r.equilibrium_runs,
                          r.equilibrium_row_run);
    s += fmt::format("| {:.4g} | {} | {} | {:.3f} | {:+.2f} | {:.4g} | {:.4g} | {:+.4g} | {:+.4g} | {:+.4g} | {} |\n",
                     r.run.speed, num(r.run.dp), r.start_attitude, r.trim_deg.mean, 1000 * r.heave_m, r.reported_resistance,
                     r.lift.mean, r.lift.mean - weight, r.pitch_moment_cog.mean, r.pitch_moment_towing_point.mean, runs);
  }
  s += fmt::format("\nDrag by the resistance model; moments bow up positive (the fluid's; the weight's about the towing point "
                   "is added in the search's residual). Where lift = weight and the moment about the towing point is zero, "
                   "the captive attitude is the free running attitude{}.\n",
                   search ? fmt::format(": the search stops within {:.3g} N and {:.3g} N m ({:g} % of the weight, {:g} % "
                                        "of weight x L_OA)", kEquilibriumLift * weight, kEquilibriumMoment * weight * hull.loa,
                                        100 * kEquilibriumLift, 100 * kEquilibriumMoment)
                          : "");
  return s;
}

// The pressure check and ITTC-57 on the footprint, and which model gave the headline number.
std::string friction_section(const TowResults& t) {
  if (t.resistance.empty()) return "";
  const ResistanceModel m = t.resistance.front().model;
  std::string s = "\n## Resistance models: pressure check and friction on the wetted footprint\n\n";
  s += m == ResistanceModel::sph
           ? "Headline resistance (R above, `reported_resistance_N`): `sph`, the rig's reaction: the particles' pressure "
             "and viscous forces. Their viscous part is the artificial viscosity's, not the boundary layer's (which no "
             "workstation resolution resolves), so `pressure_plus_ittc57` is beside it.\n\n"
           : "Headline resistance (`reported_resistance_N`): `pressure_plus_ittc57`, the particles' pressure resistance plus "
             "ITTC-57 friction on the wetted footprint (its horizontal part): the SPH viscous force is the artificial "
             "viscosity's, not the boundary layer's, which no workstation resolution resolves. R above is the rig's "
             "reaction, for comparison.\n\n";
  s += "| V (m/s) | dp (m) | pressure drag: particles / surface (N) | lift: particles / surface / viscous (N) | footprint (m2) | "
       "L_m (m) | Re | C_F | ITTC-57 (N) | pressure + ITTC-57 (N) | SPH total (N) | Savitsky (N) |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : t.resistance) {
    if (r.status != "finished") continue;
    s += fmt::format("| {:.4g} | {} | {:.4g} / {:.4g} | {:.4g} / {:.4g} / {:.3g} | {:.4g} | {:.4g} | {:.3g} | {:.4g} | {:.4g} | {:.4g} | "
                     "{:.4g} | {:.4g} |\n", r.run.speed, num(r.run.dp), r.pressure.mean, r.surface_pressure.mean,
                     r.pressure_lift.mean, r.surface_lift.mean, r.viscous_lift.mean, r.wetted_area.mean, r.friction_length, r.reynolds, r.ittc57_cf,
                     r.ittc57_friction, r.pressure_plus_ittc57(), r.resistance.mean, r.savitsky_resistance);
  }
  s += "\nL_m: the mean wetted length lambda b = S cos(beta) / b of the footprint S (Savitsky's S = lambda b^2 / cos beta); ITTC-57 "
       "friction 0.5 rho V^2 S C_F, C_F = 0.075 / (log10 Re - 2)^2, its horizontal part (cos trim) in the sum.\n";
  return s;
}

} // namespace

void add_convergence(TowResults& t) {
  std::map<double, std::vector<const ResistanceResult*>> by_speed;
  for (const auto& r : t.resistance)
    if (r.status == "finished") by_speed[r.run.speed].push_back(&r);
  for (auto& [v, rs] : by_speed) {
    if (rs.size() < 3) continue;
    std::sort(rs.begin(), rs.end(), [](auto* a, auto* b) { return a->run.dp < b->run.dp; }); // fine first
    for (const char* q : {"resistance_N", "trim_deg", "heave_m"})
      t.convergence.push_back({v, q, grid_convergence(quantity(*rs[0], q), quantity(*rs[1], q), quantity(*rs[2], q),
                                                      rs[0]->run.dp, rs[1]->run.dp, rs[2]->run.dp)});
  }
}

std::string results_csv(const TowResults& t) {
  std::string s = "speed_mps,froude_number,dp_m,status,resistance_N,resistance_std_N,resistance_drift,resistance_period_s,"
                  "trim_deg,trim_std_deg,trim_change_deg,heave_m,heave_std_m,steady,savitsky_resistance_N,"
                  "savitsky_spray_N,savitsky_trim_deg,pressure_resistance_N,viscous_resistance_N,wetted_area_m2,"
                  "wetted_length_m,ittc57_friction_N,pressure_plus_ittc57_N,reported_resistance_N,particles,steps,"
                  "keel_wetted_length_m,chine_wetted_length_m,lambda,stagnation_angle_deg,whisker_spray_area_m2,"
                  "spray_mass_kg,spray_mass_flux_kgps,main_spray_height_m,main_spray_reach_m,"
                  "savitsky_keel_wetted_length_m,savitsky_chine_wetted_length_m,savitsky_lambda,savitsky_lk_minus_lc_m,"
                  "savitsky_stagnation_angle_deg,surface_pressure_resistance_N,pressure_lift_N,surface_pressure_lift_N,"
                  "friction_length_m,resistance_model,settling_time_s,settled,start_trim_deg,viscous_lift_N,mode,lift_N,"
                  "pitch_moment_cog_Nm,pitch_moment_towing_point_Nm,equilibrium_runs,equilibrium_converged,excluded_particles,equilibrium_row_run\n";
  for (const auto& r : t.resistance) {
    const SurfaceResult& f = r.surface;
    const double nan = std::nan("");
    auto sv = [&](double v) { return num(f.available ? v : nan); };
    s += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},", num(r.run.speed),
                     num(r.froude_number), num(r.run.dp), r.status, num(r.resistance.mean), num(r.resistance.std),
                     num(r.resistance.drift), num(r.resistance.period), num(r.trim_deg.mean), num(r.trim_deg.std),
                     num(r.trim_change_deg), num(r.heave_m), num(r.heave.std), r.steady ? "true" : "false",
                     num(r.savitsky_resistance), num(r.savitsky_spray), num(r.savitsky_trim_deg), num(r.pressure.mean),
                     num(r.viscous.mean), num(r.wetted_area.mean), num(r.wetted_length.mean), num(r.ittc57_friction),
                     num(r.pressure_plus_ittc57()), num(r.reported_resistance), num(r.particles), num(r.steps));
    s += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},", sv(f.mean.keel), sv(f.mean.chine), sv(f.mean.lambda),
                     sv(f.mean.stagnation_angle_deg), sv(f.mean.whisker_area), sv(f.spray_mass.mean), sv(f.spray_flux.mean),
                     sv(f.spray_height), sv(f.spray_reach), num(r.savitsky_keel_length), num(r.savitsky_chine_length),
                     num(r.savitsky_lambda), num(f.savitsky_lk_minus_lc), num(f.savitsky_stagnation_angle_deg));
    s += fmt::format("{},{},{},{},{},{},{},{},{}\n", num(r.surface_pressure.mean), num(r.pressure_lift.mean),
                     num(r.surface_lift.mean), num(r.friction_length), resistance_model_name(r.model),
                     num(r.settling_time_s), r.settled ? "true" : "false", num(r.start_trim_deg), num(r.viscous_lift.mean));
    s.pop_back(); // the row's newline: the fluid wrench follows
    s += fmt::format(",{},{},{},{},{},{},{},{}\n", hull_mode_name(r.mode), num(r.lift.mean), num(r.pitch_moment_cog.mean),
                     num(r.pitch_moment_towing_point.mean), r.equilibrium_runs,
                     r.equilibrium_converged ? "true" : "false", num(r.excluded),
                     r.equilibrium_row_run >= 0 ? std::to_string(r.equilibrium_row_run) : std::string());
  }
  return s;
}

std::string hydrostatic_csv(const TowResults& t) {
  std::string s = "dp_m,sinkage_m,sinkage_std_m,trim_deg,trim_std_deg,trim_offset_deg,net_vertical_force_N,"
                  "net_vertical_force_std_N,weight_N,wetted_area_m2,mesh_wetted_surface_m2,mesh_trim_deg,pressure_lift_N,"
                  "surface_pressure_lift_N\n";
  for (const auto& h : t.hydrostatic)
    s += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", num(h.dp), num(h.sinkage.mean), num(h.sinkage.std),
                     num(h.trim_deg.mean), num(h.trim_deg.std), num(h.trim_deg.mean - h.mesh_trim_deg),
                     num(h.net_force.mean), num(h.net_force.std), num(h.weight), num(h.wetted_area.mean),
                     num(h.mesh_wetted_surface), num(h.mesh_trim_deg), num(h.pressure_lift.mean), num(h.surface_lift.mean));
  return s;
}

std::string convergence_csv(const TowResults& t) {
  std::string s = "speed_mps,quantity,kind,s_fine,s_medium,s_coarse,r21,r32,eps21,eps32,R_G,p_G,C_G,delta_RE,U_G,"
                  "U_G_percent,extrapolated,GCI_fine_percent\n";
  for (const auto& c : t.convergence) {
    const GridConvergence& g = c.g;
    s += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", num(c.speed), c.quantity,
                     convergence_name(g.kind), num(g.s1), num(g.s2), num(g.s3), num(g.r21), num(g.r32), num(g.eps21),
                     num(g.eps32), num(g.ratio), num(g.order), num(g.correction), num(g.delta_re), num(g.uncertainty),
                     num(100 * g.uncertainty / std::fabs(g.s1)), num(g.extrapolated), num(100 * g.gci_fine));
  }
  return s;
}

std::string results_json(const TowConfig& c, const TowHullModel& hull, const TankLayout& tank, const TowResults& t) {
  std::string s = "{\n";
  s += fmt::format("  \"name\": {},\n  \"tow_file\": {},\n", quote(c.name), quote(c.file));
  s += fmt::format("  \"window\": [{}, {}],\n  \"hydrostatic_window\": [{}, {}],\n", jnum(c.time.average_from),
                   jnum(c.time.end), jnum(c.time.hydrostatic_average_from), jnum(c.time.hydrostatic_end));
  s += fmt::format("  \"hull\": {{\"description\": {}, \"loa_m\": {}, \"lwl_m\": {}, \"bwl_m\": {}, \"max_beam_m\": {}, "
                   "\"mass_kg\": {}, \"static_draft_m\": {}, \"static_trim_deg\": {}, \"wetted_surface_m2\": {}, "
                   "\"savitsky_beam_m\": {}, \"savitsky_deadrise_deg\": {}, \"deadrise_rule\": {}}},\n",
                   quote(hull.description), jnum(hull.loa), jnum(hull.lwl), jnum(hull.bwl), jnum(hull.max_beam),
                   jnum(c.hull.mass), jnum(hull.hydro.draft), jnum(hull.hydro.trim / kDeg), jnum(hull.hydro.wetted_surface),
                   jnum(hull.savitsky_beam), jnum(hull.deadrise / kDeg), quote(hull.deadrise_rule));
  s += fmt::format("  \"tank\": {{\"length_m\": {}, \"width_m\": {}, \"depth_m\": {}, \"bow_to_inlet_m\": {}, "
                   "\"hydrostatic_length_m\": {}}},\n",
                   jnum(tank.length), jnum(tank.width), jnum(tank.depth), jnum(tank.bow_x), jnum(tank.hydrostatic_length));
  s += "  \"hydrostatic\": [";
  for (std::size_t i = 0; i < t.hydrostatic.size(); ++i) {
    const auto& h = t.hydrostatic[i];
    s += fmt::format("{}\n    {{\"dp_m\": {}, \"sinkage_m\": {}, \"trim_deg\": {}, \"net_vertical_force_N\": {}, "
                     "\"wetted_area_m2\": {}}}", i ? "," : "", jnum(h.dp), jnum(h.sinkage.mean), jnum(h.trim_deg.mean),
                     jnum(h.net_force.mean), jnum(h.wetted_area.mean));
  }
  s += "\n  ],\n  \"runs\": [";
  for (std::size_t i = 0; i < t.resistance.size(); ++i) {
    const auto& r = t.resistance[i];
    s += fmt::format("{}\n    {{\"id\": {}, \"status\": {}, \"speed_mps\": {}, \"froude_number\": {}, \"dp_m\": {}, "
                     "\"resistance_N\": {}, \"resistance_std_N\": {}, \"resistance_drift\": {}, \"resistance_period_s\": {}, "
                     "\"trim_deg\": {}, \"trim_std_deg\": {}, \"trim_drift\": {}, \"trim_period_s\": {}, \"trim_change_deg\": {}, "
                     "\"heave_m\": {}, \"heave_std_m\": {}, \"heave_period_s\": {}, \"steady\": {}, "
                     "\"pressure_resistance_N\": {}, \"viscous_resistance_N\": {}, \"wetted_area_m2\": {}, "
                     "\"ittc57_friction_N\": {}, \"reynolds\": {}, \"savitsky_resistance_N\": {}, \"savitsky_spray_N\": {}, "
                     "\"savitsky_trim_deg\": {}, \"savitsky_warning\": {}, \"particles\": {}, \"steps\": {}, \"excluded_particles\": {}, "
                     "\"wall_time_s\": {}, \"particle_steps_per_s\": {}}}",
                     i ? "," : "", quote(r.run.id), quote(r.status), jnum(r.run.speed), jnum(r.froude_number),
                     jnum(r.run.dp), jnum(r.resistance.mean), jnum(r.resistance.std), jnum(r.resistance.drift),
                     jnum(r.resistance.period), jnum(r.trim_deg.mean), jnum(r.trim_deg.std), jnum(r.trim_deg.drift),
                     jnum(r.trim_deg.period), jnum(r.trim_change_deg), jnum(r.heave_m), jnum(r.heave.std), jnum(r.heave.period),
                     r.steady ? "true" : "false", jnum(r.pressure.mean), jnum(r.viscous.mean), jnum(r.wetted_area.mean),
                     jnum(r.ittc57_friction), jnum(r.reynolds), jnum(r.savitsky_resistance), jnum(r.savitsky_spray),
                     jnum(r.savitsky_trim_deg), quote(r.savitsky_warning), jnum(r.particles), jnum(r.steps),
                     jnum(r.excluded), jnum(r.wall_time_s), jnum(r.particle_steps_per_s));
    const SurfaceResult& f = r.surface;
    if (f.available) {
      s.pop_back(); // the run's closing brace: the planing numbers go inside
      s += fmt::format(", \"planing\": {{\"keel_wetted_length_m\": {}, \"keel_wetted_length_std_m\": {}, "
                       "\"chine_wetted_length_m\": {}, \"chine_wetted_length_std_m\": {}, \"lambda\": {}, \"lambda_std\": {}, "
                       "\"stagnation_angle_deg\": {}, \"stagnation_keel_x_m\": {}, \"stagnation_chine_x_m\": {}, "
                       "\"stagnation_slope\": {}, \"stagnation_reach_m\": {}, "
                       "\"whisker_spray_area_m2\": {}, \"spray_mass_kg\": {}, \"main_spray_mass_kg\": {}, "
                       "\"whisker_spray_mass_kg\": {}, \"spray_mass_flux_kgps\": {}, \"main_spray_height_m\": {}, "
                       "\"main_spray_reach_m\": {}, \"savitsky_keel_wetted_length_m\": {}, \"savitsky_chine_wetted_length_m\": {}, "
                       "\"savitsky_lambda\": {}, \"savitsky_lk_minus_lc_m\": {}, \"savitsky_stagnation_angle_deg\": {}}}}}",
                       jnum(f.mean.keel), jnum(f.keel.std), jnum(f.mean.chine), jnum(f.chine.std), jnum(f.mean.lambda),
                       jnum(f.lambda.std), jnum(f.mean.stagnation_angle_deg), jnum(f.mean.stagnation_keel_x),
                       jnum(f.mean.stagnation_chine_x), jnum(f.mean.stagnation_slope), jnum(f.mean.stagnation_reach),
                       jnum(f.mean.whisker_area), jnum(f.spray_mass.mean),
                       jnum(f.main_spray_mass), jnum(f.whisker_spray_mass), jnum(f.spray_flux.mean), jnum(f.spray_height),
                       jnum(f.spray_reach), jnum(r.savitsky_keel_length), jnum(r.savitsky_chine_length),
                       jnum(r.savitsky_lambda), jnum(f.savitsky_lk_minus_lc), jnum(f.savitsky_stagnation_angle_deg));
    }
  }
  s += "\n  ],\n  \"convergence\": [";
  for (std::size_t i = 0; i < t.convergence.size(); ++i) {
    const auto& v = t.convergence[i];
    s += fmt::format("{}\n    {{\"speed_mps\": {}, \"quantity\": {}, \"kind\": {}, \"R_G\": {}, \"p_G\": {}, \"C_G\": {}, "
                     "\"delta_RE\": {}, \"U_G\": {}, \"GCI_fine\": {}}}", i ? "," : "", jnum(v.speed), quote(v.quantity),
                     quote(convergence_name(v.g.kind)), jnum(v.g.ratio), jnum(v.g.order), jnum(v.g.correction),
                     jnum(v.g.delta_re), jnum(v.g.uncertainty), jnum(v.g.gci_fine));
  }
  return s + "\n  ]\n}\n";
}

std::string report_markdown(const TowConfig& c, const TowHullModel& hull, const TankLayout& tank, const TowResults& t,
                            const std::vector<std::string>& plots) {
  std::string s = fmt::format("# Towing-tank report: {}\n\nTow file `{}`. Hull: {}.\n\n", c.name, c.file, hull.description);
  s += "## Hull and tank\n\n| quantity | value |\n|---|---|\n";
  s += fmt::format("| L_OA, L_WL, B_WL, widest beam | {:.4g}, {:.4g}, {:.4g}, {:.4g} m |\n", hull.loa, hull.lwl, hull.bwl, hull.max_beam);
  s += fmt::format("| mass, CoG (hull frame) | {:.5g} kg, [{:.4g}, {:.4g}, {:.4g}] m |\n", c.hull.mass, c.hull.cog[0], c.hull.cog[1], c.hull.cog[2]);
  s += fmt::format("| towing point (hull frame) | [{:.4g}, {:.4g}, {:.4g}] m |\n", hull.towing_point[0], hull.towing_point[1], hull.towing_point[2]);
  s += fmt::format("| static draft, trim, wetted surface (mesh) | {:.4g} m, {:.4g} deg, {:.4g} m2 |\n", hull.hydro.draft,
                   hull.hydro.trim / kDeg, hull.hydro.wetted_surface);
  s += fmt::format("| Savitsky beam, deadrise | {:.4g} m, {:.4g} deg ({}) |\n", hull.savitsky_beam, hull.deadrise / kDeg, hull.deadrise_rule);
  s += fmt::format("| tank length x width x depth | {:.4g} x {:.4g} x {:.4g} m, bow {:.4g} m behind the inlet |\n",
                   tank.length, tank.width, tank.depth, tank.bow_x);
  for (const auto& n : tank.notes) s += fmt::format("| note | {} |\n", n);
  s += fmt::format("\nAverages over {:.4g}-{:.4g} s (resistance runs) and {:.4g}-{:.4g} s (hydrostatic test){}.\n",
                   c.time.average_from, c.time.end, c.time.hydrostatic_average_from, c.time.hydrostatic_end,
                   c.hull.mode == HullMode::equilibrium && c.hull.continue_flow
                       ? fmt::format("; the equilibrium search's runs after the first continue the previous run's flow "
                                     "for {:.4g} s each, averaged over their last {:.4g} s", c.time.continued_length,
                                     c.time.continued_length - c.time.continued_average_from)
                       : "");
  s += "\n## SPH hydrostatic test (against the mesh hydrostatics)\n\n"
       "| dp (m) | sinkage (mm) | static trim (deg) | trim offset (deg) | net vertical force (N) | / weight | wetted area (m2) | mesh (m2) | lift: particles / surface pressure (N) |\n"
       "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& h : t.hydrostatic)
    s += fmt::format("| {} | {:.3f} | {:.3f} | {:+.3f} | {:.4g} | {:+.2f} % | {:.4g} | {:.4g} | {:.4g} / {:.4g} |\n", num(h.dp),
                     1000 * h.sinkage.mean, h.trim_deg.mean, h.trim_deg.mean - h.mesh_trim_deg, h.net_force.mean,
                     100 * h.net_force.mean / h.weight, h.wetted_area.mean, h.mesh_wetted_surface, h.pressure_lift.mean,
                     h.surface_lift.mean);
  s += "\nWetted area: the footprint, surface samples on which the fluid carries pressure. Lift from the particles "
       "(the pair forces on the hull's particles) and from the surface pressure (-sum p n dA over the footprint): where "
       "they differ, the particle force is not the pressure at the hull's surface (docs/validation.md).\n";
  s += "\n## Resistance, trim and heave\n\n"
       "| V (m/s) | Fr | dp (m) | R headline (N) | R rig reaction (N) | std | steady | settled at (s) | trim (deg) | trim change (deg) | heave (mm) | R Savitsky (N) | trim Savitsky (deg) | pressure / viscous (N) | wetted (m2) | ITTC-57 (N) |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : t.resistance) {
    if (r.status != "finished") {
      s += fmt::format("| {:.4g} | {:.3f} | {} | run {} | | | | | | | | {:.4g} | {:.3g} | | | |\n", r.run.speed, r.froude_number,
                       num(r.run.dp), r.status.empty() ? "missing" : r.status, r.savitsky_resistance, r.savitsky_trim_deg);
      continue;
    }
    s += fmt::format("| {:.4g} | {:.3f} | {} | {:.4g} | {:.4g} | {:.3g} | {} | {} | {:.3f} | {:+.3f} | {:+.2f} | {:.4g} | {:.3g} | {:.4g} / {:.4g} | {:.4g} | {:.4g} |\n",
                     r.run.speed, r.froude_number, num(r.run.dp), r.reported_resistance, r.resistance.mean, r.resistance.std,
                     r.steady ? "yes" : fmt::format("no ({:+.1f} %)", 100 * r.resistance.drift),
                     r.settled ? fmt::format("{:.2f}", r.settling_time_s)
                               : fmt::format("{:.2f}: NOT SETTLED before the window", r.settling_time_s),
                     r.trim_deg.mean,
                     r.trim_change_deg, 1000 * r.heave_m, r.savitsky_resistance, r.savitsky_trim_deg, r.pressure.mean,
                     r.viscous.mean, r.wetted_area.mean, r.ittc57_friction);
  }
  for (const auto& r : t.resistance)
    if (r.status == "diverged")
      s += fmt::format("\nRun {}: DIVERGED, the hull's CoG went below the tank floor at t = {:.3g} s (its numbers in "
                       "results.csv are kept for the record, not results).\n", r.run.id, r.diverged_at_s);
  for (const auto& r : t.resistance)
    if (r.excluded > 0)
      s += fmt::format("\nRun {}: {} fluid particles dropped by the guard (density outside its limits: spray torn in "
                       "tension; guard.density_outside_limits).\n", r.run.id, num(r.excluded));
  s += friction_section(t);
  s += captive_section(c, hull, t);
  s += "\n## Wetted surface and spray (from the snapshots of the averaging window)\n\n"
       "| V (m/s) | dp (m) | L_K (m) | L_C (m) | lambda | Savitsky lambda | L_K - L_C | Savitsky at this trim | "
       "stagnation angle (deg) | Savitsky at this trim | whisker spray area (m2) | spray mass flux (kg/s) |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : t.resistance) {
    const SurfaceResult& f = r.surface;
    if (!f.available) {
      if (r.status == "finished")
        s += fmt::format("| {:.4g} | {} | {} | | | | | | | | | |\n", r.run.speed, num(r.run.dp), f.note);
      continue;
    }
    s += fmt::format("| {:.4g} | {} | {:.4g} | {:.4g} | {:.3g} | {:.3g} | {:.4g} | {:.4g} | {:.3g} | {:.3g} | {:.3g} | {:.3g} |\n",
                     r.run.speed, num(r.run.dp), f.mean.keel, f.mean.chine, f.mean.lambda, r.savitsky_lambda,
                     f.mean.keel - f.mean.chine, f.savitsky_lk_minus_lc, f.mean.stagnation_angle_deg,
                     f.savitsky_stagnation_angle_deg, f.mean.whisker_area, f.spray_flux.mean);
  }
  s += "\nL_K, L_C: keel and chine wetted lengths forward of the transom (the chine's where the stagnation line meets it); "
       "lambda = (L_K + L_C) / 2b. Savitsky's L_K - L_C = b tan(beta) / (pi tan(tau)) and stagnation angle "
       "atan(pi tan(tau) / (2 tan(beta))) at the run's own trim; his lambda at his own trim. "
       "Maps: runs/<id>/hull_surface.csv, stagnation.csv, spray.csv, planing.csv.\n";
  s += "\nR headline: by the tow's resistance model (next section). R rig reaction: the rig's horizontal reaction, drag positive (std, steady: its window statistics). Trim: the hull's keel line to the calm water, bow up positive; "
       "trim change and heave (CoG, positive up) relative to the SPH hydrostatic test at the same dp (seed section 5.1). "
       "Steady: the mean resistance of the window's two halves differs by at most 2 %. Settled at: when 0.25 s block "
       "means of resistance, trim and heave came and stayed within 5 %, 0.2 deg and 0.2 dp of the window's second-half "
       "means; a run settled after the window's start averages part of its transient (lengthen time.end and "
       "average_from).\n";
  if (!t.resistance.empty())
    s += fmt::format("\nStart: each run starts from {} (time.start_attitude), held {:.3g} s and released over {:.3g} s.\n",
                     c.time.start_attitude == StartAttitude::savitsky
                         ? "Savitsky's running trim and wetted keel length at its speed where his method applies, the "
                           "static float elsewhere (each run's case.yaml says which)"
                         : "the static float",
                     c.time.hold, c.time.release_ramp);
  if (!t.convergence.empty()) {
    s += "\n## Grid convergence (ITTC 7.5-03-01-01; Roache's GCI)\n\n"
         "| V (m/s) | quantity | kind | R_G | p_G | C_G | delta_RE | U_G | U_G (% S1) | GCI fine (%) |\n|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& v : t.convergence)
      s += fmt::format("| {:.4g} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", v.speed, v.quantity,
                       convergence_name(v.g.kind), num(v.g.ratio), num(v.g.order), num(v.g.correction), num(v.g.delta_re),
                       num(v.g.uncertainty), num(100 * v.g.uncertainty / std::fabs(v.g.s1)), num(100 * v.g.gci_fine));
  }
  if (!plots.empty()) {
    s += "\n## Plots\n\n";
    for (const auto& p : plots) s += fmt::format("![{}]({})\n\n", p, p);
  }
  return s;
}

} // namespace froude
