#pragma once
// Floating rigid bodies in the SPH step (seed eqs. 11-14): each body's fluid force and moment
// about its CoG summed over its particles' accelerations from the fluid, the bodies advanced by
// the multibody layer with the fluid's staging, and the body particles moved rigidly with them.
// Bodies with an imposed velocity move kinematically (their forces are still measured).
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "froude/bodies/body_integrator.hpp"
#include "froude/particles/particle_store.hpp"
#include "froude/particles/rigid_motion.hpp"

namespace froude {

// A point of a body's surface (position relative to the CoG in body axes, i.e. world axes at
// t = 0), its outward unit normal (body axes) and the area it stands for: the wetted footprint and
// the surface pressure integral are summed over these (body_loads.hpp).
struct SurfaceSample {
  double l[3] = {0, 0, 0};
  double n[3] = {0, 0, 0};
  double area = 0;
};

struct FloatingBodySpec {
  bodies::RigidBodySpec body;         // the whole body, also where a mirror plane cuts it
  std::vector<SurfaceSample> surface; // 3-D bodies: samples at most dp/2 apart; empty in 2-D
  // Normal axes of the mirror planes that cut the body through its CoG: its particles and surface
  // samples are the part inside the domain, and the loads on that part are completed by symmetry.
  std::vector<int> mirror_axes;
  bool imposed = false;            // moves at the imposed velocity, whatever the forces
  double imposed_velocity[3] = {0, 0, 0};
  // Or a velocity history: linear between the samples, held before the first and after the last.
  std::vector<double> motion_t;
  std::vector<std::array<double, 3>> motion_v;
  std::array<double, 3> velocity_at(double t) const;
  // Displacement over [t0, t1] (exact for the piecewise-linear history).
  std::array<double, 3> displacement(double t0, double t1) const;
};

// A linear spring-damper between a point of a body and a world anchor or a point of another body
// (points given at t = 0): force k (L - L0) + c dL/dt along the line between them.
struct SpringSpec {
  std::string name;
  int body = 0;
  double point[3] = {0, 0, 0};
  int other = -1;                   // body index, -1 = the world
  double anchor[3] = {0, 0, 0};
  double stiffness = 0, damping = 0; // N/m, N s/m (2-D: per metre of span)
  double rest_length = -1;           // < 0: the length at t = 0
};

// The load on a whole symmetric body from the load on its part on one side of a mirror plane
// with normal axis a (through the reference point): the force along a and the moments about the
// other two axes cancel with the mirror half's, the rest doubles. Applied once per plane.
inline void complete_by_symmetry(double f[3], double m[3], const std::vector<int>& axes) {
  for (int a : axes)
    for (int k = 0; k < 3; ++k) {
      if (f) f[k] = k == a ? 0.0 : 2.0 * f[k];
      if (m) m[k] = k == a ? 2.0 * m[k] : 0.0;
    }
}

// The mirror planes that cut a body through its CoG as BodyLoadFrame's bit mask.
inline std::uint8_t mirror_mask(const std::vector<int>& axes) {
  std::uint8_t m = 0;
  for (int a : axes) m = std::uint8_t(m | 1u << a);
  return m;
}

// A body particle on the mirror plane that cuts its body (l: its position relative to the CoG,
// which is on the plane) is the one particle there of the whole body, not one of a mirror pair:
// it counts half in the loads that complete_by_symmetry then doubles.
inline double mirror_weight(const std::vector<int>& axes, const double l[3]) {
  return mirror_weight_of(mirror_mask(axes), l);
}

struct BodySystemSpec {
  std::vector<FloatingBodySpec> bodies;
  std::vector<bodies::JointSpec> joints; // one per dynamic body (implicit free or dofs joints included); children index `bodies`
  std::vector<bool> joint_reported;      // per joint: named in the case (written to joints/NAME.csv)
  std::vector<SpringSpec> springs;
  double hold = 0, ramp = 0;             // start-up hold and release ramp (s)
  double output_interval = 0;            // bodies/ and joints/ CSV rows (s); 0 = every step
};

// Every rank's cell loads in (cell, body) order (a partitioned run's; null: this rank's alone).
using CellLoadGather = std::function<std::vector<BodyCellLoad>(std::vector<BodyCellLoad>)>;

class FloatingBodies {
public:
  FloatingBodies(const BodySystemSpec& spec, int dim, const float gravity[3], double particle_mass);

