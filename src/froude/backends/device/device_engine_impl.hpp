// The device engine, included once per device system: by device_engine_omp.cpp (g++, Thrust's
// OpenMP system) and device_engine_cuda.cu (nvcc), each defining FROUDE_DEVICE_NS. Every loop is
// a Thrust algorithm over a FROUDE_HD functor; the physics inside are the sph/ functions the
// CPU loops use. No loop here touches host memory.
#include "froude/backends/device/device_bodies.hpp"
#include "froude/backends/device/device_mdbc.hpp"
#include "froude/backends/device/device_open_boundaries.hpp"
#include "froude/backends/device/device_pair_pass.hpp"
#include "froude/backends/device/device_state.hpp"

namespace froude::device::FROUDE_DEVICE_NS {
namespace {

class DeviceEngine final : public Backend, DeviceState {
public:
  DeviceEngine(const EngineStart& st, std::string name) : DeviceState(st), skin_(st.skin), name_(std::move(name)) {
    const ParticleStore& s = host_;
    // The walls' surfaces: the pair terms use them for the no-slip and normal-only wall viscosities.
    surfaces_ = !s.wall_nx.empty() && nb_ > 0 &&
                ((prm_.viscosity == ViscosityType::laminar && prm_.morris_no_slip) || prm_.wall_viscosity_normal_only);
    // The walls' ranges (the host sorted them by cell; with floating bodies, sort_walls after every step).
    wall_ranges(cell_);
  }

  const char* name() const override { return "device"; }
  const char* instruction_set() const override { return "device"; }
  std::string device_name() const override { return name_; }

  HostArrays host_arrays() const override { return host_view(); }

  // Floating bodies' particles moved: the walls sorted by cell again (stable), carrying what
  // follows a wall particle.
  void sort_walls() override {
    if (nb_ == 0) return;
    stale_ = true;
    sort_wall_range();
  }

  bool flag_particles(const std::uint8_t* zone_remove) override {
    stale_ = true;
    flag_.resize(n_ - nb_);
    if (zone_remove) zone_remove_.assign(zone_remove, zone_remove + (n_ - nb_));
    const bool removals = zone_remove || zones_flagged_; // the host's, or update_zones' own
    zones_flagged_ = false;
    const FlagParticle f{raw(f_.x), raw(f_.y), raw(f_.z), raw(cell_), Corners{grid_}, raw(f_.vx), raw(f_.vy), raw(f_.vz), raw(f_.rho),
                         raw(flag_), removals ? raw(zone_remove_) : nullptr, raw(f_.kind), nb_,
                         sph::particle_guard(prm_, grid_.plane_lo, grid_.plane_hi, grid_.periodic), ghost()};
    const int bad = thrust::transform_reduce(thrust::device, thrust::counting_iterator<Index>(0),
                                             thrust::counting_iterator<Index>(n_), f, 0, thrust::plus<int>());
    return bad > 0;
  }

  void keep_all() override {
    stale_ = true;
    thrust::fill(flag_.begin(), flag_.end(), std::uint8_t(keep));
  }

  std::size_t sort_fluid(bool carry_start) override {
    stale_ = true;
    return sort(carry_start);
  }

  // mDBC: the walls' surfaces live here, so the ghost sums run here too.
  bool correct_boundaries(const std::vector<MdbcBodyFrame>& frames, MdbcCounts& counts) override {
    if (nb_ == 0 || f_.wall_nx.size() != nb_) return false; // no walls, or no surfaces: the host says why
    stale_ = true;
    counts = mdbc(frames);
    return true;
  }

  std::vector<BodyCellLoad> body_cell_loads(const std::vector<BodyLoadFrame>& frames) const override {
    if (bodies_ == 0) return {};
    const BodyParticleLoad view{Corners{grid_}, nullptr, ghost(), raw(f_.body), raw(f_.body_lx), raw(f_.body_ly), raw(f_.body_lz), raw(f_.x), raw(f_.y),
                                raw(f_.z), raw(ax_), raw(ay_), raw(az_), raw(cell_)};
    return body_load_sums(view, nb_, bodies_, frames);
  }

