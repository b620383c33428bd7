// Mirror planes (key `symmetry`). Reference: the full problem built explicitly, every
// particle of the half domain and its mirror twin (position reflected, normal velocity and wall
// normal reversed) in a domain twice as wide with no mirror. A particle of the half must get the
// sums its original gets in the full problem, to float round-off (positions are stored relative
// to a cell corner in float, and the full problem's corners differ: measured at most 5e-7 of each
// field's scale, tolerance 5e-6), for every loop variant, in 2-D (mirror at xmin) and 3-D (ymin,
// and ymax); the floating body cut by the plane gets the whole body's force and moment.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "froude/backends/cpu/cpu_backend.hpp"
#include "froude/gauges/gauges.hpp"
#include "froude/setup/body_builder.hpp"
#include "froude/io/input_error.hpp"
#include "froude/solver/body_loads.hpp"
#include "test_support.hpp"

using namespace froude;

namespace {

// A tank corner by the mirror plane: walls (floor and the far side), fluid, and a floating box
// cut by the plane through its CoG. 3-D: the plane is y = 0 (ymin) or y = 0.2 (ymax, the tank
// then lies below it); 2-D: x = 0 (xmin).
std::string half_tank(int dim, bool at_max, const std::string& physics, bool body = true) {
  const std::string body_2d = body ? R"(bodies:
  - name: box
    box: {min: [-0.08, 0.2], max: [0.08, 0.28]}
    density: 600
    dofs: {translate: [z], rotate: []}
)" : "";
  const std::string body_3d = body ? R"(bodies:
  - name: box
    box: {min: [0.15, -0.075, 0.15], max: [0.3, 0.075, 0.25]}
    density: 600
    dofs: {translate: [x, z], rotate: [y]}
)" : "";
  if (dim == 2)
    return fmt::format(R"(dimensions: 2
dp: 0.02
domain: {{min: [0, -0.1], max: [0.5, 0.5]}}
symmetry: [xmin]
physics: {{{}}}
geometry:
  - wall: {{min: [-0.3, 0], max: [0.4, 0.5], faces: [bottom, right], layers: 3}}
  - fluid: {{min: [-0.3, 0], max: [0.4, 0.24]}}
{})",
                       physics, body_2d);
  const double y0 = at_max ? -0.2 : 0.0, y1 = at_max ? 0.0 : 0.2;
  return fmt::format(R"(dimensions: 3
dp: 0.025
domain: {{min: [0, {0}, -0.1], max: [0.4, {1}, 0.4]}}
symmetry: [{2}]
physics: {{{3}}}
geometry:
  - wall: {{min: [0, -0.2, 0], max: [0.4, 0.2, 0.4], faces: [bottom, left, {4}], layers: 3}}
  - fluid: {{min: [0, -0.2, 0], max: [0.4, 0.2, 0.2]}}
{5})",
                     y0, y1, at_max ? "ymax" : "ymin", physics, at_max ? "front" : "back", body_3d);
}

ParticleRecord record_of(const ParticleStore& s, std::size_t i) {
  ParticleRecord r;
  r.x = s.x[i]; r.y = s.y[i]; r.z = s.z[i];
  r.vx = s.vx[i]; r.vy = s.vy[i]; r.vz = s.vz[i];
  r.rho = s.rho[i];
  r.kind = ParticleKind(s.kind[i]);
  if (!s.wall_nx.empty() && i < s.boundary_count()) {
    r.wall_normal[0] = s.wall_nx[i]; r.wall_normal[1] = s.wall_ny[i]; r.wall_normal[2] = s.wall_nz[i];
    r.wall_dist = s.wall_dist[i];
  }
  if (!s.body.empty() && i < s.boundary_count()) r.body = int(s.body[i]) - 1;
  return r;
}

ParticleRecord mirrored(ParticleRecord r, int a, double plane) {
  double* x[3] = {&r.x, &r.y, &r.z};
  float* v[3] = {&r.vx, &r.vy, &r.vz};
  *x[a] = 2 * plane - *x[a];
  *v[a] = -*v[a];
  r.wall_normal[a] = -r.wall_normal[a];
  return r;
}

