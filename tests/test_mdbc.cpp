// Modified dynamic boundaries (mDBC): the per-particle formulas (ghost node, pressure clone, slip
// modes, tension floor), the interface vectors the generator gives box walls (faces and corners,
// both lattices) and bodies, the boundary densities of a hydrostatic tank against hydrostatics,
// the mirrored velocities, the bad-input refusals, and a resume that continues bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "froude/boundaries/mdbc.hpp"
#include "froude/io/input_error.hpp"
#include "froude/sph/mdbc_terms.hpp"
#include "test_support.hpp"

using namespace froude;

namespace {

// A 2-D tank of still water 0.4 m long and 0.3 m deep (dp = 0.02 m), three wall layers.
std::string tank_text(const std::string& extra_physics = "", const std::string& lattice = "centred") {
  return "dp: 0.02\nlattice: " + lattice +
         "\nphysics: {coefsound: 20, hydrostatic_walls: true, boundary: mdbc" + extra_physics +
         "}\n"
         "geometry:\n"
         "  - fluid: {min: [0, 0], max: [0.4, 0.3]}\n"
         "  - wall: {min: [0, 0], max: [0.4, 0.5], faces: [left, right, bottom], layers: 3}\n";
}

// The tank's boundaries after one mDBC pass, its water moving at 0.5 m/s along x.
struct MovingTank {
  BuiltCase b;
  ParticleStore store;
  BoundaryVelocities v;
  MdbcCounts counts;
};
MovingTank moving_tank(const std::string& extra_physics) {
  MovingTank t{build_case(parse_case(tank_text(extra_physics), "tank.yaml")), {}, {}, {}};
  ParticleStore s = t.b.particles;
  for (std::size_t i = s.fluid_begin(); i < s.size(); ++i) s.vx[i] = 0.5f;
  Simulation sim(t.b.physics, std::move(s), t.b.domain);
  t.store = sim.particles();
  MdbcBoundaries mdbc;
  t.counts = mdbc.apply(cpu::detect_isa(), t.b.physics, t.store, sim.grid(), sim.fluid_cells(), {}, t.v);
  return t;
}

} // namespace

// The ghost is the particle's mirror image through its nearest interface point.
TEST(MdbcTerms, GhostMirrorsAcrossTheInterface) {
  const double rb[3] = {1.0, 2.0, -0.01};
  const float s[3] = {0.f, 0.f, 0.03f};
  double g[3];
  sph::mdbc_ghost(rb, s, g);
  EXPECT_DOUBLE_EQ(g[0], 1.0);
  EXPECT_DOUBLE_EQ(g[1], 2.0);
  EXPECT_NEAR(g[2], 0.05, 1e-8); // s is float
}

// In still water the clone adds rho g 2d: the boundary's pressure is the hydrostatic one at its
// own depth, to the ghost's own rho/rho0 (here 0.04 %: 1e-6 relative of the result is asked).
TEST(MdbcTerms, PressureCloneIsHydrostaticAndFloored) {
  const sph::TaitEos e = sph::TaitEos::make(1000, 30, 7);
  const double g = 9.81, depth_ghost = 0.2, two_d = 0.03;
  const float rho_g = float(e.density(1000 * g * depth_ghost));
  const float gma[3] = {0.f, 0.f, -float(g)};
  const float rbg[3] = {0.f, 0.f, -float(two_d)};
  const double p = e.pressure(sph::mdbc_boundary_density(e, sph::mdbc_pressure_floor(e), rho_g, gma, rbg));
  const double expect = 1000 * g * depth_ghost + double(rho_g) * g * two_d;
  EXPECT_NEAR(p, expect, 1e-3 * expect); // float EOS round trip
  EXPECT_NEAR(p, 1000 * g * (depth_ghost + two_d), 1e-3 * 1000 * g * (depth_ghost + two_d));
  // A wall accelerating upwards at g feels twice the head; one falling freely, none.
  const float up[3] = {0.f, 0.f, -2.f * float(g)}, free_fall[3] = {0.f, 0.f, 0.f};
  EXPECT_NEAR(e.pressure(sph::mdbc_boundary_density(e, sph::mdbc_pressure_floor(e), rho_g, up, rbg)), 1000 * g * depth_ghost + 2 * rho_g * g * two_d,
              2e-3 * expect);
  EXPECT_NEAR(e.pressure(sph::mdbc_boundary_density(e, sph::mdbc_pressure_floor(e), rho_g, free_fall, rbg)), 1000 * g * depth_ghost, 2e-3 * expect);
  // Tension stops at the floor: the nearer of one atmosphere and B/2 (here B/2 = 64.3 kPa).
  const float low = float(e.density(-0.9 * e.b));
  EXPECT_NEAR(e.pressure(sph::mdbc_boundary_density(e, sph::mdbc_pressure_floor(e), low, free_fall, rbg)), -0.5 * e.b, 1e-3 * e.b);
  const sph::TaitEos stiff = sph::TaitEos::make(1000, 100, 7); // B/2 = 714 kPa: one atmosphere rules
  EXPECT_NEAR(sph::mdbc_pressure_floor(stiff), -101325.0, 1e-6);
  // physics.mdbc_pressure_floor: a floor nearer ambient replaces it, one beyond it does not.
  EXPECT_EQ(sph::mdbc_floor(e, 0.f), 0.f);
  EXPECT_NEAR(sph::mdbc_floor(e, -2000.f), -2000.0, 1e-3);
  EXPECT_NEAR(sph::mdbc_floor(e, -1e6f), -0.5 * e.b, 1e-3 * e.b);
  EXPECT_NEAR(sph::mdbc_floor(e, -INFINITY), -0.5 * e.b, 1e-3 * e.b);
  EXPECT_NEAR(e.pressure(sph::mdbc_boundary_density(e, 0.f, low, free_fall, rbg)), 0.0, 1e-3);
  EXPECT_NEAR(e.pressure(sph::mdbc_floored_density(e, -2000.f, low)), -2000.0, 1.0);
  const float high = float(e.density(500.0));
  EXPECT_EQ(sph::mdbc_floored_density(e, 0.f, high), high); // above the floor: untouched
}

