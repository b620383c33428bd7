// The device engine, included once per device system: by device_engine_omp.cpp (g++, Thrust's
// OpenMP system) and device_engine_cuda.cu (nvcc), each defining FROUDE_DEVICE_NS. Every loop is
// a Thrust algorithm over a FROUDE_HD functor; the physics inside are the sph/ functions the
// CPU loops use. No loop here touches host memory.
#include "froude/backends/device/device_bodies.hpp"
#include "froude/backends/device/device_common.hpp"
#include "froude/backends/device/device_functors.hpp"
#include "froude/backends/device/device_mdbc.hpp"
#include "froude/backends/device/device_pair_pass.hpp"

namespace froude::device::FROUDE_DEVICE_NS {
namespace {

class DeviceEngine final : public Backend {
public:
  DeviceEngine(const EngineStart& st, std::string name)
      : prm_(*st.prm), grid_(*st.grid), skin_(st.skin), name_(std::move(name)), host_(std::move(*st.store)),
        host_wall_cells_(std::move(*st.wall_cells)) {
    const ParticleStore& s = host_;
    nb_ = s.boundary_count();
    n_ = s.size();
    upload_positions(s);
    upload(vx_, s.vx); upload(vy_, s.vy); upload(vz_, s.vz); upload(rho_, s.rho);
    upload(id_, s.id); upload(kind_, s.kind);
    // The walls' surfaces travel with them (mDBC and the output read them on the host); the pair
    // terms use them for the no-slip and normal-only wall viscosities.
    const bool have_surfaces = !s.wall_nx.empty() && nb_ > 0;
    surfaces_ = have_surfaces &&
                ((prm_.viscosity == ViscosityType::laminar && prm_.morris_no_slip) || prm_.wall_viscosity_normal_only);
    if (have_surfaces) { upload(nx_, s.wall_nx); upload(ny_, s.wall_ny); upload(nz_, s.wall_nz); upload(d_, s.wall_dist); }
    if (s.has_bodies()) {
      upload(body_, s.body); upload(lx_, s.body_lx); upload(ly_, s.body_ly); upload(lz_, s.body_lz);
      for (std::uint16_t b : s.body) bodies_ = std::max<std::uint32_t>(bodies_, b);
    }
    if (!st.previous->vx.empty()) {
      upload(vx0_, st.previous->vx); upload(vy0_, st.previous->vy); upload(vz0_, st.previous->vz);
      upload(rho0_, st.previous->rho);
      have_history_ = true;
    }
    // The walls' ranges (the host sorted them by cell; with floating bodies, sort_walls after every step).
    wall_ranges(cell_);
    flag_.assign(n_ - nb_, keep);
    stale_ = true;
  }

  const char* name() const override { return "device"; }
  const char* instruction_set() const override { return "device"; }
  std::string device_name() const override { return name_; }

  HostArrays host_arrays() const override {
    if (stale_) download();
    stale_ = false;
    return {&host_, &host_fluid_cells_, &host_wall_cells_, &host_exclude_, &host_x0_, &host_y0_, &host_z0_,
            &host_vx0_, &host_vy0_, &host_vz0_, &host_rho0_, &host_ax_, &host_ay_, &host_az_, &host_drho_, &host_wall_v_};
  }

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
    const FlagParticle f{raw(x_), raw(y_), raw(z_), raw(cell_), Corners{grid_}, raw(vx_), raw(vy_), raw(vz_), raw(rho_),
                         raw(flag_), zone_remove ? raw(zone_remove_) : nullptr, nb_,
                         sph::particle_guard(prm_, grid_.plane_lo, grid_.plane_hi, grid_.periodic)};
    const int bad = thrust::transform_reduce(thrust::device, thrust::counting_iterator<Index>(0),
                                             thrust::counting_iterator<Index>(n_), f, 0, thrust::plus<int>());
    return bad > 0;
  }

  void keep_all() override { thrust::fill(flag_.begin(), flag_.end(), std::uint8_t(keep)); }

  std::size_t sort_fluid(bool carry_start) override {
    stale_ = true;
    return sort(carry_start);
  }

