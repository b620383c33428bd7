#include "froude/solver/simulation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "froude/backends/device/device_engine.hpp"
#include "froude/backends/device/device_limits.hpp"
#include "froude/sph/integrator_updates.hpp"
#include "froude/sph/particle_guard.hpp"

namespace froude {
namespace {

// An integrator's update over the walls, then over the fluid: one parallel loop each, so the
// fluid's loop carries no wall branch.
template <class Update>
void update_particles(const Update& u, std::size_t n) {
  const std::size_t nb = u.c.nb;
  if (u.c.dbc_walls) {
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < nb; ++i) u.wall(i);
  }
#pragma omp parallel for schedule(static)
  for (std::size_t i = nb; i < n; ++i) u.fluid(i);
}

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

using enum sph::GuardFlag;

} // namespace

namespace {
// A partitioned run's body loads: every sub-domain's cell loads, in (cell, body) order. Each cell
// is one sub-domain's, so the keys do not repeat.
CellLoadGather gather_cell_loads(SubdomainLink* link) {
  return [link](std::vector<CellLoad> mine) {
    std::vector<double> flat;
    flat.reserve(mine.size() * 8);
    for (const CellLoad& c : mine) {
      flat.insert(flat.end(), {double(c.cell), double(c.body)});
      flat.insert(flat.end(), c.w.f, c.w.f + 3);
      flat.insert(flat.end(), c.w.m, c.w.m + 3);
    }
    std::vector<CellLoad> all;
    for (const std::vector<double>& part : link->all_gather(flat))
      for (std::size_t k = 0; k + 8 <= part.size(); k += 8) {
        CellLoad c;
        c.cell = std::uint32_t(part[k]);
        c.body = std::uint32_t(part[k + 1]);
        for (int a = 0; a < 3; ++a) { c.w.f[a] = part[k + 2 + a]; c.w.m[a] = part[k + 5 + a]; }
        all.push_back(c);
      }
    std::stable_sort(all.begin(), all.end(), [](const CellLoad& a, const CellLoad& b) {
      return a.cell != b.cell ? a.cell < b.cell : a.body < b.body;
    });
    return all;
  };
}

// A partitioned run's created particles: numbered in (parent cell, parent id) order over every
// sub-domain, as the whole domain numbers them.
CreationOrder creation_order(SubdomainLink* link) {
  return [link](const std::vector<std::uint64_t>& keys, std::vector<std::uint64_t>& index) {
    std::vector<double> flat; // a key as two exact doubles
    for (std::uint64_t k : keys) flat.insert(flat.end(), {double(k >> 32), double(k & 0xffffffffu)});
    std::vector<std::uint64_t> all;
    for (const std::vector<double>& part : link->all_gather(flat))
      for (std::size_t j = 0; j + 2 <= part.size(); j += 2)
        all.push_back(std::uint64_t(part[j]) << 32 | std::uint64_t(part[j + 1]));
    std::sort(all.begin(), all.end());
    for (std::size_t j = 0; j < keys.size(); ++j)
      index[j] = std::uint64_t(std::lower_bound(all.begin(), all.end(), keys[j]) - all.begin());
    return std::uint64_t(all.size());
  };
}

SimulationClock fresh_clock(const ParticleStore& s) {
  SimulationClock c;
  c.open_boundaries.next_id = s.size(); // the builder numbers particles 0 .. n-1
  return c;
}
} // namespace

Simulation::Simulation(const PhysicsParams& prm, ParticleStore store, const Domain& domain,
                       std::vector<OpenBoundarySpec> zones, const BodySystemSpec* bodies)
    : Simulation(prm, std::move(store), domain, SimulationClock{}, VerletHistory{}, std::move(zones), bodies) {}