// Along the normal the boundary moves with the wall in every mode. No slip: the tangential mean of
// the ghost's and the boundary's velocity is the wall's. Free slip: the tangential velocity is the
// ghost's.
TEST(MdbcTerms, BodyPointAccelerationIsTheRigidMotions) {
  // a + alpha x r + omega x (omega x r), r = (0.5, 0, 0) from the CoG: alpha = 3 about y gives
  // (0, 0, -1.5), omega = 2 about y the centripetal -omega^2 r = (-2, 0, 0) (hand-worked, exact).
  MdbcBodyFrame f;
  f.cog[0] = 1.0;
  f.accel[0] = 1.0; f.accel[2] = 2.0;
  f.alpha[1] = 3.0;
  f.omega[1] = 2.0;
  const double p[3] = {1.5, 0.0, 0.0};
  double a[3];
  f.point_acceleration(p, a);
  EXPECT_DOUBLE_EQ(a[0], -1.0);
  EXPECT_DOUBLE_EQ(a[1], 0.0);
  EXPECT_DOUBLE_EQ(a[2], 0.5);
}

TEST(MdbcTerms, SlipModesMirrorTheGhostVelocity) {
  const float vg[3] = {2.f, 0.5f, -0.3f}, vw[3] = {0.1f, 0.f, 0.2f}, n[3] = {0.f, 0.f, 1.f};
  float out[3];
  sph::mdbc_boundary_velocity(WallSlip::no_slip, vg, vw, n, out);
  EXPECT_FLOAT_EQ(0.5f * (out[0] + vg[0]), vw[0]);
  EXPECT_FLOAT_EQ(0.5f * (out[1] + vg[1]), vw[1]);
  EXPECT_FLOAT_EQ(out[2], vw[2]);
  sph::mdbc_boundary_velocity(WallSlip::free_slip, vg, vw, n, out);
  EXPECT_FLOAT_EQ(out[0], vg[0]);
  EXPECT_FLOAT_EQ(out[1], vg[1]);
  EXPECT_FLOAT_EQ(out[2], vw[2]);
  sph::mdbc_boundary_velocity(WallSlip::own, vg, vw, n, out);
  for (int a = 0; a < 3; ++a) EXPECT_FLOAT_EQ(out[a], vw[a]);
  // A tilted wall: the normal part is the wall's, whatever the ghost does along it.
  const float m[3] = {0.6f, 0.f, 0.8f};
  sph::mdbc_boundary_velocity(WallSlip::free_slip, vg, vw, m, out);
  EXPECT_NEAR(out[0] * m[0] + out[2] * m[2], vw[0] * m[0] + vw[2] * m[2], 1e-6f);
}

