#pragma once
// Time stepping of the rigid bodies with the fluid's staging: the Symplectic predictor moves them
// to t + dt/2 with the wrench at t (q from the start velocity, v by half a step), the corrector to
// t + dt from the start-of-step state with the wrench at t + dt/2 (v by a full step, q with the
// mean of the start and end velocities); Verlet takes one full step. A start-up hold keeps every
// body still until `hold` seconds, then releases it, its accelerations ramped in linearly over
// `ramp` seconds.
#include <memory>
#include <vector>

#include "froude/bodies/multibody.hpp"

namespace froude::bodies {

class BodyIntegrator {
public:
  BodyIntegrator(std::unique_ptr<Multibody> system, double hold, double ramp);

  Multibody& system() { return *sys_; }
  const Multibody& system() const { return *sys_; }

  void predictor(double t, double dt, const std::vector<Wrench>& w);
  void corrector(double t, double dt, const std::vector<Wrench>& w);
  void full_step(double t, double dt, const std::vector<Wrench>& w); // Verlet

  // Resume: the saved generalised state.
  void restore(const std::vector<double>& q, const std::vector<double>& v);

private:
  // Fraction of the accelerations applied at time t (0 while held).
  double release(double t) const;
  std::vector<double> accelerations(double t, const std::vector<Wrench>& w);
  void advance(const std::vector<double>& v0, const std::vector<double>& a, double dt);

  std::unique_ptr<Multibody> sys_;
  double hold_, ramp_;
  std::vector<double> q0_, v0_;
};

} // namespace froude::bodies