Simulation::Simulation(const PhysicsParams& prm, ParticleStore store, const Domain& domain,
                       const SimulationClock& clock_in, VerletHistory history, std::vector<OpenBoundarySpec> zones,
                       const BodySystemSpec* bodies, const std::vector<double>& body_state, SubdomainLink* link)
    : prm_(prm), store_(std::move(store)), domain_(domain), isa_(cpu::detect_isa()), link_(link) {
  if (prm_.backend == BackendKind::device) {
    const std::string limit = device::device_limit({bodies && !bodies->bodies.empty(), !zones.empty(),
                                                    prm_.boundary == BoundaryModel::mdbc, link_ ? 2 : 1});
    if (!limit.empty()) throw std::invalid_argument(limit);
  }
  if (link_ && store_.ghost.size() != store_.size())
    throw std::invalid_argument("a sub-domain's store must mark its ghosts");
  const bool fresh = clock_in.steps == 0 && clock_in.open_boundaries.next_id == 0;
  const SimulationClock clock = fresh ? fresh_clock(store_) : clock_in;
  if (store_.has_bodies() != (bodies != nullptr && !bodies->bodies.empty()))
    throw std::invalid_argument("floating bodies and body particles do not match");
  if (bodies && !bodies->bodies.empty()) {
    bodies_ = std::make_unique<FloatingBodies>(*bodies, prm_.dim, prm_.gravity, double(prm_.mass_boundary));
    if (body_state.empty()) bodies_->attach(store_);
    else bodies_->restore_state(body_state, clock.time);
    bodies_->place(store_); // the particles take their bodies' initial velocities
    if (link_) bodies_->set_gather(gather_cell_loads(link_));
  }
  if (!zones.empty()) {
    if (prm_.integrator != IntegratorType::symplectic)
      throw std::invalid_argument("open boundaries need the Symplectic integrator");
    zones_ = OpenBoundaries(std::move(zones), prm_, clock.open_boundaries);
  }
  time_ = clock.time;
  dt_ = clock.dt;
  steps_ = clock.steps;
  dt_clamped_ = clock.dt_clamped;
  excluded_ = std::size_t(clock.excluded);
  interactions_ = clock.interactions;
  if (!history.vx.empty()) {
    const std::size_t n = store_.size();
    if (history.vx.size() != n || history.vy.size() != n || history.vz.size() != n || history.rho.size() != n)
      throw std::invalid_argument("Verlet history does not match the particle count");
    vx0_ = std::move(history.vx); vy0_ = std::move(history.vy); vz0_ = std::move(history.vz);
    rho0_ = std::move(history.rho);
  }
  grid_ = CellGrid::make(prm_.dim, domain_.lo, domain_.hi, prm_.min_cell_side(), domain_.periodic, domain_.mirror_lo,
                         domain_.mirror_hi);
  skin_ = prm_.min_cell_side() - prm_.support(); // periodic cells may be larger: this is the least
  // Fixed walls are sorted by cell once; with floating bodies, after every step.
  sort_walls();
  flag_excluded();
  sort_fluid();
  if (link_) link_->sorted(store_);
  // Buffer values consistent with the fluid from the start (recomputing them on resume gives the
  // values they had: the same fluid state).
  if (!zones_.empty()) zones_.assign_buffers(store_, grid_, fluid_cells_, time_);
  if (prm_.backend == BackendKind::device) {
    device::EngineStart st{&prm_, &grid_, skin_, &store_};
    if (vx0_.size() == store_.size()) { st.vx0 = &vx0_; st.vy0 = &vy0_; st.vz0 = &vz0_; st.rho0 = &rho0_; }
    device_ = device::make_engine(st);
  }
}

Simulation::~Simulation() = default;
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;

std::string Simulation::device_name() const { return device_ ? device_->device_name() : std::string(); }

// The device runs the whole step; the host copy is refreshed only when something reads it.
void Simulation::device_step() {
  const auto t0 = Clock::now();
  const device::StepReport r = device_->step(steps_);
  host_stale_ = true;
  interactions_ += r.pairs;
  pairs_here_ += r.pairs;
  lanes_here_ += r.pairs; // no SIMD lanes: every pair evaluated is in the support
  phase_.forces += seconds_since(t0); // one phase: the device step is not split by phase
  if (r.outcome == device::StepReport::Outcome::dt_below_min) {
    sync_host();
    report_dt_below_min(r.dt);
    return;
  }
  dt_ = r.dt;
  if (r.clamped) ++dt_clamped_;
  time_ += dt_;
  ++steps_;
  if (r.outcome == device::StepReport::Outcome::flagged) {
    sync_host();
    report_first_flagged();
    return;
  }
  excluded_ += r.excluded;
}