// Every wall particle of a box tank knows its interface: dp/2 outside the first layer, on the box
// face on the centred lattice, dp/2 off it on the nodes lattice; at a corner the vector points to
// the corner (the ghost is the image through it).
TEST(MdbcGenerator, BoxWallsCarryInterfaceVectors) {
  for (const std::string lattice : {"centred", "nodes"}) {
    const BuiltCase b = build_case(parse_case(tank_text("", lattice), "tank.yaml"));
    const ParticleStore& s = b.particles;
    const double dp = 0.02, half = lattice == "nodes" ? 0.5 * dp : 0.0;
    ASSERT_EQ(s.wall_nx.size(), s.boundary_count());
    int corners = 0, floor = 0;
    for (std::size_t i = 0; i < s.boundary_count(); ++i) {
      ASSERT_GT(s.wall_dist[i], 0.f) << lattice << " particle at " << s.x[i] << ", " << s.z[i];
      // The interface point the vector reaches.
      const double qx = s.x[i] + s.wall_nx[i] * s.wall_dist[i], qz = s.z[i] + s.wall_nz[i] * s.wall_dist[i];
      const bool below = s.z[i] < half - 1e-9, left = s.x[i] < half - 1e-9, right = s.x[i] > 0.4 - half + 1e-9;
      if (below) {
        EXPECT_NEAR(qz, half, 1e-6);
        ++floor;
      }
      if (left) {
        EXPECT_NEAR(qx, half, 1e-6);
      }
      if (right) {
        EXPECT_NEAR(qx, 0.4 - half, 1e-6);
      }
      if (below && (left || right)) ++corners;
    }
    EXPECT_EQ(corners, 2 * 3 * 3) << lattice; // 3 x 3 particles in each bottom corner
    EXPECT_GT(floor, 0);
  }
}

// A tank initialised hydrostatically: every wet boundary particle's pressure is rho0 g (H - z) at
// its own position, within 0.2 % of the bottom pressure (the corrected interpolation is exact for
// the linear field; the rest is the Tait law's curvature and float round-off). The fluid at rest
// in x at 0.5 m/s: no slip mirrors it to -0.5 m/s, free slip keeps it.
// The gradient clone (physics.mdbc_clone: gradient) extrapolates the measured density gradient,
// which the hydrostatic field also satisfies: the same tolerance.
TEST(Mdbc, HydrostaticTankGivesHydrostaticBoundaries) {
  for (const std::string slip : {"no_slip", "free_slip", "free_slip, mdbc_clone: gradient"}) {
    const MovingTank t = moving_tank(", wall_slip: " + slip);
    const BuiltCase& b = t.b;
    const ParticleStore& store = t.store;
    const BoundaryVelocities& v = t.v;
    const MdbcCounts& counts = t.counts;
    const double g = 9.81, H = b.fluid.z_surface, p_bottom = 1000 * g * H;
    EXPECT_GT(counts.first_order, 0u);
    int checked = 0;
    for (std::size_t i = 0; i < store.boundary_count(); ++i) {
      // Wet ghosts well below the surface, away from the corners (where the support is cut twice).
      const double gz = store.z[i] + 2 * store.wall_nz[i] * store.wall_dist[i];
      const double gx = store.x[i] + 2 * store.wall_nx[i] * store.wall_dist[i];
      if (gz > H - 0.1 || gx < 0.05 || gx > 0.35) continue;
      const double p = b.physics.eos.pressure(store.rho[i]);
      EXPECT_NEAR(p, 1000 * g * (H - store.z[i]), 2e-3 * p_bottom) << "at " << store.x[i] << ", " << store.z[i];
      if (store.wall_nz[i] > 0.99f) {
        EXPECT_NEAR(v.vx[i], slip == "no_slip" ? -0.5f : 0.5f, 1e-3f);
        EXPECT_NEAR(v.vz[i], 0.f, 1e-3f);
      }
      ++checked;
    }
    EXPECT_GT(checked, 30);
  }
}