  void move_bodies(const std::vector<RigidPose>& poses) override {
    if (bodies_ == 0) return;
    stale_ = true;
    const dvec<RigidPose> pose(poses.begin(), poses.end());
    thrust::for_each_n(thrust::device, thrust::counting_iterator<Index>(0), nb_,
                       MoveBody{Corners{grid_}, raw(pose), raw(f_.body), raw(f_.body_lx), raw(f_.body_ly), raw(f_.body_lz), raw(cell_), raw(f_.x),
                                raw(f_.y), raw(f_.z), raw(f_.vx), raw(f_.vy), raw(f_.vz), prm_.dim == 2});
  }

  float max_body_speed() const override {
    if (bodies_ == 0) return 0.f;
    const BodySpeedSquared v2{raw(f_.body), raw(f_.vx), raw(f_.vy), raw(f_.vz)};
    return std::sqrt(thrust::transform_reduce(thrust::device, thrust::counting_iterator<Index>(0),
                                              thrust::counting_iterator<Index>(nb_), v2, 0.f, MaxOf{}));
  }

  void hold_buffers() override {
    stale_ = true;
    thrust::for_each_n(thrust::device, thrust::counting_iterator<Index>(nb_), n_ - nb_,
                       HoldBuffer{raw(f_.kind), raw(ax_), raw(ay_), raw(az_), raw(drho_), prm_.gravity[0],
                                  prm_.gravity[1], prm_.gravity[2]});
  }

  // Open boundaries (device_open_boundaries.hpp).
  bool fluid_fractions(const std::vector<double>& points, std::vector<double>& fractions) override {
    const dvec<double> pts(points.begin(), points.end());
    dvec<double> out(points.size() / 3);
    with_dim_and_kernel([&](auto dim, const auto& kern) {
      thrust::for_each_n(thrust::device, thrust::counting_iterator<Index>(0), out.size(),
                         FluidFractionAt<decltype(dim)::value, std::decay_t<decltype(kern)>>{
                             make_pass<decltype(dim)::value>(kern), raw(f_.kind), raw(pts), raw(out)});
    });
    down(fractions, out);
    return true;
  }

  bool assign_buffers(const std::vector<sph::BufferZone>& zones, const std::vector<double>& table,
                      const sph::BufferConstants& constants) override {
    stale_ = true;
    const dvec<sph::BufferZone> z(zones.begin(), zones.end());
    const dvec<double> t(table.begin(), table.end());
    with_dim_and_kernel([&](auto dim, const auto& kern) {
      thrust::for_each_n(thrust::device, thrust::counting_iterator<Index>(nb_), n_ - nb_,
                         AssignBuffer<decltype(dim)::value, std::decay_t<decltype(kern)>>{
                             make_pass<decltype(dim)::value>(kern), raw(z), int(zones.size()), t.empty() ? nullptr : raw(t), constants,
                             raw(f_.kind), ghost(), raw(f_.vx), raw(f_.vy), raw(f_.vz), raw(f_.rho)});
    });
    return true;
  }

  bool update_zones(const std::vector<sph::BufferZone>& zones, double level_tolerance, std::uint64_t next_id,
                    const sph::CreationOrder& order, sph::ZoneCounts& counts) override {
    stale_ = true;
    const Index m = n_ - nb_;
    const dvec<sph::BufferZone> z(zones.begin(), zones.end());
    step_.resize(m);
    zone_remove_.resize(m);
    thrust::for_each_n(thrust::device, thrust::counting_iterator<Index>(nb_), m,
                       ZoneUpdate{Corners{grid_}, raw(z), int(z.size()), level_tolerance, raw(f_.x), raw(f_.y),
                                  raw(f_.z), raw(cell_), raw(f_.kind), ghost(), raw(zone_remove_), raw(step_), nb_});
    zones_flagged_ = true;
    auto count = [&](std::uint8_t a) {
      return std::uint64_t(thrust::count_if(thrust::device, step_.begin(), step_.end(), StepIs{a}));
    };
    counts.removed = count(sph::zone_removes);
    counts.converted = count(sph::zone_converts);
    counts.released = std::uint64_t(thrust::count_if(thrust::device, step_.begin(), step_.end(), StepIsRelease{}));
    create_released(z, next_id, order, counts);
    return true;
  }

  void take_host(unsigned edits) override { take_from_host(edits); }

  PassStats pair_pass(const std::uint8_t* skip_column) override {
    stale_ = true;
    if (skip_column) skip_.assign(skip_column, skip_column + grid_.n[0]);
    else skip_.clear();
    forces();
    return {visc_max_, pairs_, pairs_}; // every pair evaluated is in the support: no SIMD lanes
  }

