#include "froude/solver/floating_bodies.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace froude {

using bodies::BodyState;
using bodies::Wrench;

std::array<double, 3> FloatingBodySpec::velocity_at(double t) const {
  if (motion_t.empty()) return {imposed_velocity[0], imposed_velocity[1], imposed_velocity[2]};
  if (t <= motion_t.front()) return motion_v.front();
  if (t >= motion_t.back()) return motion_v.back();
  const std::size_t k = std::size_t(std::upper_bound(motion_t.begin(), motion_t.end(), t) - motion_t.begin());
  const double f = (t - motion_t[k - 1]) / (motion_t[k] - motion_t[k - 1]);
  std::array<double, 3> v{};
  for (std::size_t a = 0; a < 3; ++a) v[a] = motion_v[k - 1][a] + f * (motion_v[k][a] - motion_v[k - 1][a]);
  return v;
}

std::array<double, 3> FloatingBodySpec::displacement(double t0, double t1) const {
  // Trapezoids between the history's samples that fall inside [t0, t1].
  std::vector<double> ts{t0};
  for (double t : motion_t)
    if (t > t0 && t < t1) ts.push_back(t);
  ts.push_back(t1);
  std::array<double, 3> d{};
  for (std::size_t i = 0; i + 1 < ts.size(); ++i) {
    const auto va = velocity_at(ts[i]), vb = velocity_at(ts[i + 1]);
    for (std::size_t a = 0; a < 3; ++a) d[a] += 0.5 * (ts[i + 1] - ts[i]) * (va[a] + vb[a]);
  }
  return d;
}

FloatingBodies::FloatingBodies(const BodySystemSpec& spec, int dim, const float gravity[3], double particle_mass)
    : spec_(spec), dim_(dim), mass_(particle_mass) {
  std::vector<bodies::RigidBodySpec> dynamic;
  dynamic_index_.assign(spec_.bodies.size(), -1);
  imposed_x_.resize(spec_.bodies.size());
  for (std::size_t b = 0; b < spec_.bodies.size(); ++b) {
    const FloatingBodySpec& f = spec_.bodies[b];
    for (int a = 0; a < 3; ++a) imposed_x_[b][std::size_t(a)] = f.body.cog[a];
    if (f.imposed) continue;
    dynamic_index_[b] = int(dynamic.size());
    dynamic.push_back(f.body);
  }
  imposed_x0_ = imposed_x_;
  std::vector<bodies::JointSpec> joints = spec_.joints;
  for (auto& j : joints) {
    j.child = dynamic_index_[std::size_t(j.child)];
    if (j.parent >= 0) j.parent = dynamic_index_[std::size_t(j.parent)];
    if (j.child < 0) throw std::invalid_argument("a body with an imposed motion cannot have a joint");
  }
  const double g[3] = {gravity[0], gravity[1], gravity[2]};
  auto sys = bodies::make_dart_multibody();
  sys->build(dim, dynamic, joints, g);
  integrator_ = std::make_unique<bodies::BodyIntegrator>(std::move(sys), spec_.hold, spec_.ramp);
  fluid_.assign(spec_.bodies.size(), Wrench{});
  accel_.assign(spec_.bodies.size(), Acceleration{});
  for (const SpringSpec& sp : spec_.springs) {
    std::array<double, 3> a{}, b{};
    for (int k = 0; k < 3; ++k) {
      a[std::size_t(k)] = sp.point[k] - spec_.bodies[std::size_t(sp.body)].body.cog[k];
      b[std::size_t(k)] = sp.other >= 0 ? sp.anchor[k] - spec_.bodies[std::size_t(sp.other)].body.cog[k] : sp.anchor[k];
    }
    spring_a_.push_back(a);
    spring_b_.push_back(b);
    const double d[3] = {sp.anchor[0] - sp.point[0], sp.anchor[1] - sp.point[1], sp.anchor[2] - sp.point[2]};
    spring_rest_.push_back(sp.rest_length >= 0 ? sp.rest_length : std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]));
  }
}