  // mDBC: the walls' surfaces live here, so the ghost sums run here too.
  bool correct_boundaries(const std::vector<MdbcBodyFrame>& frames, MdbcCounts& counts) override {
    if (nb_ == 0 || nx_.size() != nb_) return false; // no walls, or no surfaces: the host says why
    stale_ = true;
    counts = mdbc(frames);
    return true;
  }

  std::vector<BodyCellLoad> body_cell_loads(const std::vector<BodyLoadFrame>& frames) const override {
    if (bodies_ == 0) return {};
    const BodyParticleLoad view{Corners{grid_}, nullptr, raw(body_), raw(lx_), raw(ly_), raw(lz_), raw(x_), raw(y_),
                                raw(z_), raw(ax_), raw(ay_), raw(az_), raw(cell_)};
    return body_load_sums(view, nb_, bodies_, frames);
  }

  void move_bodies(const std::vector<RigidPose>& poses) override {
    if (bodies_ == 0) return;
    stale_ = true;
    const dvec<RigidPose> pose(poses.begin(), poses.end());
    thrust::for_each_n(thrust::device, thrust::counting_iterator<Index>(0), nb_,
                       MoveBody{Corners{grid_}, raw(pose), raw(body_), raw(lx_), raw(ly_), raw(lz_), raw(cell_), raw(x_),
                                raw(y_), raw(z_), raw(vx_), raw(vy_), raw(vz_), prm_.dim == 2});
  }

  float max_body_speed() const override {
    if (bodies_ == 0) return 0.f;
    const BodySpeedSquared v2{raw(body_), raw(vx_), raw(vy_), raw(vz_)};
    return std::sqrt(thrust::transform_reduce(thrust::device, thrust::counting_iterator<Index>(0),
                                              thrust::counting_iterator<Index>(nb_), v2, 0.f, MaxOf{}));
  }

  void hold_buffers() override {
    stale_ = true;
    thrust::for_each_n(thrust::device, thrust::counting_iterator<Index>(nb_), n_ - nb_,
                       HoldBuffer{raw(kind_), raw(ax_), raw(ay_), raw(az_), raw(drho_), prm_.gravity[0],
                                  prm_.gravity[1], prm_.gravity[2]});
  }

  void take_host(unsigned edits) override {
    if (edits & fluid_appended) append_from_host();
    if (edits & fluid_values) fluid_values_from_host();
  }

  // Partitioned runs are refused on the device: no column to skip.
  PassStats pair_pass(const std::uint8_t*) override {
    stale_ = true;
    forces();
    return {visc_max_, pairs_, pairs_}; // every pair evaluated is in the support: no SIMD lanes
  }

  float max_force_squared() const override {
    const ForceSquared f2{raw(ax_), raw(ay_), raw(az_), prm_.gravity[0], prm_.gravity[1], prm_.gravity[2]};
    return thrust::transform_reduce(thrust::device, thrust::counting_iterator<Index>(nb_),
                                    thrust::counting_iterator<Index>(n_), f2, 0.f, MaxOf{});
  }

  float max_fluid_speed() const override {
    const SpeedSquared v2{raw(vx_), raw(vy_), raw(vz_)};
    return std::sqrt(thrust::transform_reduce(thrust::device, thrust::counting_iterator<Index>(nb_),
                                              thrust::counting_iterator<Index>(n_), v2, 0.f, MaxOf{}));
  }