  float max_force_squared() const override {
    const ForceSquared f2{raw(ax_), raw(ay_), raw(az_), prm_.gravity[0], prm_.gravity[1], prm_.gravity[2], ghost()};
    return thrust::transform_reduce(thrust::device, thrust::counting_iterator<Index>(nb_),
                                    thrust::counting_iterator<Index>(n_), f2, 0.f, MaxOf{});
  }

  float max_fluid_speed() const override {
    const SpeedSquared v2{raw(f_.vx), raw(f_.vy), raw(f_.vz), ghost()};
    return std::sqrt(thrust::transform_reduce(thrust::device, thrust::counting_iterator<Index>(nb_),
                                              thrust::counting_iterator<Index>(n_), v2, 0.f, MaxOf{}));
  }

  void save_start() override {
    stale_ = true;
    x0_ = f_.x; y0_ = f_.y; z0_ = f_.z; vx0_ = f_.vx; vy0_ = f_.vy; vz0_ = f_.vz; rho0_ = f_.rho;
  }

  void update(UpdateStage stage, double dt) override {
    stale_ = true;
    const sph::UpdateConstants c = sph::update_constants(prm_, nb_, dt);
    const auto first = thrust::counting_iterator<Index>(0);
    switch (stage) {
      case UpdateStage::symplectic_predict:
        thrust::for_each_n(thrust::device, first, n_, sph::SymplecticPredict<float>{state(), c});
        break;
      case UpdateStage::symplectic_correct:
        thrust::for_each_n(thrust::device, first, n_, sph::SymplecticCorrect<float>{state(), c});
        break;
      case UpdateStage::verlet:
      case UpdateStage::verlet_euler:
        if (!have_history_) { // first step: the previous state is the initial one
          vx0_ = f_.vx; vy0_ = f_.vy; vz0_ = f_.vz; rho0_ = f_.rho;
          have_history_ = true;
        }
        thrust::for_each_n(thrust::device, first, n_, sph::VerletUpdate<float>{state(), c, stage == UpdateStage::verlet_euler});
        break;
    }
  }

  void wrap_periodic() override {
    if (!grid_.periodic[0] && !grid_.periodic[1] && !grid_.periodic[2]) return;
    stale_ = true;
    WrapPeriodic w{raw(f_.x), raw(f_.y), raw(f_.z), raw(cell_), Corners{grid_}, {}, {}, {}};
    for (int a = 0; a < 3; ++a) {
      w.periodic[a] = grid_.periodic[a];
      w.lo[a] = grid_.plane_lo[a];
      w.hi[a] = grid_.plane_hi[a];
    }
    thrust::for_each_n(thrust::device, thrust::counting_iterator<Index>(nb_), n_ - nb_, w);
  }

  void reflect_at_mirrors() override {
    dvec<float>* pos[3] = {&f_.x, &f_.y, &f_.z};
    dvec<float>* vel[3] = {&f_.vx, &f_.vy, &f_.vz};
    dvec<float>* vel0[3] = {&vx0_, &vy0_, &vz0_};
    const bool history = prm_.integrator == IntegratorType::verlet && vx0_.size() == n_;
    for (int a = 0; a < 3; ++a) {
      if (!grid_.mirrored(a)) continue;
      stale_ = true;
      thrust::for_each_n(thrust::device, thrust::counting_iterator<Index>(nb_), n_ - nb_,
                         ReflectAtMirror{raw(*pos[a]), raw(*vel[a]), history ? raw(*vel0[a]) : nullptr, raw(cell_),
                                         Corners{grid_}, a, grid_.mirror_lo[a], grid_.mirror_hi[a], grid_.plane_lo[a],
                                         grid_.plane_hi[a]});
    }
  }

  double bytes_per_particle() const override { return bytes(); }
  std::uint64_t host_copies() const override { return copies_; }
  std::size_t owned_count() const override {
    return n_ - (f_.ghost.empty() ? 0 : Index(thrust::count(thrust::device, f_.ghost.begin(), f_.ghost.end(), std::uint8_t(1))));
  }

private:
  // A partitioned run's ghost marks (null: the whole domain).
  const std::uint8_t* ghost() const { return f_.ghost.empty() ? nullptr : raw(f_.ghost); }