void Simulation::sync_host() const {
  if (!device_ || !host_stale_) return;
  // The host copy is a cache of the device state: refreshing it does not change the simulation.
  auto* self = const_cast<Simulation*>(this);
  device::HostState h;
  h.store = &self->store_;
  h.fluid_cells = &self->fluid_cells_;
  h.exclude = &self->exclude_;
  h.x0 = &self->x0_; h.y0 = &self->y0_; h.z0 = &self->z0_;
  h.vx0 = &self->vx0_; h.vy0 = &self->vy0_; h.vz0 = &self->vz0_; h.rho0 = &self->rho0_;
  h.ax = &self->ax_; h.ay = &self->ay_; h.az = &self->az_; h.drho = &self->drho_;
  device_->download(h);
  host_stale_ = false;
}

void Simulation::update_open_boundaries() {
  if (zones_.empty()) return;
  zones_.update_particles(store_, time_, zone_remove_, fluid_cells_, link_ ? creation_order(link_) : CreationOrder{});
}

void Simulation::flag_excluded() {
  const std::size_t nb = store_.boundary_count(), n = store_.size();
  exclude_.assign(n - nb, keep);
  const std::uint8_t* zone_remove = zone_remove_.size() == n - nb ? zone_remove_.data() : nullptr;
  const ParticleView p = store_.view();
  const sph::ParticleGuard guard = sph::particle_guard(prm_, domain_.lo, domain_.hi, domain_.periodic);
  int bad = 0;
#pragma omp parallel for schedule(static) reduction(| : bad)
  for (std::size_t i = nb; i < n; ++i) {
    const bool finite = sph::all_finite(p.x[i], p.y[i], p.z[i], p.vx[i], p.vy[i], p.vz[i], p.rho[i]);
    const std::uint8_t f = zone_remove && zone_remove[i - nb] ? open_boundary
                                                              : guard.flag(p.x[i], p.y[i], p.z[i], p.rho[i], finite);
    exclude_[i - nb] = f;
    bad |= int(guard.stops(f) && !store_.is_ghost(i));
  }
#pragma omp parallel for schedule(static) reduction(| : bad)
  for (std::size_t i = 0; i < nb; ++i) bad |= int(!std::isfinite(p.rho[i]) && !store_.is_ghost(i));
  if (bad) report_first_flagged();
}

void Simulation::wrap_periodic() {
  const std::size_t nb = store_.boundary_count(), n = store_.size();
  double* pos[3] = {store_.x.data(), store_.y.data(), store_.z.data()};
  for (int a = 0; a < 3; ++a) {
    if (!grid_.periodic[a]) continue;
    const double lo = domain_.lo[a], hi = domain_.hi[a];
    double* q = pos[a];
#pragma omp parallel for schedule(static)
    for (std::size_t i = nb; i < n; ++i) q[i] += periodic_shift(q[i], lo, hi);
  }
}

void Simulation::reflect_at_mirrors() {
  if (!domain_.any_mirror()) return;
  const std::size_t nb = store_.boundary_count(), n = store_.size();
  double* pos[3] = {store_.x.data(), store_.y.data(), store_.z.data()};
  float* vel[3] = {store_.vx.data(), store_.vy.data(), store_.vz.data()};
  const bool history = vx0_.size() == n && prm_.integrator == IntegratorType::verlet;
  float* vel0[3] = {vx0_.data(), vy0_.data(), vz0_.data()};
  for (int a = 0; a < 3; ++a) {
    if (!grid_.mirror_lo[a] && !grid_.mirror_hi[a]) continue;
    const bool mlo = grid_.mirror_lo[a], mhi = grid_.mirror_hi[a];
    const double lo = domain_.lo[a], hi = domain_.hi[a];
    double* q = pos[a];
    float* v = vel[a];
    float* v0 = history ? vel0[a] : nullptr;
#pragma omp parallel for schedule(static)
    for (std::size_t i = nb; i < n; ++i) {
      if (!reflect_at_mirror(q[i], lo, hi, mlo, mhi)) continue;
      v[i] = -v[i];
      if (v0) v0[i] = -v0[i];
    }
  }
}