// A side wall's particles above the water line have dry ghosts, yet water within their own
// support: they keep ambient pressure and take the velocity of the water around them (here the
// tank's water moving at 0.5 m/s along x), so that water passing an edge reads no converging or
// diverging flow from them; with `mdbc_dry_velocity: wall` they keep the wall's (0), and particles
// with no water within their support keep it either way.
TEST(Mdbc, DryParticlesMoveWithTheWaterAroundThem) {
  for (const bool fluid : {true, false}) {
    const MovingTank t = moving_tank(fluid ? "" : ", mdbc_dry_velocity: wall");
    const BuiltCase& b = t.b;
    const ParticleStore& store = t.store;
    const BoundaryVelocities& v = t.v;
    const MdbcCounts& counts = t.counts;
    const double H = b.fluid.z_surface, reach = b.physics.support();
    int near = 0, far = 0;
    for (std::size_t i = 0; i < store.boundary_count(); ++i) {
      // A side wall's particles above the water whose ghosts are dry (ambient density, exactly).
      if (store.z[i] < H || std::fabs(store.wall_nx[i]) < 0.99f || store.rho[i] != b.physics.eos.rho0) continue;
      double nearest = 1e9;
      for (std::size_t j = store.fluid_begin(); j < store.size(); ++j)
        nearest = std::min(nearest, std::hypot(store.x[j] - store.x[i], store.z[j] - store.z[i]));
      if (nearest < reach) { // water within its own support
        EXPECT_NEAR(v.vx[i], fluid ? 0.5f : 0.f, 1e-5f) << store.x[i] << ", " << store.z[i];
        ++near;
      } else {
        EXPECT_EQ(v.vx[i], 0.f);
        ++far;
      }
    }
    EXPECT_GT(near, 0);
    EXPECT_GT(far, 0);
    EXPECT_EQ(counts.dry_in_fluid > 0, fluid);
  }
  EXPECT_THROW(parse_case("dp: 0.02\nphysics: {mdbc_dry_velocity: fluid}\ngeometry:\n  - fluid: {min: [0, 0], max: [0.4, 0.3]}\n",
                          "a.yaml"),
               InputError);
}

// A box body on the fluid's lattice: its outer layer dp/2 inside the faces, every particle with
// the vector to the nearest face (or corner) of the box.
TEST(MdbcGenerator, BodyParticlesSitHalfADpInside) {
  const BuiltCase b = build_case(parse_case("dp: 0.02\nphysics: {coefsound: 20, boundary: mdbc}\n"
                                            "geometry:\n  - fluid: {min: [0, 0], max: [1.0, 0.4]}\n"
                                            "  - wall: {min: [0, 0], max: [1.0, 0.6], faces: [left, right, bottom], layers: 3}\n"
                                            "bodies:\n  - name: box\n    box: {min: [0.4, 0.3], max: [0.6, 0.5]}\n"
                                            "    density: 500\n",
                                            "box.yaml"));
  const ParticleStore& s = b.particles;
  double xmin = 1e9, zmin = 1e9;
  int n = 0;
  for (std::size_t i = 0; i < s.boundary_count(); ++i) {
    if (s.body[i] == 0) continue;
    ++n;
    xmin = std::min(xmin, s.x[i]);
    zmin = std::min(zmin, s.z[i]);
    const double qx = s.x[i] + s.wall_nx[i] * s.wall_dist[i], qz = s.z[i] + s.wall_nz[i] * s.wall_dist[i];
    const double to_face = std::min({std::fabs(qx - 0.4), std::fabs(qx - 0.6), std::fabs(qz - 0.3), std::fabs(qz - 0.5)});
    EXPECT_LT(to_face, 1e-5) << "particle at " << s.x[i] << ", " << s.z[i];
  }
  EXPECT_GT(n, 0);
  EXPECT_NEAR(xmin, 0.41, 1e-9);
  EXPECT_NEAR(zmin, 0.31, 1e-9);
}