// The fluid of the built case jittered (positions by up to 0.3 dp, velocities, densities) so that
// the sums are not those of a lattice; every particle stays on its side of the plane.
void jitter(BuiltCase& b, int a, double plane, bool keep_above) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  ParticleStore& s = b.particles;
  const double dp = b.physics.dp;
  for (std::size_t i = s.boundary_count(); i < s.size(); ++i) {
    double* x[3] = {&s.x[i], &s.y[i], &s.z[i]};
    for (int k = 0; k < 3; ++k)
      if (b.physics.dim == 3 || k != 1) *x[k] += 0.3 * dp * u(rng);
    const double side = *x[a] - plane;
    if ((keep_above && side < 0.05 * dp) || (!keep_above && side > -0.05 * dp)) *x[a] = plane + (keep_above ? 0.05 : -0.05) * dp;
    s.vx[i] = float(0.5 * u(rng)); s.vz[i] = float(0.5 * u(rng));
    if (b.physics.dim == 3) s.vy[i] = float(0.5 * u(rng));
    s.rho[i] *= float(1 + 0.01 * u(rng));
  }
  for (std::size_t i = 0; i < s.boundary_count(); ++i) s.rho[i] *= float(1 + 0.005 * u(rng));
}

struct Sums {
  std::map<std::uint32_t, std::array<float, 4>> by_id; // ax, ay, az, drho
};

Sums pass(Simulation& sim) {
  const std::size_t n = sim.particles().size();
  std::vector<float> ax(n), ay(n), az(n), dr(n);
  dynamic_cast<froude::cpu::CpuBackend&>(sim.backend()).pair_pass(cpu::Isa::generic, {ax.data(), ay.data(), az.data(), dr.data()});
  Sums r;
  for (std::size_t i = 0; i < n; ++i) r.by_id[sim.particles().id[i]] = {ax[i], ay[i], az[i], dr[i]};
  return r;
}

struct Twin {
  BuiltCase half;
  ParticleStore full;
  Domain full_domain;
  BodySystemSpec full_bodies;
  int axis = 0;
  double plane = 0;
  std::size_t nb = 0;       // boundary particles of the half
  std::size_t nb_twins = 0; // their mirror twins in the full problem (those off the plane)
  // The full problem's id of a half particle (its records come first in each range).
  std::uint32_t full_id(std::uint32_t half_id) const {
    return half_id < nb ? half_id : half_id + std::uint32_t(nb_twins);
  }
};

Twin make_twin(const std::string& yaml, int dim, bool at_max) {
  Twin t;
  t.half = build_case(parse_case(yaml, "half.yaml"));
  t.axis = dim == 2 ? 0 : 1;
  const Domain& d = t.half.domain;
  t.plane = at_max ? d.hi[t.axis] : d.lo[t.axis];
  jitter(t.half, t.axis, t.plane, !at_max);
  const ParticleStore& s = t.half.particles;
  t.nb = s.boundary_count();
  std::vector<ParticleRecord> walls, fluid;
  for (std::size_t i = 0; i < t.nb; ++i) walls.push_back(record_of(s, i));
  // A body particle on the plane is its own twin: the whole problem holds it once.
  auto on_plane = [&](std::size_t i) {
    const double x[3] = {s.x[i], s.y[i], s.z[i]};
    return std::fabs(x[t.axis] - t.plane) < 1e-9;
  };
  for (std::size_t i = 0; i < t.nb; ++i)
    if (!on_plane(i)) walls.push_back(mirrored(record_of(s, i), t.axis, t.plane));
  t.nb_twins = walls.size() - t.nb;
  for (std::size_t i = t.nb; i < s.size(); ++i) fluid.push_back(record_of(s, i));
  for (std::size_t i = t.nb; i < s.size(); ++i) fluid.push_back(mirrored(record_of(s, i), t.axis, t.plane));
  t.full = ParticleStore(walls, fluid, !s.wall_nx.empty());
  t.full_domain = d;
  t.full_domain.mirror_lo[t.axis] = t.full_domain.mirror_hi[t.axis] = false;
  if (at_max) t.full_domain.hi[t.axis] = 2 * t.plane - d.lo[t.axis];
  else t.full_domain.lo[t.axis] = 2 * t.plane - d.hi[t.axis];
  t.full_bodies = build_bodies(parse_case(yaml, "half.yaml")); // whole surfaces, no mirror

  return t;
}