void Simulation::report_first_flagged() {
  const std::size_t nb = store_.boundary_count(), n = store_.size();
  std::size_t i = 0;
  while (i < nb && (std::isfinite(store_.rho[i]) || store_.is_ghost(i))) ++i;
  if (i == nb) {
    i = nb;
    const sph::ParticleGuard guard = sph::particle_guard(prm_, domain_.lo, domain_.hi, domain_.periodic);
    while (i < n && (store_.is_ghost(i) || !guard.stops(exclude_[i - nb]))) ++i;
  }
  if (i == n) return;
  const ParticleStore& s = store_;
  Instability r;
  const bool finite = i >= nb && exclude_[i - nb] != non_finite;
  r.what = i < nb || !finite ? "non-finite value" : "density outside limits";
  r.detail = fmt::format("{} particle, velocity ({:.6g}, {:.6g}, {:.6g}) m/s, density {:.6g} kg/m3 (limits {:.6g} "
                         "to {:.6g})",
                         i < nb ? "boundary" : "fluid", s.vx[i], s.vy[i], s.vz[i], s.rho[i], prm_.rho_min,
                         prm_.rho_max);
  r.step = steps_;
  r.time = time_;
  r.id = s.id[i];
  const bool pos_finite = std::isfinite(s.x[i]) && std::isfinite(s.y[i]) && std::isfinite(s.z[i]);
  const bool have_start = x0_.size() == n; // Symplectic keeps the start-of-step positions
  r.position[0] = pos_finite || !have_start ? s.x[i] : x0_[i];
  r.position[1] = pos_finite || !have_start ? s.y[i] : y0_[i];
  r.position[2] = pos_finite || !have_start ? s.z[i] : z0_[i];
  instability_ = r;
}

// Every sub-domain stops at the same step: one that found nothing reports where the others did.
void Simulation::agree_on_instability() {
  if (!link_) return;
  const bool any = max_over_all(instability_ ? 1.0 : 0.0) > 0;
  if (!any || instability_) return;
  Instability r;
  r.what = Instability::elsewhere;
  r.detail = "see the log of the rank that found it";
  r.step = steps_;
  r.time = time_;
  instability_ = r;
}

void Simulation::hand_over(const CarriedState& carried) {
  if (!link_) return;
  link_->exchange(store_, exclude_, handed_off, carried);
}

void Simulation::report_dt_below_min(double dt) {
  const std::size_t nb = store_.boundary_count(), n = store_.size();
  std::size_t worst = nb;
  double f2 = -1;
  for (std::size_t i = nb; i < n; ++i) {
    const double fx = ax_[i] + prm_.gravity[0], fy = ay_[i] + prm_.gravity[1], fz = az_[i] + prm_.gravity[2];
    const double a2 = fx * fx + fy * fy + fz * fz;
    if (a2 > f2 || !std::isfinite(a2)) { f2 = a2; worst = i; }
    if (!std::isfinite(a2)) break;
  }
  Instability r;
  r.what = "time step below dtmin";
  r.detail = fmt::format("dt = {:.4g} s < dtmin = {:.4g} s; largest acceleration {:.4g} m/s2 at this particle", dt,
                         prm_.dtmin, std::sqrt(f2));
  r.step = steps_ + 1;
  r.time = time_;
  if (worst < n) {
    r.id = store_.id[worst];
    r.position[0] = store_.x[worst]; r.position[1] = store_.y[worst]; r.position[2] = store_.z[worst];
  }
  instability_ = r;
}

