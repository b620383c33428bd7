#include "froude/solver/simulation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "froude/backends/cpu/cpu_backend.hpp"
#include "froude/backends/device/device_engine.hpp"
#include "froude/boundaries/fluid_sampling.hpp"
#include "froude/boundaries/mdbc.hpp"
#include "froude/sph/particle_guard.hpp"
#include "froude/sph/time_step.hpp"

namespace froude {
namespace {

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
  return [link](std::vector<BodyCellLoad> mine) {
    std::vector<double> flat;
    flat.reserve(mine.size() * 8);
    for (const BodyCellLoad& c : mine) {
      flat.insert(flat.end(), {double(c.cell), double(c.body)});
      flat.insert(flat.end(), c.f, c.f + 3);
      flat.insert(flat.end(), c.m, c.m + 3);
    }
    std::vector<BodyCellLoad> all;
    for (const std::vector<double>& part : link->all_gather(flat))
      for (std::size_t k = 0; k + 8 <= part.size(); k += 8) {
        BodyCellLoad c;
        c.cell = std::uint32_t(part[k]);
        c.body = std::uint32_t(part[k + 1]);
        for (int a = 0; a < 3; ++a) { c.f[a] = part[k + 2 + a]; c.m[a] = part[k + 5 + a]; }
        all.push_back(c);
      }
    std::stable_sort(all.begin(), all.end(), [](const BodyCellLoad& a, const BodyCellLoad& b) {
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
    : prm_(prm), domain_(domain), link_(link) {
  if (link_ && store.ghost.size() != store.size())
    throw std::invalid_argument("a sub-domain's store must mark its ghosts");
  const bool fresh = clock_in.steps == 0 && clock_in.open_boundaries.next_id == 0;
  const SimulationClock clock = fresh ? fresh_clock(store) : clock_in;
  if (store.has_bodies() != (bodies != nullptr && !bodies->bodies.empty()))
    throw std::invalid_argument("floating bodies and body particles do not match");
  if (bodies && !bodies->bodies.empty()) {
    bodies_ = std::make_unique<FloatingBodies>(*bodies, prm_.dim, prm_.gravity, double(prm_.mass_boundary));
    if (body_state.empty()) bodies_->attach(store);
    else bodies_->restore_state(body_state, clock.time);
    bodies_->place(store); // the particles take their bodies' initial velocities
    if (link_) bodies_->set_gather(gather_cell_loads(link_));
  }
  if (!zones.empty()) {
    if (prm_.integrator != IntegratorType::symplectic)
      throw std::invalid_argument("open boundaries need the Symplectic integrator");
    zones_ = OpenBoundaries(std::move(zones), prm_, clock.open_boundaries);
  }
  if (prm_.boundary == BoundaryModel::mdbc) mdbc_ = std::make_unique<MdbcBoundaries>();
  time_ = clock.time;
  dt_ = clock.dt;
  steps_ = clock.steps;
  dt_clamped_ = clock.dt_clamped;
  excluded_ = std::size_t(clock.excluded);
  interactions_ = clock.interactions;
  grid_ = CellGrid::make(prm_.dim, domain_.lo, domain_.hi, prm_.min_cell_side(), domain_.periodic, domain_.mirror_lo,
                         domain_.mirror_hi);
  skin_ = prm_.min_cell_side() - prm_.support(); // periodic cells may be larger: this is the least
  // Either backend sorts the walls by cell as it takes the store.
  if (prm_.backend == BackendKind::device)
    backend_ = device::make_backend(prm_, grid_, skin_, std::move(store), std::move(history));
  else
    backend_ = std::make_unique<cpu::CpuBackend>(prm_, grid_, std::move(store), std::move(history));
  flag_excluded();
  sort_fluid(false);
  // Buffer values consistent with the fluid from the start (recomputing them on resume gives the
  // values they had: the same fluid state).
  assign_buffers();
}

Simulation::~Simulation() = default;
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;

// The zones' conversions, releases, creations and removals: on the device in its memory, on the
// CPU backend by the host's loop.
void Simulation::update_open_boundaries() {
  if (zones_.empty()) return;
  const CreationOrder order = link_ ? creation_order(link_) : CreationOrder{};
  sph::ZoneCounts counts;
  if (backend_->update_zones(zones_.buffer_zones(time_), zones_.level_tolerance(), zones_.counters().next_id, order,
                             counts)) {
    zones_.count(counts);
    return;
  }
  const HostArrays h = host();
  zones_.update_particles(*h.store, time_, zone_remove_, *h.fluid_cells, order);
  backend_->take_host(fluid_appended);
}

// Buffer values consistent with the fluid around them (corrected interpolation), the zones'
// levels measured first: on the device in its memory, on the CPU backend by the host's loops.
void Simulation::assign_buffers() {
  if (zones_.empty()) return;
  const std::vector<double> points = zones_.level_points(grid_);
  std::vector<double> fractions;
  if (!points.empty() && !backend_->fluid_fractions(points, fractions)) {
    const HostArrays h = host();
    const FluidField field{*h.store, grid_, *h.fluid_cells, prm_};
    for (std::size_t k = 0; k + 3 <= points.size(); k += 3) fractions.push_back(sample_point(field, &points[k]).fraction);
  }
  zones_.set_levels(time_, fractions, grid_);
  if (backend_->assign_buffers(zones_.buffer_zones(time_), zones_.profile_table(), zones_.buffer_constants())) return;
  const HostArrays h = host();
  zones_.assign_buffers(*h.store, grid_, *h.fluid_cells, time_);
  backend_->take_host(fluid_values);
}

void Simulation::flag_excluded() {
  // Open-boundary removals, set on the host copy by update_open_boundaries (the particles an edit
  // marked leaving the backend finds by their kind).
  const std::uint8_t* zone_remove =
      !zone_remove_.empty() && zone_remove_.size() == particles().fluid_count() ? zone_remove_.data() : nullptr;
  if (backend_->flag_particles(zone_remove)) report_first_flagged();
}

// The fluid sorted by cell; the partitioned run's link learns where its particles went.
void Simulation::sort_fluid(bool carry_start) {
  const auto t0 = Clock::now();
  excluded_ += backend_->sort_fluid(carry_start);
  phase_.neighbour_search += seconds_since(t0);
  if (link_) link_->sorted(*host().store);
}

void Simulation::report_first_flagged() {
  const HostArrays h = host();
  const ParticleStore& s = *h.store;
  const std::vector<std::uint8_t>& exclude = *h.exclude;
  const std::size_t nb = s.boundary_count(), n = s.size();
  std::size_t i = 0;
  while (i < nb && (std::isfinite(s.rho[i]) || s.is_ghost(i))) ++i;
  if (i == nb) {
    i = nb;
    const sph::ParticleGuard guard = sph::particle_guard(prm_, grid_.plane_lo, grid_.plane_hi, grid_.periodic);
    while (i < n && (s.is_ghost(i) || !guard.stops(exclude[i - nb]))) ++i;
  }
  if (i == n) return;
  Instability r;
  const bool finite = i >= nb && exclude[i - nb] != non_finite;
  r.what = i < nb || !finite ? "non-finite value" : "density outside limits";
  r.detail = fmt::format("{} particle, velocity ({:.6g}, {:.6g}, {:.6g}) m/s, density {:.6g} kg/m3 (limits {:.6g} "
                         "to {:.6g})",
                         i < nb ? "boundary" : "fluid", s.vx[i], s.vy[i], s.vz[i], s.rho[i], prm_.rho_min,
                         prm_.rho_max);
  r.step = steps_;
  r.time = time_;
  r.id = s.id[i];
  const bool pos_finite = std::isfinite(s.x[i]) && std::isfinite(s.y[i]) && std::isfinite(s.z[i]);
  const bool have_start = h.x0->size() == n; // Symplectic keeps the start-of-step positions
  r.position[0] = pos_finite || !have_start ? s.x[i] : (*h.x0)[i];
  r.position[1] = pos_finite || !have_start ? s.y[i] : (*h.y0)[i];
  r.position[2] = pos_finite || !have_start ? s.z[i] : (*h.z0)[i];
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

// Sub-domains trade the particles that left them, with the state that travels along: the
// start-of-step state inside a Symplectic step, Verlet's previous step after any step.
void Simulation::hand_over(bool carry_start) {
  if (!link_) return;
  const HostArrays h = host();
  CarriedState carried;
  if (carry_start) carried = {{h.x0, h.y0, h.z0}, {h.vx0, h.vy0, h.vz0, h.rho0}};
  else if (prm_.integrator == IntegratorType::verlet) carried = {{}, {h.vx0, h.vy0, h.vz0, h.rho0}};
  link_->exchange(*h.store, *h.exclude, handed_off, carried);
  backend_->take_host(fluid_appended | marks | wall_values);
}

// Between the two force passes of a Symplectic step the ghosts take their owners' state.
void Simulation::refresh_ghosts() {
  if (!link_) return;
  link_->refresh_ghosts(*host().store);
  backend_->take_host(fluid_states | fluid_values | wall_values);
}

void Simulation::report_dt_below_min(double dt) {
  const HostArrays h = host();
  const ParticleStore& s = *h.store;
  const std::size_t nb = s.boundary_count(), n = s.size();
  std::size_t worst = nb;
  double f2 = -1;
  for (std::size_t i = nb; i < n; ++i) {
    const double fx = (*h.ax)[i] + prm_.gravity[0], fy = (*h.ay)[i] + prm_.gravity[1],
                 fz = (*h.az)[i] + prm_.gravity[2];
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
    r.id = s.id[worst];
    r.position[0] = s.x[worst]; r.position[1] = s.y[worst]; r.position[2] = s.z[worst];
  }
  instability_ = r;
}

// mDBC: every boundary particle's density and pair-term velocity from its ghost node, from the
// fluid as it stands at the start of the step (bodies where they stand then). Once per step, as
// DualSPHysics does: the Symplectic corrector's pass reuses the predictor's boundary values, which
// halves the cost (the ghost sums cost about what the fluid's own pair pass does per particle).
void Simulation::correct_boundaries() {
  if (!mdbc_) return;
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
  // The device sums the ghosts in its memory; the CPU backend leaves it to the host's correction,
  // on the arrays that are its state.
  if (!backend_->correct_boundaries(frames, mdbc_counts_)) {
    const HostArrays h = host();
    mdbc_counts_ = mdbc_->apply(cpu::detect_isa(), prm_, *h.store, grid_, *h.fluid_cells, frames, *h.wall_v);
  }
  // Each sub-domain set its own walls (its halo holds their ghost nodes' fluid); the walls of its
  // halo come from their owners.
  if (link_) {
    const HostArrays h = host();
    link_->refresh_walls(*h.store, {h.wall_v->vx.data(), h.wall_v->vy.data(), h.wall_v->vz.data()});
    backend_->take_host(wall_values);
  }
  phase_.forces += seconds_since(t0);
}

void Simulation::compute_forces() {
  const auto t0 = Clock::now();
  stats_ = backend_->pair_pass(link_ ? link_->ghost_columns().data() : nullptr);
  if (!zones_.empty() || edited_) backend_->hold_buffers();
  interactions_ += stats_.pairs;
  pairs_here_ += stats_.pairs;
  lanes_here_ += stats_.lanes;
  phase_.forces += seconds_since(t0);
}

double Simulation::compute_dt() const {
  if (prm_.fixed_dt > 0) return prm_.fixed_dt;
  // The largest of both terms over every sub-domain: the same dt everywhere. The viscous term is a
  // maximum over pairs, and every pair a sub-domain evaluates is one the whole domain has.
  const float f2max = float(max_over_all(double(backend_->max_force_squared())));
  const float visc_max = float(max_over_all(double(stats_.max_visc_dt)));
  return sph::stable_time_step(prm_, f2max, visc_max);
}

// The guard on dt: false (and the instability set) when the step must not be taken; a dt below
// dtmin is raised to it when the guard says clamp.
bool Simulation::accept_dt(double& dt) {
  if (dt < prm_.dtmin || !std::isfinite(dt)) {
    if (prm_.stop_on_dt_below_min || !std::isfinite(dt)) {
      report_dt_below_min(dt);
      return false;
    }
    dt = prm_.dtmin;
    ++dt_clamped_;
  }
  own_dt_ = dt;
  dt = std::min(dt, dt_limit_);
  // step_until: equal steps no longer than dt, the last on `until`.
  if (std::isfinite(until_)) {
    const double remaining = until_ - time_;
    const double n = std::max(1.0, std::ceil(remaining / dt * (1 - 1e-12)));
    dt = remaining / n;
  }
  dt_ = dt;
  return true;
}

void Simulation::symplectic_step() {
  // Predictor (seed eq. 8-9): forces at t^n, half step of dt/2.
  correct_boundaries();
  compute_forces();
  auto t0 = Clock::now();
  double dt = compute_dt();
  if (!accept_dt(dt)) return;
  backend_->save_start();
  if (bodies_) {
    bodies_->predictor(time_, dt, backend_->body_cell_loads(bodies_->load_frames()));
    backend_->move_bodies(bodies_->poses());
  }
  backend_->update(UpdateStage::symplectic_predict, dt);
  refresh_ghosts(); // the corrector's force pass reads them
  // The cell skin must cover the relative motion of two particles over the half step.
  const float vmax = std::max(float(max_over_all(double(backend_->max_fluid_speed()))),
                              bodies_ ? backend_->max_body_speed() : 0.f);
  const bool resort = 2.0 * 0.5 * dt * double(vmax) > skin_;
  phase_.integration += seconds_since(t0);
  if (resort) resort_inside_step();

  // Corrector: forces at t^(n+1/2), full step from the start-of-step state (a re-sort may have
  // traded particles with other sub-domains).
  compute_forces();
  t0 = Clock::now();
  if (bodies_) {
    bodies_->corrector(time_, dt, backend_->body_cell_loads(bodies_->load_frames()));
    backend_->move_bodies(bodies_->poses());
  }
  backend_->update(UpdateStage::symplectic_correct, dt);
  phase_.integration += seconds_since(t0);
}

// Rare: a particle outran the skin inside a Symplectic step; rebin and carry the start-of-step
// state along (sub-domains trade the particles that left them, with that state).
void Simulation::resort_inside_step() {
  if (bodies_) backend_->sort_walls();
  backend_->keep_all();
  hand_over(true);
  sort_fluid(true);
}

void Simulation::verlet_step() {
  correct_boundaries();
  compute_forces();
  const auto t0 = Clock::now();
  double dt = compute_dt();
  if (!accept_dt(dt)) return;
  // Every verlet_euler_every steps an Euler step decouples the leapfrog's two solutions.
  const bool euler = prm_.verlet_euler_every > 0 && (steps_ + 1) % prm_.verlet_euler_every == 0;
  if (bodies_) {
    bodies_->full_step(time_, dt, backend_->body_cell_loads(bodies_->load_frames()));
    backend_->move_bodies(bodies_->poses());
  }
  backend_->update(euler ? UpdateStage::verlet_euler : UpdateStage::verlet, dt);
  phase_.integration += seconds_since(t0);
}

void Simulation::step() {
  until_ = INFINITY;
  take_step();
}

void Simulation::step_until(double until) {
  if (!(until > time_)) throw std::logic_error("Simulation::step_until: the end is not ahead");
  until_ = until;
  take_step();
  until_ = INFINITY;
}

void Simulation::take_step() {
  if (instability_) throw std::logic_error("Simulation::step after an instability");
  const double end = until_;
  if (prm_.integrator == IntegratorType::symplectic) symplectic_step();
  else verlet_step();
  if (instability_) return; // the step was not taken
  // The last sub-step lands on the end exactly (no rounding drift between levels).
  time_ = std::isfinite(end) && std::fabs(end - (time_ + dt_)) < 1e-9 * dt_ ? end : time_ + dt_;
  ++steps_;
  after_step();
}

void Simulation::edit_fluid(const FluidEdit& edit) {
  if (instability_) throw std::logic_error("Simulation::edit_fluid after an instability");
  edited_ = true; // the edit may have made buffer particles (held from the next pass on)
  const HostArrays h = host();
  std::vector<std::uint8_t> remove(h.store->fluid_count(), 0);
  const bool membership = edit(*h.store, remove);
  if (remove.size() != h.store->fluid_count()) throw std::logic_error("Simulation::edit_fluid: remove does not cover the fluid");
  if (!membership) {
    backend_->take_host(fluid_values);
    refresh_ghosts(); // the next force pass reads the edited values (and kinds) on every rank
    return;
  }
  backend_->take_host(fluid_appended | fluid_values);
  zone_remove_ = std::move(remove);
  flag_excluded();
  agree_on_instability(); // every sub-domain leaves here together (the hand-over is collective)
  if (instability_) return;
  hand_over(false);
  sort_fluid(false);
  zone_remove_.clear();
  assign_buffers();
}

// Between steps: particles back into the domain, open boundaries, the guard, the new order.
void Simulation::after_step() {
  backend_->wrap_periodic();
  backend_->reflect_at_mirrors();
  update_open_boundaries();
  flag_excluded();
  agree_on_instability();
  if (instability_) return; // keep the offending particles for the report
  if (bodies_) backend_->sort_walls();
  hand_over(false);
  sort_fluid(false);
  zone_remove_.clear();
  assign_buffers();
}

VerletHistory Simulation::verlet_history() const {
  if (prm_.integrator != IntegratorType::verlet) return {};
  const HostArrays h = host();
  return {*h.vx0, *h.vy0, *h.vz0, *h.rho0};
}

SimulationClock Simulation::clock() const {
  const ParticleStore& s = particles();
  return {time_, dt_, steps_, dt_clamped_, std::uint64_t(excluded_), interactions_,
          zones_.empty() ? OpenBoundaryCounters{std::uint64_t(s.size()), 0, 0, 0} : zones_.counters()};
}

std::vector<float> Simulation::pressures() const {
  const ParticleStore& s = particles();
  std::vector<float> p(s.size());
  for (std::size_t i = 0; i < p.size(); ++i) p[i] = prm_.eos.pressure(s.rho[i]);
  return p;
}

double Simulation::bytes_per_particle() const {
  if (!mdbc_) return backend_->bytes_per_particle();
  return backend_->bytes_per_particle() + mdbc_->bytes() / double(std::max<std::size_t>(particles().size(), 1));
}

} // namespace froude