  sph::IntegratorArrays<float> state() {
    return {raw(f_.x), raw(f_.y), raw(f_.z), raw(f_.vx), raw(f_.vy), raw(f_.vz), raw(f_.rho),
            raw(x0_), raw(y0_), raw(z0_), raw(vx0_), raw(vy0_), raw(vz0_), raw(rho0_),
            raw(ax_), raw(ay_), raw(az_), raw(drho_)};
  }

  // The pair pass over the current state (also mDBC's neighbour walk).
  template <int Dim, class Kernel>
  PairPass<Dim, Kernel> make_pass(const Kernel& kern) {
    sph::PairConstants k = sph::make_pair_constants(prm_);
    k.morris = k.morris && surfaces_;
    k.normal_viscosity = k.normal_viscosity && surfaces_;
    const sph::NeighbourModel wm = k.normal_viscosity ? sph::NeighbourModel::wall_normal_only
                                   : k.morris         ? sph::NeighbourModel::wall_no_slip
                                                      : sph::NeighbourModel::wall;
    const bool mdbc = prm_.boundary == BoundaryModel::mdbc && wvx_.size() == nb_ && nb_ > 0;
    const Particles p{raw(f_.x), raw(f_.y), raw(f_.z), raw(f_.vx), raw(f_.vy), raw(f_.vz), raw(f_.rho),
                      surfaces_ ? raw(f_.wall_nx) : nullptr, surfaces_ ? raw(f_.wall_ny) : nullptr,
                      surfaces_ ? raw(f_.wall_nz) : nullptr, surfaces_ ? raw(f_.wall_dist) : nullptr, raw(cell_),
                      mdbc ? raw(wvx_) : nullptr, mdbc ? raw(wvy_) : nullptr, mdbc ? raw(wvz_) : nullptr,
                      bodies_ > 0 ? raw(f_.body) : nullptr, raw(f_.kind)};
    return {k, kern, grid_, nb_, p, raw(fluid_begin_), raw(wall_begin_), wm, prm_.boundary == BoundaryModel::dbc,
            float(skin_), raw(ax_), raw(ay_), raw(az_), raw(drho_), visc(), pairs_per(),
            skip_.empty() ? nullptr : raw(skip_)};
  }

  // Calls run(dimension, kernel) for the run's dimension (a std::integral_constant) and kernel.
  template <class Run>
  void with_dim_and_kernel(Run&& run) {
    const bool wendland = prm_.kernel == sph::KernelType::wendland;
    if (prm_.dim == 2) {
      if (wendland) run(std::integral_constant<int, 2>{}, sph::WendlandKernel::make(2, prm_.h));
      else run(std::integral_constant<int, 2>{}, sph::CubicSplineKernel::make(2, prm_.h));
    } else {
      if (wendland) run(std::integral_constant<int, 3>{}, sph::WendlandKernel::make(3, prm_.h));
      else run(std::integral_constant<int, 3>{}, sph::CubicSplineKernel::make(3, prm_.h));
    }
  }

  // mDBC on the device (device_mdbc.hpp): every wall's density and pair-term velocity.
  MdbcCounts mdbc(const std::vector<MdbcBodyFrame>& frames) {
    for (auto* v : {&wvx_, &wvy_, &wvz_}) v->resize(nb_);
    outcome_.resize(nb_);
    const dvec<MdbcBodyFrame> fr(frames.begin(), frames.end());
    const bool dry_moves = prm_.mdbc_dry_moves_with_fluid && prm_.wall_slip != WallSlip::own;
    with_dim_and_kernel([&](auto dim, const auto& kern) {
      constexpr int Dim = decltype(dim)::value;
      using Kernel = std::decay_t<decltype(kern)>;
      const MdbcFromGhost<Dim, Kernel> f{make_pass<Dim>(kern), sph::mdbc_settings(prm_), raw(f_.wall_nx), raw(f_.wall_ny), raw(f_.wall_nz),
                                         raw(f_.wall_dist), bodies_ > 0 ? raw(f_.body) : nullptr, ghost(), raw(fr), dry_moves, raw(f_.rho),
                                         raw(wvx_), raw(wvy_), raw(wvz_), raw(outcome_)};
      thrust::for_each_n(thrust::device, thrust::counting_iterator<Index>(0), nb_, f);
    });
    auto count = [&](std::uint8_t o) {
      return std::uint64_t(thrust::count_if(thrust::device, outcome_.begin(), outcome_.end(), OutcomeIs{o}));
    };
    const std::uint64_t moved = count(sph::mdbc_dry_in_fluid);
    return {count(sph::mdbc_first_order), count(sph::mdbc_shepard), count(sph::mdbc_dry) + moved, moved};
  }