void Simulation::sort_fluid() {
  const auto t0 = Clock::now();
  const std::size_t nb = store_.boundary_count();
  const std::size_t nf = store_.fluid_count();
  const std::size_t kept = fluid_sorter_.sort(grid_, store_.x.data() + nb, store_.y.data() + nb,
                                              store_.z.data() + nb, nf, exclude_.data(), fluid_cells_,
                                              store_.id.data() + nb);
  const auto perm = fluid_sorter_.permutation();
  store_.permute(nb, perm, scratch_);
  if (prm_.integrator == IntegratorType::verlet && !vx0_.empty()) {
    for (auto* v : {&vx0_, &vy0_, &vz0_, &rho0_}) gather_range(*v, nb, perm, scratch_);
  }
  if (kept < nf) {
    // Open-boundary removals are counted there; particles handed to another sub-domain are not lost.
    const std::size_t not_lost = std::size_t(std::count_if(exclude_.begin(), exclude_.end(), [](std::uint8_t f) {
      return f == open_boundary || f == handed_off;
    }));
    excluded_ += nf - kept - std::min(not_lost, nf - kept);
    store_.truncate_fluid(nf - kept);
    if (prm_.integrator == IntegratorType::verlet && !vx0_.empty())
      for (auto* v : {&vx0_, &vy0_, &vz0_, &rho0_}) v->resize(store_.size());
  }
  phase_.neighbour_search += seconds_since(t0);
}

void Simulation::sort_walls() {
  const std::size_t nb = store_.boundary_count(), n = store_.size();
  wall_sorter_.sort(grid_, store_.x.data(), store_.y.data(), store_.z.data(), nb, nullptr, wall_cells_,
                    store_.id.data());
  const auto perm = wall_sorter_.permutation();
  store_.permute(0, perm, scratch_);
  // Integrator state kept for the boundary range follows the particles.
  if (x0_.size() == n)
    for (auto* v : {&x0_, &y0_, &z0_}) gather_range(*v, 0, perm, scratch_);
  if (vx0_.size() == n)
    for (auto* v : {&vx0_, &vy0_, &vz0_, &rho0_}) gather_range(*v, 0, perm, scratch_);
  // mDBC's boundary velocities of the last pass, still read at output (body loads).
  if (wall_v_.vx.size() == nb)
    for (auto* v : {&wall_v_.vx, &wall_v_.vy, &wall_v_.vz}) gather_range(*v, 0, perm, scratch_);
}

cpu::InteractionStats Simulation::pair_pass(cpu::Isa isa, const cpu::InteractionOutput& out) {
  sync_host();
  cpu::InteractionInput in{store_.view(), store_.boundary_count(), store_.size(),
                           &fluid_cells_, &wall_cells_, &grid_,
                           {store_.wall_nx.data(), store_.wall_ny.data(), store_.wall_nz.data(), store_.wall_dist.data()}};
  if (bodies_) in.body = store_.body.data();
  if (link_) in.skip_column = link_->ghost_columns().data(); // ghosts' sums are their owners' work
  if (prm_.boundary == BoundaryModel::mdbc && wall_v_.vx.size() == store_.boundary_count()) {
    in.wall_vx = wall_v_.vx.data(); in.wall_vy = wall_v_.vy.data(); in.wall_vz = wall_v_.vz.data();
  }
  return cpu::compute_interactions(isa, prm_, in, out);
}

// mDBC: every boundary particle's density and pair-term velocity from its ghost node, from the
// fluid as it stands at the start of the step (bodies where they stand then). Once per step, as
// DualSPHysics does: the Symplectic corrector's pass reuses the predictor's boundary values, which
// halves the cost (the ghost sums cost about what the fluid's own pair pass does per particle).
void Simulation::correct_boundaries() {
  if (prm_.boundary != BoundaryModel::mdbc) return;
  const auto t0 = Clock::now();
  std::vector<MdbcBodyFrame> frames;
  if (bodies_)
    for (std::size_t b = 0; b < bodies_->size(); ++b) {
      const bodies::BodyState st = bodies_->state(b);
      const FloatingBodies::Acceleration& acc = bodies_->acceleration(b);
      MdbcBodyFrame f;
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) f.R[r][c] = st.R[r][c];
        f.cog[r] = st.x[r];
        f.omega[r] = st.w[r];
        f.accel[r] = acc.linear[std::size_t(r)];
        f.alpha[r] = acc.angular[std::size_t(r)];
      }
      frames.push_back(f);
    }
  mdbc_counts_ = mdbc_.apply(isa_, prm_, store_, grid_, fluid_cells_, frames, wall_v_);
  // Each sub-domain set its own walls (its halo holds their ghost nodes' fluid); the walls of its
  // halo come from their owners.
  if (link_) link_->refresh_walls(store_, {wall_v_.vx.data(), wall_v_.vy.data(), wall_v_.vz.data()});
  phase_.forces += seconds_since(t0);
}

