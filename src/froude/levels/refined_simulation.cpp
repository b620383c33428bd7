#include "froude/levels/refined_simulation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <memory>

#include "froude/boundaries/corrected_interpolation.hpp"

namespace froude {

// The coarser level's step that the finer level's sub-steps fill: from t0 to t1.
struct RefinedSimulation::Span {
  double t0 = 0, t1 = 0;
};

namespace {

constexpr auto kLevelBuffer = std::uint8_t(ParticleKind::level_buffer);
constexpr auto kLevelPassive = std::uint8_t(ParticleKind::level_passive);
constexpr auto kLevelLeaving = std::uint8_t(ParticleKind::level_leaving);

// A level's fluid as sampling reads it (taken once, outside the loops: a device level copies):
// its fluid and its buffer and passive particles, the whole neighbourhood it gives.
struct LevelFluid {
  const Simulation& sim;
  const ParticleStore& store;
  const CellRanges& cells;
  explicit LevelFluid(const Simulation& s) : sim(s), store(s.particles()), cells(s.fluid_cells()) {}
  sph::CorrectedSample at(const double p[3], double det) const {
    return corrected_interpolation(store, sim.grid(), cells, sim.params(), p, det, true);
  }
  std::vector<sph::CorrectedSample> at(const std::vector<std::array<double, 3>>& points, double det) const {
    return corrected_interpolation(store, sim.grid(), cells, sim.params(), points, det, true);
  }
};

// The positions of a store's particles i (its samples' points).
std::vector<std::array<double, 3>> positions_of(const ParticleStore& s, const std::vector<std::size_t>& which) {
  std::vector<std::array<double, 3>> p(which.size());
  for (std::size_t q = 0; q < which.size(); ++q) p[q] = {s.x[which[q]], s.y[which[q]], s.z[which[q]]};
  return p;
}

void set_values(ParticleStore& s, std::size_t i, const float v[4], int dim) {
  s.vx[i] = v[0];
  s.vy[i] = dim == 3 ? v[1] : 0.f;
  s.vz[i] = v[2];
  s.rho[i] = v[3];
}

std::uint32_t next_id_of(const ParticleStore& s) {
  std::uint32_t m = 0;
  for (std::uint32_t id : s.id) m = std::max(m, id + 1);
  return m;
}

} // namespace

RefinedSimulation::RefinedSimulation(std::vector<Simulation> levels, const BuiltLevels& built)
    : levels_(std::move(levels)), regions_(built.regions), base_regions_(built.regions), follows_(built.follows),
      domain_region_(built.domain_region), held_(built.regions.size(), 0), ratios_(built.ratios), det_(built.det_thresholds),
      within_(levels_.size()), samples_(levels_.size()), epoch_(levels_.size(), 0), next_id_(levels_.size()),
      counts_(levels_.size()), particle_steps_(levels_.size()) {
  check_levels();
  for (std::size_t k = 0; k < levels_.size(); ++k) next_id_[k] = std::uint32_t(max_over_ranks(next_id_of(levels_[k].particles())));
  // Who is within the next finer level now (no daughters at the start: it has its own particles),
  // known on every rank for every particle (one that moves to another rank takes it along so).
  for (std::size_t k = 0; k + 1 < levels_.size(); ++k) {
    const ParticleStore& s = levels_[k].particles();
    within_[k].assign(next_id_[k], 0);
    std::vector<double> changed;
    for (std::size_t i = s.fluid_begin(); i < s.size(); ++i) {
      const double p[3] = {s.x[i], s.y[i], s.z[i]};
      if (!s.is_ghost(i) && sph::within_fine_level(regions_[k], sph::box_depth(regions_[k], p), levels_[k].params().dp,
                                                   ratios_[k], false))
        changed.insert(changed.end(), {double(s.id[i]), 1.0});
    }
    share_within(k, changed);
  }
  // Buffer and passive values consistent with the other levels from the start.
  for (std::size_t k = levels_.size(); k-- > 0;) {
    if (k > 0) refresh_samples(k);
    const Span rest{time(), time()};
    couple(k, k > 0 ? &rest : nullptr, false);
  }
}

void RefinedSimulation::check_levels() const {
  if (levels_.empty() || regions_.size() + 1 != levels_.size() || follows_.size() != regions_.size())
    throw std::invalid_argument("RefinedSimulation: one region per level but the coarsest");
}

RefinedSimulation::RefinedSimulation(std::vector<Simulation> levels, const BuiltLevels& built, const RefinedState& st)
    : levels_(std::move(levels)), regions_(built.regions), base_regions_(built.regions), follows_(built.follows),
      domain_region_(built.domain_region), held_(built.regions.size(), 0), ratios_(built.ratios), det_(built.det_thresholds),
      within_(st.within), samples_(levels_.size()), epoch_(st.epochs), next_id_(st.next_ids), counts_(levels_.size()),
      particle_steps_(st.particle_steps) {
  check_levels();
  const std::size_t n = levels_.size();
  if (within_.size() != n || st.samples.size() != n || st.found.size() != n || st.sample_epochs.size() != n ||
      epoch_.size() != n || next_id_.size() != n || st.counts.size() != 5 * n || particle_steps_.size() != n ||
      st.dt_limits.size() != n)
    throw std::invalid_argument("RefinedSimulation: a state of another number of levels");
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t m = st.found[k].size();
    if (st.samples[k].size() != 8 * m || st.sample_epochs[k].size() != m)
      throw std::invalid_argument("RefinedSimulation: buffer samples of mismatched sizes");
    samples_[k].resize(m);
    for (std::size_t i = 0; i < m; ++i) {
      BufferSample& c = samples_[k][i];
      std::copy_n(&st.samples[k][8 * i], 4, c.a);
      std::copy_n(&st.samples[k][8 * i + 4], 4, c.b);
      c.found_a = st.found[k][i] & 1;
      c.found_b = st.found[k][i] & 2;
      c.epoch = st.sample_epochs[k][i];
    }
    const std::uint64_t* q = &st.counts[5 * k];
    counts_[k] = LevelCounts{q[0], q[1], q[2], q[3], q[4]};
    levels_[k].set_dt_limit(st.dt_limits[k]);
    // As after a coupling: the levels hold buffer and leaving particles, which their next sort
    // treats as the uninterrupted run's does (the values are the checkpoint's own).
    levels_[k].edit_fluid([](ParticleStore&, std::vector<std::uint8_t>&) { return false; });
  }
  move_boxes(); // where the uninterrupted run's step left them
}

