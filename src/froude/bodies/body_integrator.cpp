#include "froude/bodies/body_integrator.hpp"

#include <algorithm>

namespace froude::bodies {

BodyIntegrator::BodyIntegrator(std::unique_ptr<Multibody> system, double hold, double ramp)
    : sys_(std::move(system)), hold_(hold), ramp_(ramp) {
  if (hold_ > 0) sys_->set_velocities(std::vector<double>(sys_->velocities().size(), 0.0));
}

double BodyIntegrator::release(double t) const {
  if (t < hold_) return 0;
  if (ramp_ <= 0) return 1;
  return std::min(1.0, (t - hold_) / ramp_);
}

std::vector<double> BodyIntegrator::accelerations(double t, const std::vector<Wrench>& w) {
  for (std::size_t b = 0; b < w.size(); ++b) sys_->set_wrench(b, w[b]);
  std::vector<double> a = sys_->accelerations(); // also brings the joint reactions up to date
  const double f = release(t);
  for (double& x : a) x *= f;
  return a;
}

void BodyIntegrator::predictor(double t, double dt, const std::vector<Wrench>& w) {
  q0_ = sys_->positions();
  v0_ = sys_->velocities();
  const std::vector<double> a = accelerations(t, w);
  sys_->integrate_positions(0.5 * dt); // with v0
  std::vector<double> v = v0_;
  for (std::size_t i = 0; i < v.size(); ++i) v[i] += 0.5 * dt * a[i];
  sys_->set_velocities(v);
}

void BodyIntegrator::corrector(double t, double dt, const std::vector<Wrench>& w) {
  const std::vector<double> a = accelerations(t + 0.5 * dt, w);
  sys_->set_positions(q0_);
  advance(v0_, a, dt);
}

void BodyIntegrator::full_step(double t, double dt, const std::vector<Wrench>& w) {
  const std::vector<double> v0 = sys_->velocities();
  advance(v0, accelerations(t, w), dt);
}

// From the current positions with velocities v0: v1 = v0 + dt a, positions moved over dt with the
// mean velocity (second order, as the fluid's Symplectic and Verlet steps), then velocities v1.
void BodyIntegrator::advance(const std::vector<double>& v0, const std::vector<double>& a, double dt) {
  std::vector<double> v1 = v0, mean = v0;
  for (std::size_t i = 0; i < v1.size(); ++i) {
    v1[i] += dt * a[i];
    mean[i] = 0.5 * (v0[i] + v1[i]);
  }
  sys_->set_velocities(mean);
  sys_->integrate_positions(dt);
  sys_->set_velocities(v1);
}

void BodyIntegrator::restore(const std::vector<double>& q, const std::vector<double>& v) {
  sys_->set_positions(q);
  sys_->set_velocities(v);
}

} // namespace froude::bodies