void Simulation::compute_forces() {
  const auto t0 = Clock::now();
  const std::size_t n = store_.size();
  for (auto* v : {&ax_, &ay_, &az_, &drho_}) v->resize(n);
  stats_ = pair_pass(isa_, {ax_.data(), ay_.data(), az_.data(), drho_.data()});
  if (!zones_.empty()) {
    // Open-boundary buffer particles move at the velocity the zone gives them: no net
    // acceleration (the integrator adds gravity, so cancel it) and no density change.
    const std::uint8_t* kind = store_.kind.data();
    const float gx = prm_.gravity[0], gy = prm_.gravity[1], gz = prm_.gravity[2];
#pragma omp parallel for schedule(static)
    for (std::size_t i = store_.boundary_count(); i < n; ++i)
      if (is_buffer(kind[i])) { ax_[i] = -gx; ay_[i] = -gy; az_[i] = -gz; drho_[i] = 0.f; }
  }
  interactions_ += stats_.pairs;
  pairs_here_ += stats_.pairs;
  lanes_here_ += stats_.lanes;
  phase_.forces += seconds_since(t0);
}

double Simulation::compute_dt() const {
  // Seed eq. 10: force limit sqrt(h / |f|max) and the acoustic/viscous limit
  // h / (c0 + max |h v.r / (r^2 + eta^2)|), times the CFL number.
  if (prm_.fixed_dt > 0) return prm_.fixed_dt;
  const std::size_t nb = store_.boundary_count(), n = store_.size();
  const float gx = prm_.gravity[0], gy = prm_.gravity[1], gz = prm_.gravity[2];
  const std::uint8_t* ghost = store_.ghost.empty() ? nullptr : store_.ghost.data();
  float f2max = 0.f;
#pragma omp parallel for schedule(static) reduction(max : f2max)
  for (std::size_t i = nb; i < n; ++i) {
    const float fx = ax_[i] + gx, fy = ay_[i] + gy, fz = az_[i] + gz;
    // A ghost's forces here are partial (its owner computes them whole).
    if (!ghost || !ghost[i]) f2max = std::max(f2max, fx * fx + fy * fy + fz * fz);
  }
  // The largest of both terms over every sub-domain: the same dt everywhere. The viscous term is a
  // maximum over pairs, and every pair a sub-domain evaluates is one the whole domain has.
  f2max = float(max_over_all(double(f2max)));
  const float visc_max = float(max_over_all(double(stats_.max_visc_dt)));
  const double h = prm_.h;
  const double fmax = std::sqrt(double(f2max));
  const double dt_f = fmax > 0 ? std::sqrt(h / fmax) : std::numeric_limits<double>::infinity();
  const double dt_cv = h / (double(prm_.eos.c0) + double(visc_max));
  double dt = prm_.cfl * std::min(dt_f, dt_cv);
  if (prm_.viscosity == ViscosityType::laminar && prm_.nu > 0)
    dt = std::min(dt, 0.125 * h * h / double(prm_.nu));
  return dt;
}

float Simulation::max_fluid_speed() const {
  const std::size_t nb = store_.boundary_count(), n = store_.size();
  const std::uint8_t* ghost = store_.ghost.empty() ? nullptr : store_.ghost.data();
  float v2 = 0.f;
#pragma omp parallel for schedule(static) reduction(max : v2)
  for (std::size_t i = nb; i < n; ++i)
    if (!ghost || !ghost[i])
      v2 = std::max(v2, store_.vx[i] * store_.vx[i] + store_.vy[i] * store_.vy[i] + store_.vz[i] * store_.vz[i]);
  return float(max_over_all(double(std::sqrt(v2))));
}