struct Variant {
  std::string name, physics;
  bool body = true; // floating bodies take the artificial viscosity and full wall viscosity only
};
void PrintTo(const Variant& v, std::ostream* os) { *os << v.name; }

class MirrorTwin : public ::testing::TestWithParam<std::tuple<int, bool, Variant>> {};

} // namespace

TEST_P(MirrorTwin, HalfSumsEqualTheFullProblems) {
  const auto [dim, at_max, v] = GetParam();
  Twin t = make_twin(half_tank(dim, at_max, v.physics, v.body), dim, at_max);
  const bool bodies = !t.half.bodies.bodies.empty();
  Simulation half(t.half.physics, t.half.particles, t.half.domain, {}, bodies ? &t.half.bodies : nullptr);
  Simulation full(t.half.physics, t.full, t.full_domain, {}, bodies ? &t.full_bodies : nullptr);
  const Sums h = pass(half), f = pass(full);
  // Scales: the largest acceleration and density rate of the full problem.
  float scale[4] = {0, 0, 0, 0};
  for (const auto& [id, s] : f.by_id)
    for (int k = 0; k < 4; ++k) scale[k] = std::max(scale[k], std::fabs(s[std::size_t(k)]));
  const float acc = std::max({scale[0], scale[1], scale[2]});
  ASSERT_GT(acc, 0.f);
  std::size_t near_plane = 0;
  double worst = 0; // the largest difference, relative to its field's scale
  std::map<std::uint32_t, std::size_t> where;
  for (std::size_t i = 0; i < half.particles().size(); ++i) where[half.particles().id[i]] = i;
  for (const auto& [id, s] : h.by_id) {
    const auto& o = f.by_id.at(t.full_id(id));
    const std::size_t wi = where.at(id);
    SCOPED_TRACE(fmt::format("at ({}, {}, {}) kind {} nb {}", half.particles().x[wi], half.particles().y[wi],
                             half.particles().z[wi], int(half.particles().kind[wi]), t.nb));
    for (int k = 0; k < 3; ++k) {
      ASSERT_NEAR(s[std::size_t(k)], o[std::size_t(k)], 5e-6f * acc) << v.name << " particle " << id << " component " << k;
      worst = std::max(worst, double(std::fabs(s[std::size_t(k)] - o[std::size_t(k)]) / acc));
    }
    worst = std::max(worst, double(std::fabs(s[3] - o[3]) / scale[3]));
    ASSERT_NEAR(s[3], o[3], 5e-6f * scale[3]) << v.name << " particle " << id << " density rate";
  }
  const ParticleStore& hs = half.particles();
  const double support = t.half.physics.support();
  for (std::size_t i = 0; i < hs.size(); ++i) {
    const double x[3] = {hs.x[i], hs.y[i], hs.z[i]};
    near_plane += std::fabs(x[t.axis] - t.plane) < support ? 1 : 0;
  }
  EXPECT_GT(near_plane, 50u); // the comparison covered the particles the mirror acts on
  std::printf("[ measured ] %s: largest difference %.2g of the field's scale\n", v.name.c_str(), worst);
  if (!bodies) return;
  // The body: the half's force and moment, completed by symmetry, against the whole body's.
  auto body_wrench = [](const Simulation& sim, const Sums& s, double m0, std::array<double, 6>& w) {
    const ParticleStore& p = sim.particles();
    const FloatingBodySpec& spec = sim.bodies()->spec().bodies[0];
    const double* c = spec.body.cog;
    w = {};
    for (std::size_t i = 0; i < p.boundary_count(); ++i) {
      if (p.body[i] == 0) continue;
      const auto& a = s.by_id.at(p.id[i]);
      const double r[3] = {p.x[i] - c[0], p.y[i] - c[1], p.z[i] - c[2]};
      const double m = m0 * mirror_weight(spec.mirror_axes, r);
      const double fk[3] = {m * a[0], m * a[1], m * a[2]};
      for (int k = 0; k < 3; ++k) w[std::size_t(k)] += fk[k];
      w[3] += r[1] * fk[2] - r[2] * fk[1];
      w[4] += r[2] * fk[0] - r[0] * fk[2];
      w[5] += r[0] * fk[1] - r[1] * fk[0];
    }
  };
  std::array<double, 6> wh{}, wf{};
  const double m = t.half.physics.mass_boundary;
  body_wrench(half, h, m, wh);
  body_wrench(full, f, m, wf);
  complete_by_symmetry(wh.data(), wh.data() + 3, {t.axis});
  const double fs = std::max({std::fabs(wf[0]), std::fabs(wf[1]), std::fabs(wf[2])});
  ASSERT_GT(fs, 0.0);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(wh[std::size_t(k)], wf[std::size_t(k)], 1e-4 * fs) << "force " << k;
  for (int k = 3; k < 6; ++k) EXPECT_NEAR(wh[std::size_t(k)], wf[std::size_t(k)], 1e-4 * fs * 0.15) << "moment " << k - 3;
}

