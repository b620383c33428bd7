// The multibody layer without fluid: signs of the joint reactions (a hanging mass),
// the towing rig's horizontal reaction and moment balance under given forces, a pendulum against
// an independent integration, and torque-free precession conserving angular momentum.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "froude/bodies/body_integrator.hpp"
#include "froude/bodies/multibody.hpp"
#include "froude/particles/particle_store.hpp"
#include "froude/solver/floating_bodies.hpp"

using namespace froude::bodies;

namespace {

const double kGravity[3] = {0, 0, -9.81};
const double kNoGravity[3] = {0, 0, 0};

RigidBodySpec body(double m, std::array<double, 3> cog, std::array<double, 3> inertia_diag) {
  RigidBodySpec b;
  b.name = "hull";
  b.mass = m;
  for (int i = 0; i < 3; ++i) { b.cog[i] = cog[std::size_t(i)]; b.inertia[i][i] = inertia_diag[std::size_t(i)]; }
  return b;
}

JointSpec joint(JointType t, std::array<double, 3> p) {
  JointSpec j;
  j.name = "rig";
  j.type = t;
  for (int i = 0; i < 3; ++i) j.point[i] = p[std::size_t(i)];
  return j;
}

} // namespace

// A mass hanging at rest below a hinge: the hinge pushes it up with m g, no moment about the hinge.
TEST(Multibody, HangingMassReactionSign) {
  auto sys = make_dart_multibody();
  JointSpec j = joint(JointType::hinge, {0, 0, 1});
  j.axis[0] = 0; j.axis[1] = 1; j.axis[2] = 0;
  sys->build(3, {body(3.0, {0, 0, 0.4}, {0.1, 0.1, 0.1})}, {j}, kGravity);
  const auto a = sys->accelerations();
  EXPECT_NEAR(a[0], 0, 1e-12);
  const Wrench r = sys->joint_reaction(0);
  EXPECT_NEAR(r.f[0], 0, 1e-9);
  EXPECT_NEAR(r.f[2], 3.0 * 9.81, 1e-9);
  for (double m : r.m) EXPECT_NEAR(m, 0, 1e-9);
}

// The towing rig (slider along z, hinge about y at the towing point P) with a horizontal force F
// at the CoG, the weight at G and a "buoyancy" m g at B: balanced when
// m g (G_x - B_x) + (G_z - P_z) F = 0. The rig then carries exactly -F horizontally and nothing
// else; off balance, heave and pitch accelerate as the rig's 2 x 2 mass matrix says.
TEST(Multibody, TowingRigReactionAndMomentBalance) {
  const double m = 20, g = 9.81, F = 35.0, Iyy = 1.7;
  const Eigen::Vector3d P(1.0, 0, 0.30), G(0.9, 0, 0.12);
  const auto wrench = [&](double Bx) {
    const Eigen::Vector3d B(Bx, 0, 0.05), lift(0, 0, m * g), tow(F, 0, 0);
    const Eigen::Vector3d mom = (B - G).cross(lift);
    Wrench w;
    for (int i = 0; i < 3; ++i) { w.f[i] = lift[i] + tow[i]; w.m[i] = mom[i]; }
    return w;
  };
  for (int dim : {2, 3}) {
    auto sys = make_dart_multibody();
    JointSpec j = joint(JointType::slider_hinge, {P[0], P[1], P[2]});
    sys->build(dim, {body(m, {G[0], G[1], G[2]}, {1.0, Iyy, 1.0})}, {j}, kGravity);
    const double Bx = G[0] + (G[2] - P[2]) * F / (m * g);
    sys->set_wrench(0, wrench(Bx));
    const auto a = sys->accelerations();
    for (double x : a) EXPECT_NEAR(x, 0, 1e-9) << dim;
    const Wrench r = sys->joint_reaction(0);
    EXPECT_NEAR(r.f[0], -F, 1e-9 * F) << dim;
    EXPECT_NEAR(r.f[2], 0, 1e-9) << dim;
    EXPECT_NEAR(r.m[1], 0, 1e-9) << dim;
    // Off balance by 1 cm: generalised forces (heave 0, pitch dM = -(dB_x) m g) against the rig's
    // mass matrix in (heave z, pitch theta about +y): dG/dtheta = y x (G - P) = (r_z, 0, -r_x).
    sys->set_wrench(0, wrench(Bx + 0.01));
    const auto a2 = sys->accelerations();
    const Eigen::Vector3d rg = G - P;
    Eigen::Matrix2d M;
    M << m, -m * rg[0], -m * rg[0], Iyy + m * rg.squaredNorm();
    const Eigen::Vector2d expect = M.inverse() * Eigen::Vector2d(0, -0.01 * m * g);
    EXPECT_NEAR(a2[0], expect[0], 1e-9) << dim;
    EXPECT_NEAR(a2[1], expect[1], 1e-9) << dim;
  }
}