RefinedState RefinedSimulation::state() const {
  RefinedState st;
  st.within = within_;
  st.epochs = epoch_;
  st.next_ids = next_id_;
  st.particle_steps = particle_steps_;
  for (std::size_t k = 0; k < levels_.size(); ++k) {
    const std::vector<BufferSample>& c = samples_[k];
    st.samples.emplace_back(8 * c.size());
    st.found.emplace_back(c.size());
    st.sample_epochs.emplace_back(c.size());
    for (std::size_t i = 0; i < c.size(); ++i) {
      std::copy_n(c[i].a, 4, &st.samples.back()[8 * i]);
      std::copy_n(c[i].b, 4, &st.samples.back()[8 * i + 4]);
      st.found.back()[i] = std::uint8_t((c[i].found_a ? 1 : 0) | (c[i].found_b ? 2 : 0));
      st.sample_epochs.back()[i] = c[i].epoch;
    }
    const LevelCounts& n = counts_[k];
    st.counts.insert(st.counts.end(), {n.spawned, n.removed, n.dry_removed, n.entered, n.left});
    st.dt_limits.push_back(levels_[k].dt_limit());
    merge_samples(k, st);
  }
  return st;
}

void RefinedSimulation::step() {
  if (instability_) throw std::logic_error("RefinedSimulation::step after an instability");
  advance(0, 0, nullptr);
  if (instability_) return;
  move_boxes();
  check_bodies_in_box();
}