// Spring-dampers: world position and velocity of each end, force along the line, moments about
// each body's CoG.
void FloatingBodies::add_spring_wrenches(std::vector<Wrench>& w) const {
  const auto end = [&](int body, const std::array<double, 3>& l, double p[3], double v[3], double r[3]) {
    if (body < 0) {
      for (int k = 0; k < 3; ++k) { p[k] = l[std::size_t(k)]; v[k] = 0; r[k] = 0; }
      return;
    }
    const BodyState s = state(std::size_t(body));
    for (int k = 0; k < 3; ++k) r[k] = s.R[k][0] * l[0] + s.R[k][1] * l[1] + s.R[k][2] * l[2];
    const double wr[3] = {s.w[1] * r[2] - s.w[2] * r[1], s.w[2] * r[0] - s.w[0] * r[2], s.w[0] * r[1] - s.w[1] * r[0]};
    for (int k = 0; k < 3; ++k) { p[k] = s.x[k] + r[k]; v[k] = s.v[k] + wr[k]; }
  };
  const auto apply = [&](int body, const double r[3], const double f[3]) {
    if (body < 0) return;
    Wrench& x = w[std::size_t(body)];
    for (int k = 0; k < 3; ++k) x.f[k] += f[k];
    x.m[0] += r[1] * f[2] - r[2] * f[1];
    x.m[1] += r[2] * f[0] - r[0] * f[2];
    x.m[2] += r[0] * f[1] - r[1] * f[0];
  };
  for (std::size_t n = 0; n < spec_.springs.size(); ++n) {
    const SpringSpec& sp = spec_.springs[n];
    double pa[3], va[3], ra[3], pb[3], vb[3], rb[3];
    end(sp.body, spring_a_[n], pa, va, ra);
    end(sp.other, spring_b_[n], pb, vb, rb);
    const double d[3] = {pb[0] - pa[0], pb[1] - pa[1], pb[2] - pa[2]};
    const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (!(len > 0)) continue;
    const double u[3] = {d[0] / len, d[1] / len, d[2] / len};
    const double rate = (vb[0] - va[0]) * u[0] + (vb[1] - va[1]) * u[1] + (vb[2] - va[2]) * u[2];
    const double t = sp.stiffness * (len - spring_rest_[n]) + sp.damping * rate; // tension pulls the ends together
    const double fa[3] = {t * u[0], t * u[1], t * u[2]}, fb[3] = {-fa[0], -fa[1], -fa[2]};
    apply(sp.body, ra, fa);
    apply(sp.other, rb, fb);
  }
}

BodyState FloatingBodies::state(std::size_t b) const {
  if (dynamic_index_[b] >= 0) return integrator_->system().body(std::size_t(dynamic_index_[b]));
  BodyState s;
  for (int a = 0; a < 3; ++a) {
    s.x[a] = imposed_x_[b][std::size_t(a)];
    s.v[a] = spec_.bodies[b].velocity_at(imposed_t_)[std::size_t(a)];
  }
  return s;
}

void FloatingBodies::attach(ParticleStore& s) const {
  for (std::size_t i = 0; i < s.boundary_count(); ++i) {
    if (s.body[i] == 0) continue;
    const double* c = spec_.bodies[s.body[i] - 1u].body.cog;
    s.body_lx[i] = s.x[i] - c[0];
    s.body_ly[i] = s.y[i] - c[1];
    s.body_lz[i] = s.z[i] - c[2];
  }
}

std::vector<BodyLoadFrame> FloatingBodies::load_frames() const {
  std::vector<BodyLoadFrame> f(size());
  for (std::size_t b = 0; b < size(); ++b) {
    const BodyState st = state(b);
    for (int a = 0; a < 3; ++a) f[b].ref[a] = st.x[a];
    f[b].particle_mass = mass_;
    f[b].mirror_axes = mirror_mask(spec_.bodies[b].mirror_axes);
  }
  return f;
}

// Seed eqs. 11-13: F = sum m_k a_k, M = sum (r_k - R) x m_k a_k over the body's particles
// (rigid_motion.hpp), from the backend's per (cell, body) sums: added in (cell, body) order over
// every rank, so the sum does not depend on how the cells are shared out.
void FloatingBodies::measure(std::vector<BodyCellLoad> parts) {
  std::stable_sort(parts.begin(), parts.end(), [](const BodyCellLoad& a, const BodyCellLoad& b) {
    return a.cell != b.cell ? a.cell < b.cell : a.body < b.body;
  });
  if (gather_) parts = gather_(std::move(parts));
  fluid_.assign(size(), Wrench{});
  for (const BodyCellLoad& p : parts)
    for (int a = 0; a < 3; ++a) { fluid_[p.body].f[a] += p.f[a]; fluid_[p.body].m[a] += p.m[a]; }
  for (std::size_t b = 0; b < size(); ++b) complete_by_symmetry(fluid_[b].f, fluid_[b].m, spec_.bodies[b].mirror_axes);
  if (dim_ == 2)
    for (auto& w : fluid_) { w.f[1] = 0; w.m[0] = 0; w.m[2] = 0; }
}

std::vector<Wrench> FloatingBodies::dynamic_wrenches() const {
  std::vector<Wrench> all = fluid_;
  add_spring_wrenches(all);
  std::vector<Wrench> w(integrator_->system().body_count());
  for (std::size_t b = 0; b < size(); ++b)
    if (dynamic_index_[b] >= 0) w[std::size_t(dynamic_index_[b])] = all[b];
  return w;
}

