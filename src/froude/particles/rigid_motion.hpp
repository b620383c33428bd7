#pragma once
// A floating body's particles in the step: where a body particle is and how fast it moves for its
// body's pose (seed eq. 14), and the fluid load it carries to its body (seed eqs. 11-13). Written
// once as FROUDE_HD functions, so the CPU backend and the device engine move and measure body
// particles with the same lines, and the per-body numbers are all that crosses to the host.
#include <cmath>
#include <cstdint>

#include "froude/sph/host_device.hpp"

namespace froude {

// A body's pose and motion (world axes): rotation from body axes, CoG, its velocity and the
// angular velocity.
struct RigidPose {
  double R[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  double x[3] = {0, 0, 0}, v[3] = {0, 0, 0}, w[3] = {0, 0, 0};
};

// What a body's load sum needs of it: the point the moments are taken about (its CoG now), the
// mass of one of its particles, and the normal axes of the mirror planes through its CoG (bit a
// for axis a: a particle on such a plane is the one particle there of the whole body).
struct BodyLoadFrame {
  double ref[3] = {0, 0, 0};
  double particle_mass = 0;
  std::uint8_t mirror_axes = 0;
};

// The fluid load on the particles of one body that one cell holds (its cell at the last wall
// sort): a body's load is the sum of these in (cell, body) order, so a partitioned run, whose
// ranks each hold whole cells, gathers them and adds them as one rank does.
struct BodyCellLoad {
  std::uint32_t cell = 0;
  std::uint32_t body = 0; // index into the bodies (the store's body mark less 1)
  double f[3] = {0, 0, 0}, m[3] = {0, 0, 0};
};

// A body particle at l (body axes, relative to the CoG): its world position and velocity.
FROUDE_HD void rigid_point(const RigidPose& b, const double l[3], bool two_d, double p[3], float v[3]) {
  double r[3];
  for (int a = 0; a < 3; ++a) r[a] = b.R[a][0] * l[0] + b.R[a][1] * l[1] + b.R[a][2] * l[2];
  p[0] = b.x[0] + r[0];
  p[1] = two_d ? 0.0 : b.x[1] + r[1];
  p[2] = b.x[2] + r[2];
  v[0] = float(b.v[0] + b.w[1] * r[2] - b.w[2] * r[1]);
  v[1] = two_d ? 0.f : float(b.v[1] + b.w[2] * r[0] - b.w[0] * r[2]);
  v[2] = float(b.v[2] + b.w[0] * r[1] - b.w[1] * r[0]);
}

// The weight of a body particle in its body's loads: a particle on a mirror plane through the CoG
// counts half (the load on the half body is then completed by symmetry, which doubles it).
FROUDE_HD double mirror_weight_of(std::uint8_t mirror_axes, const double l[3]) {
  for (int a = 0; a < 3; ++a)
    if ((mirror_axes >> a & 1u) && std::fabs(l[a]) < 1e-9) return 0.5;
  return 1.0;
}

// Adds a body particle's load to its (cell, body) sum: force m a (a: the fluid's acceleration of
// the particle, gravity not included) and its moment about the frame's reference point.
FROUDE_HD void add_particle_load(const BodyLoadFrame& f, const double l[3], const double p[3], float ax, float ay,
                                 float az, double force[3], double moment[3]) {
  const double m = f.particle_mass * mirror_weight_of(f.mirror_axes, l);
  const double q[3] = {m * ax, m * ay, m * az};
  const double r[3] = {p[0] - f.ref[0], p[1] - f.ref[1], p[2] - f.ref[2]};
  for (int a = 0; a < 3; ++a) force[a] += q[a];
  moment[0] += r[1] * q[2] - r[2] * q[1];
  moment[1] += r[2] * q[0] - r[0] * q[2];
  moment[2] += r[0] * q[1] - r[1] * q[0];
}

} // namespace froude
