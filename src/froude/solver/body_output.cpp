#include "froude/solver/body_output.hpp"

#include <algorithm>
#include <cmath>

namespace froude {

std::vector<std::string> body_columns() {
  return {"time_s", "x_m",    "y_m",    "z_m",    "roll_deg", "pitch_deg", "yaw_deg", "vx_mps", "vy_mps", "vz_mps",
          "wx_radps", "wy_radps", "wz_radps", "fx_N", "fy_N",   "fz_N",     "mx_Nm",     "my_Nm",   "mz_Nm"};
}

std::vector<std::string> joint_columns() { return {"time_s", "fx_N", "fy_N", "fz_N", "mx_Nm", "my_Nm", "mz_Nm"}; }

std::vector<std::string> load_columns() {
  return {"time_s",           "pressure_fx_N",  "pressure_fy_N",   "pressure_fz_N",  "viscous_fx_N",
          "viscous_fy_N",     "viscous_fz_N",   "wetted_particles", "wetted_area_m2", "wetted_length_m",
          "surface_pressure_fx_N", "surface_pressure_fy_N", "surface_pressure_fz_N"};
}

std::vector<double> load_row(double time, const BodyLoads& l) {
  return {time,          l.pressure[0], l.pressure[1], l.pressure[2], l.viscous[0], l.viscous[1], l.viscous[2],
          double(l.wetted_particles), l.wetted_area, l.wetted_length, l.surface_force[0], l.surface_force[1],
          l.surface_force[2]};
}

std::vector<double> body_row(double time, const FloatingBodies& fb, std::size_t b) {
  const bodies::BodyState s = fb.state(b);
  const bodies::Wrench& w = fb.fluid_wrench(b);
  // R = Rz(yaw) Ry(pitch) Rx(roll).
  const double deg = 180 / M_PI;
  const double pitch = std::asin(std::clamp(-s.R[2][0], -1.0, 1.0));
  const double roll = std::atan2(s.R[2][1], s.R[2][2]), yaw = std::atan2(s.R[1][0], s.R[0][0]);
  return {time,   s.x[0], s.x[1], s.x[2], roll * deg, pitch * deg, yaw * deg, s.v[0], s.v[1], s.v[2],
          s.w[0], s.w[1], s.w[2], w.f[0], w.f[1],     w.f[2],      w.m[0],    w.m[1], w.m[2]};
}

std::vector<double> joint_row(double time, const bodies::Wrench& r) {
  return {time, r.f[0], r.f[1], r.f[2], r.m[0], r.m[1], r.m[2]};
}

} // namespace froude