// Each following box moved by its body's CoG displacement since the start, outer boxes first (an
// inner box follows the same body and keeps inside the outer one where that one stopped).
void RefinedSimulation::move_boxes() {
  const FloatingBodies* bodies = levels_.back().bodies();
  for (std::size_t k = 0; k < regions_.size(); ++k) {
    const LevelFollow& f = follows_[k];
    if (!f.follows() || !bodies) continue;
    const bodies::BodyState now = bodies->state(std::size_t(f.body));
    const double* cog0 = bodies->spec().bodies[std::size_t(f.body)].body.cog;
    const double d[3] = {now.x[0] - cog0[0], now.x[1] - cog0[1], now.x[2] - cog0[2]};
    const sph::LevelRegion& outer = k == 0 ? domain_region_ : regions_[k - 1];
    bool held = false;
    regions_[k] = followed_region(base_regions_[k], f, d, outer, levels_[k].params().support(), &held);
    held_[k] = held;
  }
}

// A body that moved too near its box's faces would be seen by the coarser level, which does not
// hold it: the run stops there rather than go on wrong.
void RefinedSimulation::check_bodies_in_box() {
  const std::size_t k = levels_.size() - 1;
  const ParticleStore& s = levels_[k].particles();
  const BodyClearance near = body_too_close(s, regions_[k - 1], levels_[k - 1].params());
  if (near.index == BodyClearance::none) return;
  const std::size_t i = near.index;
  Instability u;
  u.what = "floating body near its refinement box's faces";
  u.detail = fmt::format("a body particle {:.4g} m {} the finest box, at least {:.4g} m inside needed (the coarser "
                         "level's kernel support and dp): enlarge the box for the body's motion",
                         std::fabs(near.depth), near.depth >= 0 ? "inside" : "outside", near.least);
  u.step = levels_[0].steps();
  u.time = time();
  u.id = s.id[i];
  u.position[0] = s.x[i];
  u.position[1] = s.y[i];
  u.position[2] = s.z[i];
  instability_ = u;
}

void RefinedSimulation::advance(std::size_t k, double until, const Span* coarser) {
  Simulation& sim = levels_[k];
  const bool finer = k + 1 < levels_.size();
  do {
    const Span span{sim.time(), 0};
    if (k == 0) sim.step();
    else sim.step_until(until);
    if (sim.instability()) {
      instability_ = sim.instability();
      return;
    }
    particle_steps_[k] += std::uint64_t(sum_over_ranks(double(sim.owned_count())));
    if (finer) {
      refresh_samples(k + 1);
      const Span done{span.t0, sim.time()};
      advance(k + 1, sim.time(), &done);
      if (instability_) return;
      // The next step no longer than the ratio of the finer level's own steps (a little less, so
      // that a slightly smaller finer dt does not make one more sub-step).
      sim.set_dt_limit(0.98 * ratios_[k] * levels_[k + 1].own_dt());
    }
    couple(k, coarser, true);
    if (sim.instability()) instability_ = sim.instability();
    if (instability_) return;
  } while (k > 0 && sim.time() < until);
}

// Level j's buffer particles sample the coarser level once per coarser step, where its step ended:
// the last sample is the start's, and the sub-steps blend the two in time.
void RefinedSimulation::refresh_samples(std::size_t j) {
  ++epoch_[j];
  const LevelFluid coarse(levels_[j - 1]);
  Simulation& sim = levels_[j];
  const std::int64_t epoch = epoch_[j];
  const double det = det_[j - 1];
  std::vector<BufferSample>& cache = samples_[j];
  const ParticleStore& s = sim.particles();
  std::uint32_t top = 0;
  for (std::size_t i = s.fluid_begin(); i < s.size(); ++i) top = std::max(top, s.id[i] + 1);
  if (cache.size() < top) cache.resize(top);
  std::vector<std::size_t> buffers;
  for (std::size_t i = s.boundary_count(); i < s.size(); ++i)
    if (s.kind[i] == kLevelBuffer) buffers.push_back(i);
  const std::vector<sph::CorrectedSample> samples = coarse.at(positions_of(s, buffers), det);
#pragma omp parallel for schedule(static)
  for (std::size_t b = 0; b < buffers.size(); ++b) {
    const std::size_t i = buffers[b];
    BufferSample& c = cache[s.id[i]];
    const sph::CorrectedSample& g = samples[b];
    const bool continued = c.epoch == epoch - 1 && c.found_b;
    for (int q = 0; q < 4; ++q) {
      c.a[q] = continued ? c.b[q] : float(g.value[q]);
      c.b[q] = float(g.value[q]);
    }
    c.found_b = g.neighbours > 0;
    c.found_a = continued || c.found_b;
    c.epoch = epoch;
  }
}