INSTANTIATE_TEST_SUITE_P(
    Variants, MirrorTwin,
    ::testing::Combine(::testing::Values(2, 3), ::testing::Values(false),
                       ::testing::Values(Variant{"artificial_fourtakas", "alpha: 0.05, density_diffusion: fourtakas"},
                                         Variant{"artificial_molteni_walls", "alpha: 0.05, density_diffusion: molteni-colagrossi, "
                                                                             "diffusion_with_walls: true"},
                                         Variant{"laminar_morris", "viscosity: laminar, nu: 1.0e-3, wall_no_slip: morris", false},
                                         Variant{"laminar_dbc_cubic", "kernel: cubic, viscosity: laminar, nu: 1.0e-3, "
                                                                      "wall_no_slip: dbc", false},
                                         Variant{"normal_wall_viscosity", "alpha: 0.05, wall_viscosity: normal", false})),
    [](const auto& param_info) {
      return fmt::format("dim{}_{}", std::get<0>(param_info.param), std::get<2>(param_info.param).name);
    });

INSTANTIATE_TEST_SUITE_P(UpperFace, MirrorTwin,
                         ::testing::Combine(::testing::Values(3), ::testing::Values(true),
                                            ::testing::Values(Variant{"artificial_fourtakas",
                                                                      "alpha: 0.05, density_diffusion: fourtakas"})),
                         [](const auto&) { return std::string("dim3_ymax"); });

// Gauges (Shepard interpolation) and the body's wetted surface and force split near the plane.
TEST(Mirror, GaugesAndBodyLoadsMatchTheFullProblem) {
  Twin t = make_twin(half_tank(3, false, "alpha: 0.05"), 3, false);
  Simulation half(t.half.physics, t.half.particles, t.half.domain, {}, &t.half.bodies);
  Simulation full(t.half.physics, t.full, t.full_domain, {}, &t.full_bodies);
  for (double y : {0.0, 0.01, 0.04}) {
    const double p[3] = {0.1, y, 0.1};
    const PointSample a = sample_point(half, p);
    const PointSample b = sample_point(full, p);
    EXPECT_NEAR(a.fraction, b.fraction, 1e-9 * b.fraction) << "y = " << y;
    EXPECT_NEAR(a.pressure, b.pressure, 1e-6 * std::fabs(b.pressure) + 1e-6) << "y = " << y;
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(a.velocity[k], b.velocity[k], 1e-6) << "y = " << y << " component " << k;
  }
  const BodyLoads lh = body_loads(half, 0), lf = body_loads(full, 0);
  const double fs = std::fabs(lf.pressure[2]);
  ASSERT_GT(fs, 0.0);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(lh.pressure[k], lf.pressure[k], 1e-4 * fs) << k;
    EXPECT_NEAR(lh.viscous[k], lf.viscous[k], 1e-4 * fs) << k;
  }
  EXPECT_EQ(lh.wetted_particles, lf.wetted_particles);
  // The samples of the box's faces are not mirror-symmetric (the diagonals of their triangles):
  // the half's wetted area is within a sample row of the whole (0.0125 m x 0.15 m of 0.06 m^2).
  EXPECT_NEAR(lh.wetted_area, lf.wetted_area, 0.04 * lf.wetted_area);
  EXPECT_NEAR(lh.wetted_length, lf.wetted_length, 0.5 * t.half.physics.dp);
}