std::vector<RigidPose> FloatingBodies::poses() const {
  std::vector<RigidPose> p(size());
  for (std::size_t b = 0; b < size(); ++b) {
    const BodyState st = state(b);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) p[b].R[r][c] = st.R[r][c];
      p[b].x[r] = st.x[r]; p[b].v[r] = st.v[r]; p[b].w[r] = st.w[r];
    }
  }
  return p;
}

// Seed eq. 14: every body particle at R + Q l_k, moving at V + Omega x (Q l_k).
void FloatingBodies::place(ParticleStore& s) const {
  const std::vector<RigidPose> pose = poses();
  for (std::size_t i = 0; i < s.boundary_count(); ++i) {
    if (s.body[i] == 0) continue;
    const double l[3] = {s.body_lx[i], s.body_ly[i], s.body_lz[i]};
    double p[3];
    float v[3];
    rigid_point(pose[s.body[i] - 1u], l, dim_ == 2, p, v);
    s.x[i] = p[0]; s.y[i] = p[1]; s.z[i] = p[2];
    s.vx[i] = v[0]; s.vy[i] = v[1]; s.vz[i] = v[2];
  }
}

void FloatingBodies::start_step() {
  start_.resize(size());
  for (std::size_t b = 0; b < size(); ++b) start_[b] = state(b);
}

void FloatingBodies::end_step(double dt) {
  if (start_.size() != size() || !(dt > 0)) return;
  for (std::size_t b = 0; b < size(); ++b) {
    const BodyState now = state(b);
    for (std::size_t a = 0; a < 3; ++a) {
      accel_[b].linear[a] = (now.v[a] - start_[b].v[a]) / dt;
      accel_[b].angular[a] = (now.w[a] - start_[b].w[a]) / dt;
    }
  }
}

void FloatingBodies::predictor(double t, double dt, std::vector<BodyCellLoad> loads) {
  start_step();
  measure(std::move(loads));
  integrator_->predictor(t, dt, dynamic_wrenches());
  imposed_x0_ = imposed_x_;
  advance_imposed(t, t + 0.5 * dt);
}

void FloatingBodies::corrector(double t, double dt, std::vector<BodyCellLoad> loads) {
  measure(std::move(loads));
  integrator_->corrector(t, dt, dynamic_wrenches());
  imposed_x_ = imposed_x0_;
  advance_imposed(t, t + dt);
  end_step(dt);
}

void FloatingBodies::full_step(double t, double dt, std::vector<BodyCellLoad> loads) {
  start_step();
  measure(std::move(loads));
  integrator_->full_step(t, dt, dynamic_wrenches());
  advance_imposed(t, t + dt);
  end_step(dt);
}

void FloatingBodies::advance_imposed(double t0, double t1) {
  for (std::size_t b = 0; b < size(); ++b) {
    if (!spec_.bodies[b].imposed) continue;
    const auto d = spec_.bodies[b].displacement(t0, t1);
    for (std::size_t a = 0; a < 3; ++a) imposed_x_[b][a] += d[a];
  }
  imposed_t_ = t1;
}

std::vector<Wrench> FloatingBodies::reactions() const {
  std::vector<Wrench> r;
  for (std::size_t j = 0; j < integrator_->system().joint_count(); ++j) r.push_back(integrator_->system().joint_reaction(j));
  return r;
}

std::vector<double> FloatingBodies::saved_state() const {
  std::vector<double> out = integrator_->system().positions();
  const std::vector<double> v = integrator_->system().velocities();
  out.insert(out.end(), v.begin(), v.end());
  for (const auto& x : imposed_x_) out.insert(out.end(), x.begin(), x.end());
  for (const Acceleration& a : accel_) {
    out.insert(out.end(), a.linear.begin(), a.linear.end());
    out.insert(out.end(), a.angular.begin(), a.angular.end());
  }
  return out;
}

void FloatingBodies::restore_state(const std::vector<double>& q, double time) {
  imposed_t_ = time;
  const std::size_t nd = integrator_->system().positions().size();
  const std::size_t base = 2 * nd + 3 * size();
  if (q.size() != base && q.size() != base + 6 * size())
    throw std::invalid_argument("the checkpoint's body state does not match the case");
  integrator_->restore({q.begin(), q.begin() + long(nd)}, {q.begin() + long(nd), q.begin() + long(2 * nd)});
  for (std::size_t b = 0; b < size(); ++b)
    for (int a = 0; a < 3; ++a) imposed_x_[b][std::size_t(a)] = q[2 * nd + 3 * b + std::size_t(a)];
  imposed_x0_ = imposed_x_;
  accel_.assign(size(), Acceleration{});
  if (q.size() > base)
    for (std::size_t b = 0; b < size(); ++b)
      for (std::size_t a = 0; a < 3; ++a) {
        accel_[b].linear[a] = q[base + 6 * b + a];
        accel_[b].angular[a] = q[base + 6 * b + 3 + a];
      }
}

} // namespace froude