// Level k's particles sorted into their roles again, buffers from the coarser level (blended in
// time between its samples), passive ones from the finer level (now), and daughters for the
// coarser particles that came into the finer level's shell. Particles beyond the shell, and
// buffers the coarser level finds no fluid around, leave at the next step's sort.
void RefinedSimulation::couple(std::size_t k, const Span* coarser, bool spawn) {
  Simulation& sim = levels_[k];
  const sph::LevelRegion* own = k > 0 ? &regions_[k - 1] : nullptr;
  const sph::LevelRegion* finer = k + 1 < levels_.size() ? &regions_[k] : nullptr;
  const int dim = sim.params().dim;
  const double t = sim.time();
  const double w = coarser && coarser->t1 > coarser->t0 ? (t - coarser->t0) / (coarser->t1 - coarser->t0) : 1.0;
  Mothers mothers;
  LevelCounts& cnt = counts_[k];
  std::optional<LevelFluid> coarse_now, fine_now;
  if (coarser) coarse_now.emplace(levels_[k - 1]);
  if (finer) fine_now.emplace(levels_[k + 1]);
  std::vector<BufferSample>* cache = k > 0 ? &samples_[k] : nullptr;
  const std::int64_t epoch = epoch_[k];
  // A buffer particle's samples, taken now where it is new to the buffer since they were taken.
  auto samples_of = [&](const ParticleStore& s, std::size_t i, const double p[3], BufferSample& fresh) {
    BufferSample* c = s.id[i] < cache->size() ? &(*cache)[s.id[i]] : &fresh;
    if (c->epoch != epoch) {
      const sph::CorrectedSample g = coarse_now->at(p, det_[k - 1]);
      for (int q = 0; q < 4; ++q) c->a[q] = c->b[q] = float(g.value[q]);
      c->found_a = c->found_b = g.neighbours > 0;
      c->epoch = epoch;
    }
    return c;
  };
  const auto skipped = [](std::uint8_t kind) { // leaving; an open boundary's buffer
    return kind == kLevelLeaving || (is_buffer(kind) && kind != kLevelBuffer);
  };
  sim.edit_fluid([&](ParticleStore& s, std::vector<std::uint8_t>&) {
    const std::size_t nb = s.boundary_count(), n = s.size();
    // The roles first, and the finer level sampled at every passive particle at once.
    std::vector<sph::LevelRole> roles(n, sph::LevelRole::fluid);
#pragma omp parallel for schedule(static)
    for (std::size_t i = nb; i < n; ++i) {
      const double p[3] = {s.x[i], s.y[i], s.z[i]};
      if (!skipped(s.kind[i])) roles[i] = sph::level_role(own, finer, p);
    }
    std::vector<std::size_t> passive;
    std::vector<std::uint32_t> slot(fine_now ? n : 0);
    if (fine_now)
      for (std::size_t i = nb; i < n; ++i)
        if (!skipped(s.kind[i]) && !s.is_ghost(i) && roles[i] == sph::LevelRole::from_finer) {
          slot[i] = std::uint32_t(passive.size());
          passive.push_back(i);
        }
    const std::vector<sph::CorrectedSample> from_fine =
        fine_now ? fine_now->at(positions_of(s, passive), det_[k]) : std::vector<sph::CorrectedSample>{};
    std::uint64_t removed = 0, dry = 0, entered = 0, left = 0;
#pragma omp parallel for schedule(dynamic, 256) reduction(+ : removed, dry, entered, left)
    for (std::size_t i = nb; i < n; ++i) {
      const std::uint8_t kind = s.kind[i];
      if (skipped(kind)) continue;
      const double p[3] = {s.x[i], s.y[i], s.z[i]};
      const sph::LevelRole role = roles[i];
      BufferSample fresh;
      if (s.is_ghost(i)) {
        // Its owner sorts it and sends its values; here only its samples, as the owner takes them,
        // so that they are here when it crosses the cut.
        if (role == sph::LevelRole::from_coarser) samples_of(s, i, p, fresh);
        continue;
      }
      const bool was_level = is_level_particle(kind);
      switch (role) {
        case sph::LevelRole::outside: s.kind[i] = kLevelLeaving; ++removed; break;
        case sph::LevelRole::from_coarser: {
          left += was_level ? 0 : 1;
          const BufferSample* c = samples_of(s, i, p, fresh);
          s.kind[i] = kLevelBuffer;
          if (!c->found_a && !c->found_b) { s.kind[i] = kLevelLeaving; ++dry; break; }
          const double wb = !c->found_a ? 1.0 : !c->found_b ? 0.0 : w;
          float v[4];
          for (int q = 0; q < 4; ++q) v[q] = float((1 - wb) * c->a[q] + wb * c->b[q]);
          set_values(s, i, v, dim);
          break;
        }
        case sph::LevelRole::from_finer: {
          s.kind[i] = kLevelPassive;
          const sph::CorrectedSample& g = from_fine[slot[i]];
          if (g.neighbours > 0) {
            const float v[4] = {float(g.value[0]), float(g.value[1]), float(g.value[2]), float(g.value[3])};
            set_values(s, i, v, dim);
          }
          break;
        }
        case sph::LevelRole::fluid:
          if (was_level) { s.kind[i] = std::uint8_t(ParticleKind::fluid); entered += own ? 1 : 0; }
          break;
      }
    }
    const std::vector<double> all = sum_over_ranks({double(removed), double(dry), double(entered), double(left)});
    cnt.removed += std::uint64_t(all[0]);
    cnt.dry_removed += std::uint64_t(all[1]);
    cnt.entered += std::uint64_t(all[2]);
    cnt.left += std::uint64_t(all[3]);
    // Serial, in particle order: the coarser particles that came into the finer level's shell.
    if (finer) {
      std::vector<std::uint8_t>& within = within_[k];
      std::vector<double> changed;
      for (std::size_t i = nb; i < n; ++i) {
        if (skipped(s.kind[i]) || s.is_ghost(i)) continue;
        const double p[3] = {s.x[i], s.y[i], s.z[i]};
        if (s.id[i] >= within.size()) within.resize(std::size_t(s.id[i]) + 1, 0);
        const bool now = sph::within_fine_level(*finer, sph::box_depth(*finer, p), sim.params().dp, ratios_[k],
                                                within[s.id[i]]);
        if (spawn && now && !within[s.id[i]]) {
          ParticleRecord m;
          m.x = p[0]; m.y = p[1]; m.z = p[2];
          m.vx = s.vx[i]; m.vy = s.vy[i]; m.vz = s.vz[i];
          m.rho = s.rho[i];
          mothers.records.push_back(m);
          mothers.ids.push_back(s.id[i]);
        }
        if (now != bool(within[s.id[i]])) changed.insert(changed.end(), {double(s.id[i]), now ? 1.0 : 0.0});
      }
      share_within(k, changed);
    }
    return false; // the leaving go at the next sort
  });
  if (!finer) return;
  spawn_daughters(k + 1, mothers);
  // The finer level's guard looks at the daughters as they are sorted in.
  if (levels_[k + 1].instability()) instability_ = levels_[k + 1].instability();
}