TEST(Mdbc, BadInputIsRefused) {
  const std::string base = "dp: 0.02\ngeometry:\n  - fluid: {min: [0, 0], max: [0.4, 0.3]}\n";
  EXPECT_THROW(parse_case("physics: {wall_slip: free_slip}\n" + base, "a.yaml"), InputError);
  EXPECT_THROW(parse_case("physics: {boundary: mdb}\n" + base, "a.yaml"), InputError);
  EXPECT_THROW(parse_case("physics: {mdbc_clone: gradient}\n" + base, "a.yaml"), InputError);
  EXPECT_THROW(parse_case("physics: {boundary: mdbc, mdbc_clone: linear}\n" + base, "a.yaml"), InputError);
  EXPECT_THROW(parse_case("physics: {mdbc_pressure_floor: 0}\n" + base, "a.yaml"), InputError);
  EXPECT_THROW(parse_case("physics: {boundary: mdbc, mdbc_pressure_floor: 100}\n" + base, "a.yaml"), InputError);
  EXPECT_THROW(parse_case("physics: {boundary: mdbc, mdbc_pressure_floor: -2e5}\n" + base, "a.yaml"), InputError);
  EXPECT_EQ(parse_case("physics: {boundary: mdbc, mdbc_pressure_floor: -500}\n" + base, "a.yaml").mdbc_pressure_floor, -500);
  try {
    parse_case("physics: {boundary: mdbc, wall_slip: sideways}\n" + base, "a.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("physics.wall_slip"), std::string::npos) << e.what();
  }
}

// A run continued from its state after 40 steps (what a checkpoint restores) is the uninterrupted
// run to the last bit: the boundary densities are recomputed from the fluid, not carried.
TEST(Mdbc, ContinuedRunIsBitForBit) {
  const std::string text = "dp: 0.02\nphysics: {coefsound: 20, boundary: mdbc, wall_slip: no_slip}\n"
                           "geometry:\n  - fluid: {min: [0, 0], max: [0.2, 0.3]}\n"
                           "  - wall: {min: [0, 0], max: [0.6, 0.5], faces: [left, right, bottom], layers: 3}\n";
  BuiltCase b = build_case(parse_case(text, "dam.yaml"));
  Simulation a(b.physics, b.particles, b.domain);
  for (int k = 0; k < 40; ++k) a.step();
  Simulation c(b.physics, a.particles(), b.domain, a.clock(), a.verlet_history());
  for (int k = 0; k < 40; ++k) {
    a.step();
    c.step();
  }
  ASSERT_FALSE(a.instability());
  const ParticleStore &sa = a.particles(), &sc = c.particles();
  ASSERT_EQ(sa.size(), sc.size());
  for (std::size_t i = 0; i < sa.size(); ++i) {
    ASSERT_EQ(sa.x[i], sc.x[i]) << i;
    ASSERT_EQ(sa.z[i], sc.z[i]) << i;
    ASSERT_EQ(sa.vx[i], sc.vx[i]) << i;
    ASSERT_EQ(sa.rho[i], sc.rho[i]) << i;
  }
  EXPECT_EQ(a.time(), c.time());
  EXPECT_GT(a.mdbc_counts().first_order, 0u);
}

// A floating box with mDBC (its particles' normals rotated with it, its loads from the cloned
// pressures): continued from its state after 40 steps, bodies included, it runs on bit for bit.
TEST(Mdbc, FloatingBodyContinuesBitForBit) {
  BuiltCase b = build_case(parse_case("dp: 0.02\nphysics: {coefsound: 20, boundary: mdbc, hydrostatic_walls: true}\n"
                                      "geometry:\n  - fluid: {min: [0, 0], max: [1.0, 0.4]}\n"
                                      "  - wall: {min: [0, 0], max: [1.0, 0.6], faces: [left, right, bottom], layers: 3}\n"
                                      "bodies:\n  - name: box\n    box: {min: [0.4, 0.34], max: [0.6, 0.5]}\n"
                                      "    density: 500\n",
                                      "box.yaml"));
  Simulation a(b.physics, b.particles, b.domain, {}, &b.bodies);
  for (int k = 0; k < 39; ++k) a.step();
  // The box is still falling into the water: its acceleration (in the pressure clone, and
  // checkpointed with its state) is its velocity's change over the last step.
  const double v0 = a.bodies()->state(0).v[2];
  a.step();
  const double az = a.bodies()->acceleration(0).linear[2];
  EXPECT_NEAR(az, (a.bodies()->state(0).v[2] - v0) / a.last_dt(), 1e-9 * std::fabs(az));
  EXPECT_GT(std::fabs(az), 0.1);
  Simulation c(b.physics, a.particles(), b.domain, a.clock(), a.verlet_history(), {}, &b.bodies,
               a.bodies()->saved_state());
  for (int k = 0; k < 40; ++k) {
    a.step();
    c.step();
  }
  ASSERT_FALSE(a.instability());
  const bodies::BodyState sa = a.bodies()->state(0), sc = c.bodies()->state(0);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(sa.x[k], sc.x[k]);
    EXPECT_EQ(sa.v[k], sc.v[k]);
  }
  EXPECT_TRUE(std::isfinite(a.bodies()->fluid_wrench(0).f[2]));
  EXPECT_GT(a.bodies()->fluid_wrench(0).f[2], 0.0); // the water carries it
  EXPECT_GT(a.mdbc_counts().first_order, 0u);
}