// Fluid thrown at the plane is reflected, never lost, and stays in the half domain (both
// integrators: Verlet's previous velocity is reflected too).
class MirrorCrossing : public ::testing::TestWithParam<std::string> {};

TEST_P(MirrorCrossing, NoParticleCrossesThePlane) {
  const std::string yaml = R"(dimensions: 3
dp: 0.02
domain: {min: [-0.1, 0, -0.1], max: [0.4, 0.3, 0.6]}
symmetry: [ymin]
physics: {alpha: 0.05, reference_speed: 2.0, integrator: )" + GetParam() + R"(}
geometry:
  - wall: {min: [0, -0.2, 0], max: [0.3, 0.2, 0.3], faces: [bottom, left, right, back], layers: 3}
  - fluid: {min: [0, 0, 0], max: [0.3, 0.2, 0.12], velocity: [0, -1.5, 0]}
)";
  BuiltCase b = build_case(parse_case(yaml, "jet.yaml"));
  Simulation sim(b.physics, b.particles, b.domain);
  const std::size_t n = sim.particles().size();
  double min_y = 1;
  while (sim.time() < 0.05) {
    sim.step();
    ASSERT_FALSE(sim.instability()) << sim.instability()->what;
    const ParticleStore& s = sim.particles();
    for (std::size_t i = s.boundary_count(); i < s.size(); ++i) min_y = std::min(min_y, s.y[i]);
  }
  EXPECT_EQ(sim.particles().size(), n);
  EXPECT_EQ(sim.excluded(), 0u);
  EXPECT_GE(min_y, 0.0);
  // By symmetry no net flow along y remains at the plane: the fluid there is stopped, not lost.
  double vy = 0;
  std::size_t k = 0;
  const ParticleStore& s = sim.particles();
  for (std::size_t i = s.boundary_count(); i < s.size(); ++i)
    if (s.y[i] < 0.01) { vy += s.vy[i]; ++k; }
  ASSERT_GT(k, 0u);
  EXPECT_LT(std::fabs(vy / double(k)), 0.75); // reversed at the plane: far below the 1.5 m/s thrown at it
}

INSTANTIATE_TEST_SUITE_P(Integrators, MirrorCrossing, ::testing::Values("symplectic", "verlet"));

TEST(Mirror, CaseChecks) {
  const std::string base = half_tank(3, false, "alpha: 0.05");
  auto error_of = [&](const std::vector<std::string>& sets, const std::string& text = "") {
    try {
      build_case(parse_case(text.empty() ? base : text, "half.yaml", sets));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error_of({}), "");
  // The plane between lattice planes, the lattice not.
  EXPECT_NE(error_of({"domain.min=[0, 0.01, -0.1]"}).find("midway between two lattice planes"), std::string::npos);
  EXPECT_NE(error_of({"lattice=nodes"}).find("midway between two lattice planes"), std::string::npos);
  EXPECT_NE(error_of({"symmetry=[zmin]"}).find("faces among xmin, xmax, ymin, ymax"), std::string::npos);
  EXPECT_NE(error_of({"periodic=[y]"}).find("not periodic"), std::string::npos);
  // A body cut by the plane must keep the symmetry.
  EXPECT_NE(error_of({"bodies.0.dofs.translate=[x, y, z]"}).find("no translation along y"), std::string::npos);
  EXPECT_NE(error_of({"bodies.0.dofs.rotate=[x, y]"}).find("no rotation about another axis"), std::string::npos);
  EXPECT_NE(error_of({"bodies.0.cog=[0.22, 0.01, 0.2]"}).find("its CoG is at y"), std::string::npos);
  EXPECT_NE(error_of({"bodies.0.box.min=[0.15, 0, 0.15]"}).find("ends on the mirror plane"), std::string::npos);
  EXPECT_NE(error_of({"output.mirror=true", "symmetry=[]"}).find("output.mirror"), std::string::npos);
}