void Simulation::save_state() {
  const std::size_t n = store_.size();
  x0_ = store_.x; y0_ = store_.y; z0_ = store_.z;
  vx0_.resize(n); vy0_.resize(n); vz0_.resize(n); rho0_.resize(n);
  std::copy(store_.vx.begin(), store_.vx.end(), vx0_.begin());
  std::copy(store_.vy.begin(), store_.vy.end(), vy0_.begin());
  std::copy(store_.vz.begin(), store_.vz.end(), vz0_.begin());
  std::copy(store_.rho.begin(), store_.rho.end(), rho0_.begin());
}

void Simulation::symplectic_step() {
  // Predictor (seed eq. 8-9): forces at t^n, half step of dt/2.
  correct_boundaries();
  compute_forces();
  auto t0 = Clock::now();
  double dt = compute_dt();
  if (dt < prm_.dtmin || !std::isfinite(dt)) {
    if (prm_.stop_on_dt_below_min || !std::isfinite(dt)) return report_dt_below_min(dt);
    dt = prm_.dtmin;
    ++dt_clamped_;
  }
  dt_ = dt;
  save_state();
  if (bodies_) bodies_->predictor(time_, dt, store_, ax_.data(), ay_.data(), az_.data(), wall_cells_);
  const std::size_t nb = store_.boundary_count();
  update_particles(sph::SymplecticPredict<double>{integrator_arrays(), update_constants(dt)}, store_.size());
  if (link_) link_->refresh_ghosts(store_); // the corrector's force pass reads the ghosts
  // The cell skin must cover the relative motion of two particles over the half step.
  const float vmax = std::max(max_fluid_speed(), bodies_ ? bodies_->max_particle_speed(store_) : 0.f);
  const bool resort = 2.0 * 0.5 * dt * double(vmax) > skin_;
  phase_.integration += seconds_since(t0);
  if (resort) {
    // Rare: a particle outran the skin; rebin and carry the start-of-step state along.
    if (bodies_) sort_walls();
    exclude_.assign(store_.fluid_count(), 0);
    // Sub-domains trade the particles that left them, with their start-of-step state.
    hand_over({{&x0_, &y0_, &z0_}, {&vx0_, &vy0_, &vz0_, &rho0_}});
    sort_fluid();
    const auto perm = fluid_sorter_.permutation();
    for (auto* v : {&x0_, &y0_, &z0_}) { gather_range(*v, nb, perm, scratch_); v->resize(store_.size()); }
    for (auto* v : {&vx0_, &vy0_, &vz0_, &rho0_}) { gather_range(*v, nb, perm, scratch_); v->resize(store_.size()); }
    if (link_) link_->sorted(store_);
  }

  // Corrector: forces at t^(n+1/2), full step from the start-of-step state (a re-sort may have
  // traded particles with other sub-domains: the arrays are taken again).
  compute_forces();
  t0 = Clock::now();
  if (bodies_) bodies_->corrector(time_, dt, store_, ax_.data(), ay_.data(), az_.data(), wall_cells_);
  update_particles(sph::SymplecticCorrect<double>{integrator_arrays(), update_constants(dt)}, store_.size());
  phase_.integration += seconds_since(t0);
}