// A rigid pendulum hinged in air must follow theta'' = -(m g l / I_P) sin(theta): the library and
// our staging against an RK4 integration of that equation with a step 100 times smaller.
TEST(Multibody, PendulumMatchesIndependentIntegration) {
  const double m = 2, l = 0.5, Ic = 0.03, theta0 = 0.6;
  const Eigen::Vector3d P(0, 0, 1);
  const Eigen::Vector3d G = P + l * Eigen::Vector3d(std::sin(theta0), 0, -std::cos(theta0));
  auto sys = make_dart_multibody();
  JointSpec j = joint(JointType::hinge, {P[0], P[1], P[2]});
  j.axis[0] = 0; j.axis[1] = -1; j.axis[2] = 0; // theta positive towards +x
  sys->build(2, {body(m, {G[0], G[1], G[2]}, {Ic, Ic, Ic})}, {j}, kGravity);
  BodyIntegrator bi(std::move(sys), 0, 0);
  const double dt = 1e-4, T = 2.0;
  const std::vector<Wrench> none(1);
  double t = 0;
  for (; t < T - 1e-12; t += dt) {
    bi.predictor(t, dt, none);
    bi.corrector(t, dt, none);
  }
  const BodyState s = bi.system().body(0);
  const double theta_sim = std::atan2(s.x[0] - P[0], P[2] - s.x[2]);
  // RK4 of theta'' = -k sin(theta).
  const double k = m * 9.81 * l / (Ic + m * l * l);
  double th = theta0, om = 0;
  const double h = dt / 100;
  for (long n = 0; n < long(std::llround(T / h)); ++n) {
    const auto f = [&](double a, double w) { return std::array<double, 2>{w, -k * std::sin(a)}; };
    const auto k1 = f(th, om), k2 = f(th + 0.5 * h * k1[0], om + 0.5 * h * k1[1]);
    const auto k3 = f(th + 0.5 * h * k2[0], om + 0.5 * h * k2[1]), k4 = f(th + h * k3[0], om + h * k3[1]);
    th += h / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0]);
    om += h / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1]);
  }
  EXPECT_NEAR(theta_sim, th, 1e-6);
  EXPECT_NEAR(std::hypot(s.x[0] - P[0], s.x[2] - P[2]), l, 1e-12); // on the circle: exact joint coordinates
}

// No gravity, no fluid: a free box spinning about a non-principal axis precesses with constant
// angular momentum in the world frame (within 1e-6 per second at dt = 1e-4 s).
TEST(Multibody, TorqueFreePrecessionConservesAngularMomentum) {
  auto sys = make_dart_multibody();
  RigidBodySpec b = body(4.0, {0.3, -0.2, 0.5}, {0.2, 0.5, 0.9});
  b.omega[0] = 3.0; b.omega[1] = 0.4; b.omega[2] = 1.5;
  JointSpec j;
  j.type = JointType::free;
  sys->build(3, {b}, {j}, kNoGravity);
  BodyIntegrator bi(std::move(sys), 0, 0);
  const Eigen::Matrix3d Ib = Eigen::Vector3d(0.2, 0.5, 0.9).asDiagonal();
  const auto momentum = [&] {
    const BodyState s = bi.system().body(0);
    Eigen::Matrix3d R;
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) R(i, k) = s.R[i][k];
    return Eigen::Vector3d(R * Ib * R.transpose() * Eigen::Vector3d(s.w[0], s.w[1], s.w[2]));
  };
  const Eigen::Vector3d L0 = momentum();
  EXPECT_NEAR(L0[0], 0.6, 1e-12);
  const double dt = 1e-4, T = 3.0;
  const std::vector<Wrench> none(1);
  double worst = 0;
  for (double t = 0; t < T - 1e-12; t += dt) {
    bi.predictor(t, dt, none);
    bi.corrector(t, dt, none);
    worst = std::max(worst, (momentum() - L0).norm() / L0.norm());
  }
  EXPECT_LT(worst / T, 1e-6);
  const BodyState s = bi.system().body(0);
  EXPECT_NEAR(s.x[0], 0.3, 1e-12); // the centre of gravity stays put
  EXPECT_GT(std::fabs(s.w[1] - 0.4), 1e-3); // and the spin axis really moved
}