// Each mother's ratio^dim daughters on level j, at the fine lattice's sites of its cell, with its
// velocity and density (a buffer's are set from the coarser level at the next coupling).
void RefinedSimulation::spawn_daughters(std::size_t j, const Mothers& mothers) {
  // The daughters' ids by their mothers' ids over every rank (the whole-domain run's numbering on
  // any rank count, and the order each cell keeps its particles in).
  std::vector<double> ids(mothers.ids.begin(), mothers.ids.end());
  std::vector<double> every;
  for (const std::vector<double>& part : from_every_rank(ids)) every.insert(every.end(), part.begin(), part.end());
  if (every.empty()) return;
  std::sort(every.begin(), every.end());
  Simulation& sim = levels_[j];
  const sph::LevelRegion* own = &regions_[j - 1];
  const sph::LevelRegion* finer = j + 1 < levels_.size() ? &regions_[j] : nullptr;
  const int dim = sim.params().dim, ratio = ratios_[j - 1];
  const double dp = levels_[j - 1].params().dp;
  const int per = sph::daughter_count(ratio, dim);
  sim.edit_fluid([&](ParticleStore& s, std::vector<std::uint8_t>& remove) {
    for (std::size_t q_m = 0; q_m < mothers.ids.size(); ++q_m) {
      const ParticleRecord& m = mothers.records[q_m];
      const double p[3] = {m.x, m.y, m.z};
      const auto rank_of = std::uint32_t(std::lower_bound(every.begin(), every.end(), double(mothers.ids[q_m])) - every.begin());
      for (int d = 0; d < per; ++d) {
        double q[3];
        sph::daughter_position(p, dp, ratio, dim, d, q);
        const sph::LevelRole role = sph::level_role(own, finer, q);
        s.x.push_back(q[0]); s.y.push_back(q[1]); s.z.push_back(q[2]);
        s.vx.push_back(m.vx); s.vy.push_back(m.vy); s.vz.push_back(m.vz);
        s.rho.push_back(m.rho);
        s.id.push_back(next_id_[j] + rank_of * std::uint32_t(per) + std::uint32_t(d));
        s.kind.push_back(role == sph::LevelRole::fluid        ? std::uint8_t(ParticleKind::fluid)
                         : role == sph::LevelRole::from_finer ? kLevelPassive
                         : role == sph::LevelRole::outside    ? kLevelLeaving
                                                              : kLevelBuffer);
        if (!s.ghost.empty()) s.ghost.push_back(0);
        remove.push_back(0);
      }
    }
    return true;
  });
  next_id_[j] += std::uint32_t(every.size()) * std::uint32_t(per);
  counts_[j].spawned += every.size() * std::uint64_t(per);
}