  std::size_t size() const { return spec_.bodies.size(); }
  const BodySystemSpec& spec() const { return spec_; }
  // A fresh run: each body particle's position relative to its body's CoG (body axes = world at t = 0).
  void attach(ParticleStore& s) const;
  // Puts every body particle where its body is, moving with it (the store before a backend takes it).
  void place(ParticleStore& s) const;

  // The step, fed with this rank's fluid loads on the bodies' particles (the backend's
  // body_cell_loads for load_frames(), from the force pass at t for the predictor and a full step,
  // at t + dt/2 for the corrector). Each leaves the bodies where the particles must go next
  // (poses(), for the backend's move_bodies). Symplectic: predictor and corrector; Verlet: full_step.
  void predictor(double t, double dt, std::vector<BodyCellLoad> loads);
  void corrector(double t, double dt, std::vector<BodyCellLoad> loads);
  void full_step(double t, double dt, std::vector<BodyCellLoad> loads);
  std::vector<BodyLoadFrame> load_frames() const;
  std::vector<RigidPose> poses() const;
  void set_gather(CellLoadGather g) { gather_ = std::move(g); }

  bodies::BodyState state(std::size_t b) const;
  // The body's mean acceleration over the last step, (v(t + dt) - v(t)) / dt, of its CoG and of
  // its rotation (world axes; zero before the first step). Checkpointed with the state.
  struct Acceleration {
    std::array<double, 3> linear{0, 0, 0}, angular{0, 0, 0};
  };
  const Acceleration& acceleration(std::size_t b) const { return accel_[b]; }
  const bodies::Wrench& fluid_wrench(std::size_t b) const { return fluid_[b]; } // of the last force pass
  std::vector<bodies::Wrench> reactions() const; // per joint, of the last force pass

  // Checkpoint: the generalised coordinates and velocities, the imposed bodies' positions and the
  // bodies' last accelerations (a state without them, an older checkpoint's, restores them as 0).
  std::vector<double> saved_state() const;
  void restore_state(const std::vector<double>& q, double time);

private:
  void measure(std::vector<BodyCellLoad> parts);
  std::vector<bodies::Wrench> dynamic_wrenches() const;
  void add_spring_wrenches(std::vector<bodies::Wrench>& per_body) const;
  void advance_imposed(double t0, double t1); // imposed bodies from imposed_x_ at t0 to t1
  void start_step();                          // the start-of-step velocities, for accel_
  void end_step(double dt);                   // accel_ from them

  BodySystemSpec spec_;
  int dim_;
  double mass_; // of one body particle
  std::vector<int> dynamic_index_; // per body: index in the multibody system, -1 = imposed
  std::unique_ptr<bodies::BodyIntegrator> integrator_;
  std::vector<std::array<double, 3>> imposed_x_, imposed_x0_; // CoG of imposed bodies (now, start of step)
  double imposed_t_ = 0;                                       // the time imposed_x_ belongs to
  std::vector<bodies::Wrench> fluid_;
  std::vector<bodies::BodyState> start_;      // per body, at the start of the step
  std::vector<Acceleration> accel_;
  // Springs' end points in their bodies' axes relative to the CoG (or world points), and rest lengths.
  std::vector<std::array<double, 3>> spring_a_, spring_b_;
  std::vector<double> spring_rest_;
  CellLoadGather gather_;
};

} // namespace froude