  void save_start() override {
    stale_ = true;
    x0_ = x_; y0_ = y_; z0_ = z_; vx0_ = vx_; vy0_ = vy_; vz0_ = vz_; rho0_ = rho_;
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
          vx0_ = vx_; vy0_ = vy_; vz0_ = vz_; rho0_ = rho_;
          have_history_ = true;
        }
        thrust::for_each_n(thrust::device, first, n_, sph::VerletUpdate<float>{state(), c, stage == UpdateStage::verlet_euler});
        break;
    }
  }

  void wrap_periodic() override {
    if (!grid_.periodic[0] && !grid_.periodic[1] && !grid_.periodic[2]) return;
    stale_ = true;
    WrapPeriodic w{raw(x_), raw(y_), raw(z_), raw(cell_), Corners{grid_}, {}, {}, {}};
    for (int a = 0; a < 3; ++a) {
      w.periodic[a] = grid_.periodic[a];
      w.lo[a] = grid_.plane_lo[a];
      w.hi[a] = grid_.plane_hi[a];
    }
    thrust::for_each_n(thrust::device, thrust::counting_iterator<Index>(nb_), n_ - nb_, w);
  }

  void reflect_at_mirrors() override {
    dvec<float>* pos[3] = {&x_, &y_, &z_};
    dvec<float>* vel[3] = {&vx_, &vy_, &vz_};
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

  double bytes_per_particle() const override {
    double total = 0;
    auto add = [&](const auto& v) { total += double(v.capacity() * sizeof(typename std::decay_t<decltype(v)>::value_type)); };
    add(x_); add(y_); add(z_); add(vx_); add(vy_); add(vz_); add(rho_); add(id_); add(kind_);
    add(nx_); add(ny_); add(nz_); add(d_); add(wvx_); add(wvy_); add(wvz_); add(body_); add(lx_); add(ly_); add(lz_);
    add(zone_remove_); add(outcome_); add(x0_); add(y0_); add(z0_); add(vx0_); add(vy0_); add(vz0_); add(rho0_);
    add(ax_); add(ay_); add(az_); add(drho_); add(cell_); add(perm_); add(key_);
    add(flag_); add(fluid_begin_); add(wall_begin_); add(scratch_);
    return total / double(n_ > 0 ? n_ : 1);
  }

private:
  // The host copy of everything the stages keep (the walls' surfaces and the wall ranges never
  // change, so they stay as uploaded).
  void download() const {
    ParticleStore& s = host_;
    positions(x_, y_, z_, s.x, s.y, s.z);
    down(s.vx, vx_); down(s.vy, vy_); down(s.vz, vz_); down(s.rho, rho_);
    down(s.id, id_); down(s.kind, kind_);
    // What follows a wall particle (the device sorts moving walls).
    if (nx_.size() == nb_ && nb_ > 0) { down(s.wall_nx, nx_); down(s.wall_ny, ny_); down(s.wall_nz, nz_); down(s.wall_dist, d_); }
    if (bodies_ > 0) { down(s.body, body_); down(s.body_lx, lx_); down(s.body_ly, ly_); down(s.body_lz, lz_); }
    if (wvx_.size() == nb_ && nb_ > 0) { down(host_wall_v_.vx, wvx_); down(host_wall_v_.vy, wvy_); down(host_wall_v_.vz, wvz_); }
    if (s.boundary_count() != nb_) s.set_boundary_count(nb_);
    down(host_fluid_cells_.begin, fluid_begin_);
    down(host_wall_cells_.begin, wall_begin_);
    down(host_exclude_, flag_);
    if (x0_.size() == n_) positions(x0_, y0_, z0_, host_x0_, host_y0_, host_z0_);
    if (vx0_.size() == n_) { down(host_vx0_, vx0_); down(host_vy0_, vy0_); down(host_vz0_, vz0_); down(host_rho0_, rho0_); }
    if (ax_.size() == n_) { down(host_ax_, ax_); down(host_ay_, ay_); down(host_az_, az_); down(host_drho_, drho_); }
  }

  template <class T>
  static void upload(dvec<T>& d, const std::vector<T>& h) { d.assign(h.begin(), h.end()); }
  // Positions cross to the device as double and live there as cell + float offset.
  void upload_positions(const ParticleStore& s) {
    dvec<double> x(s.x.begin(), s.x.end()), y(s.y.begin(), s.y.end()), z(s.z.begin(), s.z.end());
    for (auto* v : {&x_, &y_, &z_}) v->resize(n_);
    cell_.resize(n_);
    thrust::for_each_n(thrust::device, thrust::counting_iterator<Index>(0), n_,
                       ToOffsets{Corners{grid_}, raw(x), raw(y), raw(z), raw(x_), raw(y_), raw(z_), raw(cell_)});
  }
  void positions(const dvec<float>& ox, const dvec<float>& oy, const dvec<float>& oz, std::vector<double>& hx,
                 std::vector<double>& hy, std::vector<double>& hz) const {
    dvec<double> x(n_), y(n_), z(n_);
    thrust::for_each_n(thrust::device, thrust::counting_iterator<Index>(0), n_,
                       ToPositions{Corners{grid_}, raw(ox), raw(oy), raw(oz), raw(cell_), raw(x), raw(y), raw(z)});
    down(hx, x); down(hy, y); down(hz, z);
  }
  template <class T>
  static void down(std::vector<T>& h, const dvec<T>& d) {
    h.resize(d.size());
    thrust::copy(d.begin(), d.end(), h.begin());
  }

  sph::IntegratorArrays<float> state() {
    return {raw(x_), raw(y_), raw(z_), raw(vx_), raw(vy_), raw(vz_), raw(rho_),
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
    const Particles p{raw(x_), raw(y_), raw(z_), raw(vx_), raw(vy_), raw(vz_), raw(rho_),
                      surfaces_ ? raw(nx_) : nullptr, surfaces_ ? raw(ny_) : nullptr,
                      surfaces_ ? raw(nz_) : nullptr, surfaces_ ? raw(d_) : nullptr, raw(cell_),
                      mdbc ? raw(wvx_) : nullptr, mdbc ? raw(wvy_) : nullptr, mdbc ? raw(wvz_) : nullptr,
                      bodies_ > 0 ? raw(body_) : nullptr};
    return {k, kern, grid_, nb_, p, raw(fluid_begin_), raw(wall_begin_), wm, prm_.boundary == BoundaryModel::dbc,
            float(skin_), raw(ax_), raw(ay_), raw(az_), raw(drho_), visc(), pairs_per()};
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
      const MdbcFromGhost<Dim, Kernel> f{make_pass<Dim>(kern), sph::mdbc_settings(prm_), raw(nx_), raw(ny_), raw(nz_),
                                         raw(d_), bodies_ > 0 ? raw(body_) : nullptr, raw(fr), dry_moves, raw(rho_),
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

  // Reorders [begin, begin + perm.size()): slot begin + k takes old slot begin + perm[k].
  template <class T>
  void permute(dvec<T>& v, Index begin, const dvec<std::uint32_t>& perm) {
    static_assert(sizeof(T) <= sizeof(double));
    const Index m = perm.size();
    if (scratch_.size() < m) scratch_.resize(m);
    T* tmp = reinterpret_cast<T*>(raw(scratch_));
    thrust::gather(thrust::device, perm.begin(), perm.end(), v.begin() + long(begin), tmp);
    thrust::copy(thrust::device, tmp, tmp + m, v.begin() + long(begin));
  }
  template <class T>
  void permute(dvec<T>& v) { permute(v, nb_, perm_); }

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
    const CellKey ck{Corners{grid_}, raw(x_), raw(y_), raw(z_), raw(cell_), nullptr, 0, ncell};
    thrust::for_each_n(thrust::device, thrust::counting_iterator<Index>(0), nb_, WriteKey{ck, raw(key_)});
    thrust::sequence(thrust::device, perm_.begin(), perm_.end());
    thrust::stable_sort_by_key(thrust::device, key_.begin(), key_.end(), perm_.begin());
    for (auto* v : {&x_, &y_, &z_, &vx_, &vy_, &vz_, &rho_}) permute(*v, 0, perm_);
    for (auto* v : {&id_, &cell_}) permute(*v, 0, perm_);
    permute(kind_, 0, perm_);
    for (auto* v : {&nx_, &ny_, &nz_, &d_, &wvx_, &wvy_, &wvz_})
      if (v->size() == nb_) permute(*v, 0, perm_);
    if (body_.size() == nb_) {
      permute(body_, 0, perm_);
      for (auto* v : {&lx_, &ly_, &lz_}) permute(*v, 0, perm_);
    }
    const bool carry_x0 = x0_.size() == n_;
    if (carry_x0)
      for (auto* v : {&x0_, &y0_, &z0_}) permute(*v, 0, perm_);
    if (vx0_.size() == n_)
      for (auto* v : {&vx0_, &vy0_, &vz0_, &rho0_}) permute(*v, 0, perm_);
    thrust::for_each_n(thrust::device, thrust::counting_iterator<Index>(0), nb_,
                       Rebase{Corners{grid_}, raw(x_), raw(y_), raw(z_), carry_x0 ? raw(x0_) : nullptr,
                              carry_x0 ? raw(y0_) : nullptr, carry_x0 ? raw(z0_) : nullptr, raw(cell_), raw(key_), 0});
    wall_ranges(cell_);
  }

  // What host features wrote (take_host): the host copy is current, so only those ranges cross.
  template <class T>
  static void put(dvec<T>& d, const std::vector<T>& h, Index from, Index to) {
    thrust::copy(h.begin() + long(from), h.begin() + long(to), d.begin() + long(from));
  }
  void fluid_values_from_host() {
    const ParticleStore& s = host_;
    if (s.size() != n_) throw std::logic_error("the host copy's fluid count changed without fluid_appended");
    put(vx_, s.vx, nb_, n_); put(vy_, s.vy, nb_, n_); put(vz_, s.vz, nb_, n_); put(rho_, s.rho, nb_, n_);
    put(kind_, s.kind, nb_, n_);
  }
  // An inlet's new particles (after the fluid; they take their cells here, the next sort orders
  // them) and every fluid particle's kind.
  void append_from_host() {
    const ParticleStore& s = host_;
    const Index n = s.size(), was = n_;
    if (n < was) throw std::logic_error("the host copy lost particles: removals go through flag_particles");
    for (auto* v : {&x_, &y_, &z_, &vx_, &vy_, &vz_, &rho_}) v->resize(n);
    id_.resize(n); kind_.resize(n); cell_.resize(n);
    put(vx_, s.vx, was, n); put(vy_, s.vy, was, n); put(vz_, s.vz, was, n); put(rho_, s.rho, was, n);
    put(id_, s.id, was, n);
    put(kind_, s.kind, nb_, n);
    const dvec<double> px(s.x.begin() + long(was), s.x.end()), py(s.y.begin() + long(was), s.y.end()),
        pz(s.z.begin() + long(was), s.z.end());
    thrust::for_each_n(thrust::device, thrust::counting_iterator<Index>(0), n - was,
                       ToOffsets{Corners{grid_}, raw(px), raw(py), raw(pz), raw(x_) + was, raw(y_) + was,
                                 raw(z_) + was, raw(cell_) + was});
    for (auto* v : {&x0_, &y0_, &z0_, &vx0_, &vy0_, &vz0_, &rho0_})
      if (v->size() == was) v->resize(n); // rewritten at the next save_start
    flag_.resize(n - nb_, keep);
    n_ = n;
  }

  // Counting order by cell (stable: the order does not depend on the thread count), flagged
  // particles last and dropped; carry_start also reorders the Symplectic start-of-step state.
  // Returns the particles dropped.
  std::size_t sort(bool carry_start) {
    const Index m = n_ - nb_;
    const std::uint32_t ncell = std::uint32_t(grid_.cell_count());
    key_.resize(m);
    perm_.resize(m);
    const CellKey ck{Corners{grid_}, raw(x_), raw(y_), raw(z_), raw(cell_), raw(flag_), nb_, ncell};
    thrust::for_each_n(thrust::device, thrust::counting_iterator<Index>(0), m, WriteKey{ck, raw(key_)});
    thrust::sequence(thrust::device, perm_.begin(), perm_.end());
    thrust::stable_sort_by_key(thrust::device, key_.begin(), key_.end(), perm_.begin());
    for (auto* v : {&x_, &y_, &z_}) permute(*v);
    for (auto* v : {&vx_, &vy_, &vz_, &rho_}) permute(*v);
    permute(id_);
    permute(kind_);
    permute(cell_); // the old cells: the offsets are rebased from them below
    const bool carry_x0 = carry_start && x0_.size() == n_;
    if (carry_x0)
      for (auto* v : {&x0_, &y0_, &z0_}) permute(*v);
    if ((carry_start || prm_.integrator == IntegratorType::verlet) && vx0_.size() == n_)
      for (auto* v : {&vx0_, &vy0_, &vz0_, &rho0_}) permute(*v);
    fluid_begin_.resize(ncell + 1);
    thrust::lower_bound(thrust::device, key_.begin(), key_.end(), thrust::counting_iterator<std::uint32_t>(0),
                        thrust::counting_iterator<std::uint32_t>(ncell + 1), fluid_begin_.begin());
    const Index kept = fluid_begin_[ncell];
    thrust::for_each_n(thrust::device, thrust::counting_iterator<Index>(0), kept,
                       Rebase{Corners{grid_}, raw(x_), raw(y_), raw(z_), carry_x0 ? raw(x0_) : nullptr,
                              carry_x0 ? raw(y0_) : nullptr, carry_x0 ? raw(z0_) : nullptr, raw(cell_), raw(key_), nb_});
    if (kept == m) return 0;
    // Open-boundary removals are counted there, not as lost.
    const Index removed = Index(thrust::count_if(thrust::device, flag_.begin(), flag_.end(), IsZoneRemoval{}));
    n_ = nb_ + kept;
    for (auto* v : {&x_, &y_, &z_, &vx_, &vy_, &vz_, &rho_}) v->resize(n_);
    id_.resize(n_); kind_.resize(n_); cell_.resize(n_);
    for (auto* v : {&x0_, &y0_, &z0_}) if (v->size() > n_) v->resize(n_);
    for (auto* v : {&vx0_, &vy0_, &vz0_, &rho0_}) if (v->size() > n_) v->resize(n_);
    flag_.assign(kept, keep);
    return m - kept - std::min(removed, m - kept);
  }

  PhysicsParams prm_;
  CellGrid grid_;
  double skin_;
  std::string name_;
  Index nb_ = 0, n_ = 0;
  bool surfaces_ = false, have_history_ = false;
  std::uint64_t pairs_ = 0;
  float visc_max_ = 0.f; // max over particles of the last pass's viscous dt term
  dvec<float> x_, y_, z_, x0_, y0_, z0_; // offsets from the corner of cell_ (see Corners)
  dvec<double> scratch_; // the sort's gather buffer and the pair pass's per-particle reductions
  dvec<float> vx_, vy_, vz_, rho_, vx0_, vy0_, vz0_, rho0_, nx_, ny_, nz_, d_;
  dvec<float> ax_, ay_, az_, drho_;
  dvec<std::uint32_t> id_, perm_, key_, fluid_begin_, wall_begin_;
  dvec<std::uint32_t> cell_; // per particle: the cell it was last sorted into (its offsets' origin)
  dvec<std::uint8_t> kind_, flag_, zone_remove_, outcome_; // outcome_: mDBC's per wall
  // Floating bodies (empty without): per wall, body index + 1 and the position in body axes.
  std::uint32_t bodies_ = 0;
  dvec<std::uint16_t> body_;
  dvec<double> lx_, ly_, lz_;
  dvec<float> wvx_, wvy_, wvz_; // mDBC: the walls' velocities in the pair terms (host-set)
  // The host copy (host_arrays()), refreshed when a stage has run since the last copy.
  mutable ParticleStore host_;
  mutable CellRanges host_fluid_cells_;
  mutable CellRanges host_wall_cells_;
  mutable std::vector<std::uint8_t> host_exclude_;
  mutable std::vector<double> host_x0_, host_y0_, host_z0_;
  mutable std::vector<float> host_vx0_, host_vy0_, host_vz0_, host_rho0_, host_ax_, host_ay_, host_az_, host_drho_;
  mutable BoundaryVelocities host_wall_v_; // mDBC's, set on the host (correct_boundaries)
  mutable bool stale_ = true;
};

} // namespace

std::unique_ptr<Backend> make_device_engine(const EngineStart& start, std::string name) {
  return std::make_unique<DeviceEngine>(start, std::move(name));
}

} // namespace froude::device::FROUDE_DEVICE_NS