std::size_t RefinedSimulation::finest_level_at(const double p[3]) const {
  std::size_t k = 0;
  while (k < regions_.size() && sph::box_depth(regions_[k], p) >= 0) ++k;
  return k;
}

std::uint64_t RefinedSimulation::particle_steps() const {
  std::uint64_t n = 0;
  for (std::uint64_t v : particle_steps_) n += v;
  return n;
}

double RefinedSimulation::fluid_mass() const {
  double m = 0;
  for (const Simulation& l : levels_) {
    const ParticleStore& s = l.particles();
    std::size_t fluid = 0;
    for (std::size_t i = s.fluid_begin(); i < s.size(); ++i)
      fluid += s.kind[i] == std::uint8_t(ParticleKind::fluid) && !s.is_ghost(i) ? 1 : 0;
    m += double(fluid) * double(l.params().mass_fluid);
  }
  return sum_over_ranks(m);
}

RefinedSimulation make_refined_simulation(const CaseConfig& c) {
  BuiltLevels built = build_levels(c);
  return make_refined_simulation(built);
}

RefinedSimulation make_refined_simulation(BuiltLevels& built) {
  std::vector<Simulation> levels;
  for (BuiltCase& b : built.levels)
    levels.emplace_back(b.physics, std::move(b.particles), b.domain, b.open_boundaries,
                        b.bodies.bodies.empty() ? nullptr : &b.bodies);
  return RefinedSimulation(std::move(levels), built);
}

RefinedSimulation make_refined_simulation(const BuiltLevels& built, std::vector<LevelStart> starts,
                                          const RefinedState& state) {
  if (starts.size() != built.levels.size()) throw std::invalid_argument("a checkpoint of another number of levels");
  std::vector<Simulation> levels;
  for (std::size_t k = 0; k < starts.size(); ++k) {
    const BuiltCase& b = built.levels[k];
    LevelStart& l = starts[k];
    levels.emplace_back(b.physics, std::move(l.particles), b.domain, l.clock, std::move(l.history), b.open_boundaries,
                        b.bodies.bodies.empty() ? nullptr : &b.bodies, l.body_state);
  }
  return RefinedSimulation(std::move(levels), built, state);
}

} // namespace froude