void Simulation::verlet_step() {
  correct_boundaries();
  compute_forces();
  const auto t0 = Clock::now();
  double dt = compute_dt();
  if (dt < prm_.dtmin || !std::isfinite(dt)) {
    if (prm_.stop_on_dt_below_min || !std::isfinite(dt)) return report_dt_below_min(dt);
    dt = prm_.dtmin;
    ++dt_clamped_;
  }
  dt_ = dt;
  const std::size_t n = store_.size();
  if (vx0_.size() != n) { // first step: the previous state is the initial one
    vx0_ = store_.vx; vy0_ = store_.vy; vz0_ = store_.vz; rho0_ = store_.rho;
  }
  // Every verlet_euler_every steps an Euler step decouples the leapfrog's two solutions.
  const bool euler = prm_.verlet_euler_every > 0 && (steps_ + 1) % prm_.verlet_euler_every == 0;
  if (bodies_) bodies_->full_step(time_, dt, store_, ax_.data(), ay_.data(), az_.data(), wall_cells_);
  update_particles(sph::VerletUpdate<double>{integrator_arrays(), update_constants(dt), euler}, n);
  phase_.integration += seconds_since(t0);
}

sph::IntegratorArrays<double> Simulation::integrator_arrays() {
  ParticleStore& s = store_;
  return {s.x.data(),   s.y.data(),   s.z.data(),   s.vx.data(),   s.vy.data(), s.vz.data(), s.rho.data(),
          x0_.data(),   y0_.data(),   z0_.data(),   vx0_.data(),   vy0_.data(), vz0_.data(), rho0_.data(),
          ax_.data(),   ay_.data(),   az_.data(),   drho_.data()};
}

sph::UpdateConstants Simulation::update_constants(double dt) const {
  return sph::update_constants(prm_, store_.boundary_count(), dt);
}

void Simulation::step() {
  if (instability_) throw std::logic_error("Simulation::step after an instability");
  if (device_) return device_step();
  if (prm_.integrator == IntegratorType::symplectic) symplectic_step();
  else verlet_step();
  if (instability_) return; // the step was not taken
  time_ += dt_;
  ++steps_;
  wrap_periodic();
  reflect_at_mirrors();
  update_open_boundaries();
  flag_excluded();
  agree_on_instability();
  if (instability_) return; // keep the offending particles for the report
  if (bodies_) sort_walls();
  // Verlet's previous step travels with a particle handed to another sub-domain.
  if (prm_.integrator == IntegratorType::verlet) hand_over({{}, {&vx0_, &vy0_, &vz0_, &rho0_}});
  else hand_over({});
  sort_fluid();
  if (link_) link_->sorted(store_);
  zone_remove_.clear();
  if (!zones_.empty()) zones_.assign_buffers(store_, grid_, fluid_cells_, time_);
}

VerletHistory Simulation::verlet_history() const {
  if (prm_.integrator != IntegratorType::verlet) return {};
  sync_host();
  return {vx0_, vy0_, vz0_, rho0_};
}

SimulationClock Simulation::clock() const {
  sync_host();
  return {time_, dt_, steps_, dt_clamped_, std::uint64_t(excluded_), interactions_,
          zones_.empty() ? OpenBoundaryCounters{std::uint64_t(store_.size()), 0, 0, 0} : zones_.counters()};
}

std::vector<float> Simulation::pressures() const {
  sync_host();
  std::vector<float> p(store_.size());
  for (std::size_t i = 0; i < p.size(); ++i) p[i] = prm_.eos.pressure(store_.rho[i]);
  return p;
}

double Simulation::bytes_per_particle() const {
  if (device_) return device_->bytes_per_particle(); // device memory (the host copy is a cache)
  const double n = double(std::max<std::size_t>(store_.size(), 1));
  const double nf = double(std::max<std::size_t>(store_.fluid_count(), 1));
  auto bytes = [](const auto& v) { return double(v.capacity() * sizeof(v[0])); };
  double total = double(store_.bytes_per_particle()) * n;
  for (const auto* v : {&ax_, &ay_, &az_, &drho_, &vx0_, &vy0_, &vz0_, &rho0_}) total += bytes(*v);
  for (const auto* v : {&x0_, &y0_, &z0_, &scratch_}) total += bytes(*v);
  total += bytes(exclude_) + 2.0 * 4.0 * nf; // sorter: cell keys and permutation
  total += bytes(fluid_cells_.begin) + bytes(wall_cells_.begin);
  total += mdbc_.bytes() + bytes(wall_v_.vx) + bytes(wall_v_.vy) + bytes(wall_v_.vz);
  return total / n;
}

} // namespace froude