  // The per-particle viscous dt term and pair count of the last pass live in the scratch buffer
  // (n doubles: floats [0, n), counts [n, 2n)), which the sort uses only between passes.
  float* visc() { return reinterpret_cast<float*>(raw(scratch_)); }
  std::uint32_t* pairs_per() { return reinterpret_cast<std::uint32_t*>(raw(scratch_)) + n_; }

  // Both pair passes of a step come here: forces, density rates, the viscous dt term, pairs.
  void forces() {
    for (auto* v : {&ax_, &ay_, &az_, &drho_}) v->resize(n_);
    if (scratch_.size() < n_) scratch_.resize(n_);
    with_dim_and_kernel([&](auto dim, const auto& kern) {
      thrust::for_each_n(thrust::device, thrust::counting_iterator<Index>(0), n_, make_pass<decltype(dim)::value>(kern));
    });
    std::uint32_t* counts = pairs_per();
    pairs_ = thrust::reduce(thrust::device, counts, counts + n_, std::uint64_t(0), SumOf{});
    visc_max_ = thrust::reduce(thrust::device, visc(), visc() + n_, 0.f, MaxOf{});
  }

  // The particles the zones' releases create (after the fluid; the next sort orders them), numbered
  // in their parents' (sorted cell, id) order over every sub-domain, as the host numbers them.
  void create_released(const dvec<sph::BufferZone>& zones, std::uint64_t next_id, const sph::CreationOrder& order,
                       sph::ZoneCounts& counts) {
    const Index m = n_ - nb_;
    dvec<Index> parent(m);
    const auto first = thrust::counting_iterator<Index>(0);
    parent.resize(Index(thrust::copy_if(thrust::device, first, first + long(m), step_.begin(), parent.begin(),
                                        StepIs{sph::zone_releases_and_creates}) - parent.begin()));
    const Index c = parent.size();
    dvec<std::uint32_t> above(c); // the first cell range beginning past the parent
    thrust::upper_bound(thrust::device, fluid_begin_.begin(), fluid_begin_.end(), parent.begin(), parent.end(),
                        above.begin());
    dvec<std::uint64_t> keys(c);
    thrust::transform(thrust::device, thrust::make_zip_iterator(thrust::make_tuple(parent.begin(), above.begin())),
                      thrust::make_zip_iterator(thrust::make_tuple(parent.end(), above.end())), keys.begin(),
                      CreationKey{raw(f_.id), nb_});
    thrust::stable_sort_by_key(thrust::device, keys.begin(), keys.end(), parent.begin());
    std::vector<std::uint64_t> index(c);
    for (Index j = 0; j < c; ++j) index[j] = j;
    counts.created_everywhere = c;
    if (order) {
      std::vector<std::uint64_t> host_keys;
      down(host_keys, keys);
      counts.created_everywhere = order(host_keys, index);
    }
    if (c == 0) return;
    const dvec<std::uint64_t> dindex(index.begin(), index.end());
    const Index was = n_;
    resize_all(n_ + c);
    flag_.resize(n_ - nb_, keep);
    zone_remove_.resize(n_ - nb_, 0);
    thrust::for_each_n(thrust::device, first, c,
                       CreateParticle{Corners{grid_}, raw(zones), raw(parent), raw(step_), raw(dindex), next_id, nb_, was,
                                      raw(f_.x), raw(f_.y), raw(f_.z), raw(f_.vx), raw(f_.vy), raw(f_.vz), raw(f_.rho),
                                      raw(f_.id), raw(cell_), raw(f_.kind)});
  }

  // The walls' cell ranges from their (sorted) cells.
  void wall_ranges(const dvec<std::uint32_t>& cells) {
    const std::uint32_t ncell = std::uint32_t(grid_.cell_count());
    wall_begin_.resize(ncell + 1);
    thrust::lower_bound(thrust::device, cells.begin(), cells.begin() + long(nb_), thrust::counting_iterator<std::uint32_t>(0),
                        thrust::counting_iterator<std::uint32_t>(ncell + 1), wall_begin_.begin());
  }