// Degrees of freedom by axis: a 3-D body free in z only falls straight down; the reaction holds
// everything else.
TEST(Multibody, LockedDegreesOfFreedom) {
  auto sys = make_dart_multibody();
  JointSpec j;
  j.type = JointType::dofs;
  j.translate[0] = j.translate[1] = false;
  j.rotate[0] = j.rotate[1] = j.rotate[2] = false;
  RigidBodySpec b = body(5.0, {0, 0, 1}, {1, 1, 1});
  sys->build(3, {b}, {j}, kGravity);
  Wrench w;
  w.f[0] = 7; w.m[1] = 2;
  sys->set_wrench(0, w);
  const auto a = sys->accelerations();
  ASSERT_EQ(a.size(), 1u);
  EXPECT_NEAR(a[0], -9.81, 1e-9);
  const Wrench r = sys->joint_reaction(0);
  EXPECT_NEAR(r.f[0], -7, 1e-6);
  EXPECT_NEAR(r.m[1], -2, 1e-6);
}

// A spring-damper from a free body to the world, no gravity and no fluid: the undamped body
// oscillates with the period 2 pi sqrt(m / k) about the spring's rest length.
TEST(Multibody, SpringPeriodInAir) {
  froude::BodySystemSpec spec;
  froude::FloatingBodySpec b;
  b.body = body(2.0, {1.0, 0, 0.5}, {0.1, 0.1, 0.1});
  spec.bodies.push_back(b);
  JointSpec j;
  j.type = JointType::dofs;
  j.translate[1] = j.translate[2] = false;
  j.rotate[0] = j.rotate[1] = j.rotate[2] = false; // along x only
  spec.joints.push_back(j);
  spec.joint_reported.push_back(false);
  froude::SpringSpec s;
  s.body = 0;
  s.point[0] = 1.0; s.point[2] = 0.5;
  s.anchor[0] = 0.0; s.anchor[2] = 0.5;
  s.stiffness = 50;
  s.rest_length = 0.9; // stretched by 0.1 m at t = 0
  spec.springs.push_back(s);
  const float g0[3] = {0, 0, 0};
  froude::FloatingBodies fb(spec, 3, g0, 1.0);
  const double period = 2 * M_PI * std::sqrt(2.0 / 50), dt = 1e-4;
  double t = 0;
  for (; t < period - 1e-12; t += dt) {
    fb.predictor(t, dt, {}); // no fluid: the spring alone
    fb.corrector(t, dt, {});
  }
  EXPECT_NEAR(fb.state(0).x[0], 1.0, 1e-4); // back where it started after one period
  EXPECT_NEAR(fb.state(0).v[0], 0.0, 2e-3);
}

// An imposed velocity history: linear between samples, held outside them; the displacement is the
// exact integral of that piecewise-linear velocity.
TEST(Multibody, ImposedMotionHistory) {
  froude::FloatingBodySpec f;
  f.imposed = true;
  f.motion_t = {0.0, 1.0, 2.0};
  f.motion_v = {{0, 0, 0}, {2, 0, -1}, {2, 0, -1}};
  EXPECT_DOUBLE_EQ(f.velocity_at(0.5)[0], 1.0);
  EXPECT_DOUBLE_EQ(f.velocity_at(5.0)[2], -1.0);
  const auto d = f.displacement(0.25, 1.5); // ramp 0.25-1: (0.5 + 2) / 2 x 0.75; then 2 x 0.5
  EXPECT_NEAR(d[0], 0.9375 + 1.0, 1e-12);
  EXPECT_NEAR(d[2], -(0.9375 + 1.0) / 2, 1e-12);
}

// Start-up hold and release ramp: still until `hold`, then the accelerations ramp in linearly, so a
// body falling under gravity has v = -g (ramp / 2 + time since the ramp ended).
TEST(Multibody, HoldThenRampedRelease) {
  auto sys = make_dart_multibody();
  JointSpec j;
  j.type = JointType::dofs;
  j.translate[0] = j.translate[1] = false;
  j.rotate[0] = j.rotate[1] = j.rotate[2] = false;
  sys->build(3, {body(1.0, {0, 0, 1}, {1, 1, 1})}, {j}, kGravity);
  BodyIntegrator bi(std::move(sys), 0.1, 0.1);
  const std::vector<Wrench> none(1);
  const double dt = 1e-3;
  double t = 0;
  for (; t < 0.1 - 1e-12; t += dt) { bi.predictor(t, dt, none); bi.corrector(t, dt, none); }
  EXPECT_EQ(bi.system().body(0).x[2], 1.0);
  EXPECT_EQ(bi.system().body(0).v[2], 0.0);
  for (; t < 0.3 - 1e-12; t += dt) { bi.predictor(t, dt, none); bi.corrector(t, dt, none); }
  EXPECT_NEAR(bi.system().body(0).v[2], -9.81 * (0.05 + 0.1), 1e-9);
}