  // The walls by the cell they are in now (stable), everything a wall particle carries following.
  void sort_wall_range() {
    const std::uint32_t ncell = std::uint32_t(grid_.cell_count());
    key_.resize(nb_);
    perm_.resize(nb_);
    const CellKey ck{Corners{grid_}, raw(f_.x), raw(f_.y), raw(f_.z), raw(cell_), nullptr, 0, ncell};
    thrust::for_each_n(thrust::device, thrust::counting_iterator<Index>(0), nb_, WriteKey{ck, raw(key_)});
    thrust::sequence(thrust::device, perm_.begin(), perm_.end());
    thrust::stable_sort_by_key(thrust::device, key_.begin(), key_.end(), perm_.begin());
    const bool carry_x0 = x0_.size() == n_;
    permute_particles(Range::walls, perm_, true, true);
    thrust::for_each_n(thrust::device, thrust::counting_iterator<Index>(0), nb_,
                       Rebase{Corners{grid_}, raw(f_.x), raw(f_.y), raw(f_.z), carry_x0 ? raw(x0_) : nullptr,
                              carry_x0 ? raw(y0_) : nullptr, carry_x0 ? raw(z0_) : nullptr, raw(cell_), raw(key_), 0});
    wall_ranges(cell_);
  }

  // Counting order by cell (stable: the order does not depend on the thread count), flagged
  // particles last and dropped; carry_start also reorders the Symplectic start-of-step state.
  // Returns the particles dropped.
  std::size_t sort(bool carry_start) {
    const Index m = n_ - nb_;
    const std::uint32_t ncell = std::uint32_t(grid_.cell_count());
    key_.resize(m);
    perm_.resize(m);
    const CellKey ck{Corners{grid_}, raw(f_.x), raw(f_.y), raw(f_.z), raw(cell_), raw(flag_), nb_, ncell};
    thrust::for_each_n(thrust::device, thrust::counting_iterator<Index>(0), m, WriteKey{ck, raw(key_)});
    thrust::sequence(thrust::device, perm_.begin(), perm_.end());
    thrust::stable_sort_by_key(thrust::device, key_.begin(), key_.end(), perm_.begin());
    // The cells go along as they were: the offsets are rebased from them below.
    const bool carry_x0 = carry_start && x0_.size() == n_;
    permute_particles(Range::fluid, perm_, carry_x0, carry_start || prm_.integrator == IntegratorType::verlet);
    fluid_begin_.resize(ncell + 1);
    thrust::lower_bound(thrust::device, key_.begin(), key_.end(), thrust::counting_iterator<std::uint32_t>(0),
                        thrust::counting_iterator<std::uint32_t>(ncell + 1), fluid_begin_.begin());
    const Index kept = fluid_begin_[ncell];
    thrust::for_each_n(thrust::device, thrust::counting_iterator<Index>(0), kept,
                       Rebase{Corners{grid_}, raw(f_.x), raw(f_.y), raw(f_.z), carry_x0 ? raw(x0_) : nullptr,
                              carry_x0 ? raw(y0_) : nullptr, carry_x0 ? raw(z0_) : nullptr, raw(cell_), raw(key_), nb_});
    if (kept == m) return 0;
    // Open-boundary removals are counted there, and particles another sub-domain took are not lost.
    const Index not_lost = Index(thrust::count_if(thrust::device, flag_.begin(), flag_.end(), IsNotLost{}));
    resize_all(nb_ + kept);
    flag_.assign(kept, keep);
    return m - kept - std::min(not_lost, m - kept);
  }

  double skin_;
  std::string name_;
  bool surfaces_ = false;
  bool zones_flagged_ = false; // update_zones set zone_remove_ for the next flag_particles
  dvec<std::uint16_t> step_;   // per fluid particle: update_zones' action | zone << 3
  std::uint64_t pairs_ = 0;
  float visc_max_ = 0.f; // max over particles of the last pass's viscous dt term
};

} // namespace

std::unique_ptr<Backend> make_device_engine(const EngineStart& start, std::string name) {
  return std::make_unique<DeviceEngine>(start, std::move(name));
}

} // namespace froude::device::FROUDE_DEVICE_NS

