#pragma once
// The device engine's state (included by device_engine_impl.hpp, once per device system): every
// array the stages keep in device memory, the host copy (host_arrays()) and the transfers between
// the two. The store's fields go through the one field list (device_fields.hpp); the integrator's
// arrays and the neighbour structure are the engine's own and listed here once.
#include "froude/backends/device/device_fields.hpp"
#include "froude/backends/device/device_functors.hpp"

namespace froude::device::FROUDE_DEVICE_NS {
namespace {

class DeviceState {
protected:
  explicit DeviceState(const EngineStart& st)
      : prm_(*st.prm), grid_(*st.grid), host_(std::move(*st.store)), host_wall_cells_(std::move(*st.wall_cells)) {
    const ParticleStore& s = host_;
    nb_ = s.boundary_count();
    n_ = s.size();
    upload_values(f_, s);
    upload_positions(s);
    for (std::uint16_t b : s.body) bodies_ = std::max<std::uint32_t>(bodies_, b);
    if (!st.previous->vx.empty()) {
      upload(vx0_, st.previous->vx); upload(vy0_, st.previous->vy); upload(vz0_, st.previous->vz);
      upload(rho0_, st.previous->rho);
      have_history_ = true;
    }
    flag_.assign(n_ - nb_, keep);
  }

  // The host copy, current (a copy when a stage has run since the last one).
  HostArrays host_view() const {
    if (stale_) {
      download();
      ++copies_;
    }
    stale_ = false;
    return {&host_, &host_fluid_cells_, &host_wall_cells_, &host_exclude_, &host_x0_, &host_y0_, &host_z0_,
            &host_vx0_, &host_vy0_, &host_vz0_, &host_rho0_, &host_ax_, &host_ay_, &host_az_, &host_drho_, &host_wall_v_};
  }

  // Reorders the walls' range or the fluid's, [begin, begin + perm.size()), of every array that
  // follows a particle: slot begin + k takes old slot begin + perm[k]. Walls carry their own
  // fields and mDBC's velocities; both carry their cells (the offsets' origin, rebased by the
  // caller) and, where held, the start-of-step positions (carry_x0) and the previous step
  // (carry_v0). The range is named, not told by begin == 0: a level without walls (a fine box
  // inside the water) has its fluid from 0, and its sort must not touch the walls' arrays.
  enum class Range { walls, fluid };
  void permute_particles(Range range, const dvec<std::uint32_t>& perm, bool carry_x0, bool carry_v0) {
    const bool walls = range == Range::walls;
    const Index begin = walls ? 0 : nb_;
    for_each_held_field(f_, [&](const FieldInfo& info, auto& v) {
      if (walls || !walls_only(info.set)) permute(v, begin, perm);
    });
    permute(cell_, begin, perm);
    if (walls)
      for (auto* v : {&wvx_, &wvy_, &wvz_})
        if (v->size() == nb_) permute(*v, 0, perm);
    if (carry_x0 && x0_.size() == n_)
      for (auto* v : {&x0_, &y0_, &z0_}) permute(*v, begin, perm);
    if (carry_v0 && vx0_.size() == n_)
      for (auto* v : {&vx0_, &vy0_, &vz0_, &rho0_}) permute(*v, begin, perm);
  }

  // Every per-particle array to n particles (the sort's truncation, an inlet's or a neighbour's
  // particles appended); the start-of-step arrays only where held.
  void resize_all(Index n) {
    resize_particles(f_, n);
    cell_.resize(n);
    for (auto* v : {&x0_, &y0_, &z0_, &vx0_, &vy0_, &vz0_, &rho0_})
      if (v->size() == n_) v->resize(n);
    n_ = n;
  }

  // What host features wrote into the host copy (take_host); only those ranges cross.
  void take_from_host(unsigned edits) {
    if (edits & fluid_appended) append_from_host();
    if (edits & marks) marks_from_host();
    if (edits & fluid_states) positions_from_host(host_.x, host_.y, host_.z, f_.x, f_.y, f_.z, nb_);
    if (edits & (fluid_states | fluid_values)) put_states(nb_, n_);
    if (edits & fluid_values) put(f_.kind, host_.kind, nb_, n_);
    if (edits & wall_values) {
      put(f_.rho, host_.rho, 0, nb_);
      const BoundaryVelocities& w = host_wall_v_;
      if (wvx_.size() == nb_ && w.vx.size() == nb_) { put(wvx_, w.vx, 0, nb_); put(wvy_, w.vy, 0, nb_); put(wvz_, w.vz, 0, nb_); }
    }
  }

  double bytes() const {
    double total = field_bytes(f_);
    auto add = [&](const auto& v) { total += double(v.capacity() * sizeof(typename std::decay_t<decltype(v)>::value_type)); };
    for (const auto* v : {&x0_, &y0_, &z0_, &vx0_, &vy0_, &vz0_, &rho0_, &ax_, &ay_, &az_, &drho_, &wvx_, &wvy_, &wvz_}) add(*v);
    for (const auto* v : {&cell_, &perm_, &key_, &fluid_begin_, &wall_begin_}) add(*v);
    for (const auto* v : {&flag_, &zone_remove_, &outcome_, &skip_}) add(*v);
    add(scratch_);
    return total / double(n_ > 0 ? n_ : 1);
  }

  template <class T>
  static void upload(dvec<T>& d, const std::vector<T>& h) { d.assign(h.begin(), h.end()); }

  PhysicsParams prm_;
  CellGrid grid_;
  Index nb_ = 0, n_ = 0;
  bool have_history_ = false;
  std::uint32_t bodies_ = 0; // floating bodies (the store's body marks are index + 1)
  DeviceFields f_;           // the store's fields
  dvec<float> x0_, y0_, z0_; // the Symplectic start of step (offsets from the corner of cell_)
  dvec<float> vx0_, vy0_, vz0_, rho0_; // and Verlet's previous step
  dvec<float> ax_, ay_, az_, drho_;    // the last pair pass
  dvec<float> wvx_, wvy_, wvz_;        // mDBC: the walls' velocities in the pair terms
  dvec<std::uint32_t> cell_; // per particle: the cell it was last sorted into (its offsets' origin)
  dvec<std::uint32_t> perm_, key_, fluid_begin_, wall_begin_;
  dvec<std::uint8_t> flag_, zone_remove_, outcome_; // outcome_: mDBC's per wall
  dvec<std::uint8_t> skip_;  // a partitioned run's ghost columns (pair_pass)
  dvec<double> scratch_;     // the sorts' gather buffer and the pair pass's per-particle reductions
  // The host copy (host_arrays()), refreshed when a stage has run since the last copy.
  mutable ParticleStore host_;
  mutable CellRanges host_fluid_cells_;
  mutable CellRanges host_wall_cells_;
  mutable std::vector<std::uint8_t> host_exclude_;
  mutable std::vector<double> host_x0_, host_y0_, host_z0_;
  mutable std::vector<float> host_vx0_, host_vy0_, host_vz0_, host_rho0_, host_ax_, host_ay_, host_az_, host_drho_;
  mutable BoundaryVelocities host_wall_v_;
  mutable bool stale_ = true;
  mutable std::uint64_t copies_ = 0; // host copies made

private:
  template <class T>
  void permute(dvec<T>& v, Index begin, const dvec<std::uint32_t>& perm) {
    static_assert(sizeof(T) <= sizeof(double));
    const Index m = perm.size();
    if (scratch_.size() < m) scratch_.resize(m);
    T* tmp = reinterpret_cast<T*>(raw(scratch_));
    thrust::gather(thrust::device, perm.begin(), perm.end(), v.begin() + long(begin), tmp);
    thrust::copy(thrust::device, tmp, tmp + m, v.begin() + long(begin));
  }

  void download() const {
    ParticleStore& s = host_;
    download_values(f_, s);
    positions(f_.x, f_.y, f_.z, s.x, s.y, s.z);
    if (wvx_.size() == nb_ && nb_ > 0) { down(host_wall_v_.vx, wvx_); down(host_wall_v_.vy, wvy_); down(host_wall_v_.vz, wvz_); }
    if (s.boundary_count() != nb_) s.set_boundary_count(nb_);
    down(host_fluid_cells_.begin, fluid_begin_);
    down(host_wall_cells_.begin, wall_begin_);
    down(host_exclude_, flag_);
    if (x0_.size() == n_) positions(x0_, y0_, z0_, host_x0_, host_y0_, host_z0_);
    if (vx0_.size() == n_) { down(host_vx0_, vx0_); down(host_vy0_, vy0_); down(host_vz0_, vz0_); down(host_rho0_, rho0_); }
    if (ax_.size() == n_) { down(host_ax_, ax_); down(host_ay_, ay_); down(host_az_, az_); down(host_drho_, drho_); }
  }

  // Positions cross to the device as double and live there as cell + float offset.
  void upload_positions(const ParticleStore& s) {
    dvec<double> x(s.x.begin(), s.x.end()), y(s.y.begin(), s.y.end()), z(s.z.begin(), s.z.end());
    for (auto* v : {&f_.x, &f_.y, &f_.z}) v->resize(n_);
    cell_.resize(n_);
    thrust::for_each_n(thrust::device, thrust::counting_iterator<Index>(0), n_,
                       ToOffsets{Corners{grid_}, raw(x), raw(y), raw(z), raw(f_.x), raw(f_.y), raw(f_.z), raw(cell_), false});
  }
  void positions(const dvec<float>& ox, const dvec<float>& oy, const dvec<float>& oz, std::vector<double>& hx,
                 std::vector<double>& hy, std::vector<double>& hz) const {
    dvec<double> x(n_), y(n_), z(n_);
    thrust::for_each_n(thrust::device, thrust::counting_iterator<Index>(0), n_,
                       ToPositions{Corners{grid_}, raw(ox), raw(oy), raw(oz), raw(cell_), raw(x), raw(y), raw(z)});
    down(hx, x); down(hy, y); down(hz, z);
  }
  // Host positions [from, n) as offsets from the corner of each particle's current cell (the
  // cells stay as sorted: the neighbour structure still holds the particle there).
  void positions_from_host(const std::vector<double>& hx, const std::vector<double>& hy, const std::vector<double>& hz,
                           dvec<float>& ox, dvec<float>& oy, dvec<float>& oz, Index from) {
    const dvec<double> px(hx.begin() + long(from), hx.end()), py(hy.begin() + long(from), hy.end()),
        pz(hz.begin() + long(from), hz.end());
    thrust::for_each_n(thrust::device, thrust::counting_iterator<Index>(0), n_ - from,
                       ToOffsets{Corners{grid_}, raw(px), raw(py), raw(pz), raw(ox) + from, raw(oy) + from,
                                 raw(oz) + from, raw(cell_) + from, true});
  }
  void put_states(Index from, Index to) {
    put(f_.vx, host_.vx, from, to); put(f_.vy, host_.vy, from, to); put(f_.vz, host_.vz, from, to);
    put(f_.rho, host_.rho, from, to);
  }

  // Particles appended after the fluid (an inlet's new ones, a neighbour's migrants and ghosts):
  // they take their cells here (the next sort orders them), with the start-of-step state the
  // host carried along (else rewritten at the next save_start), and every fluid particle's kind.
  void append_from_host() {
    const ParticleStore& s = host_;
    const Index n = s.size(), was = n_;
    if (n < was) throw std::logic_error("the host copy lost particles: removals go through flag_particles");
    resize_all(n);
    put_particle_values(f_, s, was, n);
    put(f_.kind, s.kind, nb_, n);
    const dvec<double> px(s.x.begin() + long(was), s.x.end()), py(s.y.begin() + long(was), s.y.end()),
        pz(s.z.begin() + long(was), s.z.end());
    thrust::for_each_n(thrust::device, thrust::counting_iterator<Index>(0), n - was,
                       ToOffsets{Corners{grid_}, raw(px), raw(py), raw(pz), raw(f_.x) + was, raw(f_.y) + was,
                                 raw(f_.z) + was, raw(cell_) + was, false});
    if (x0_.size() == n && host_x0_.size() == n) positions_from_host(host_x0_, host_y0_, host_z0_, x0_, y0_, z0_, was);
    if (vx0_.size() == n && host_vx0_.size() == n) {
      put(vx0_, host_vx0_, was, n); put(vy0_, host_vy0_, was, n); put(vz0_, host_vz0_, was, n);
      put(rho0_, host_rho0_, was, n);
    }
    flag_.resize(n - nb_, keep);
  }

  // A partitioned run's exchange: every particle's ghost mark and the fluid's guard flags.
  void marks_from_host() {
    if (!host_.ghost.empty()) upload(f_.ghost, host_.ghost);
    upload(flag_, host_exclude_);
  }
};

} // namespace
} // namespace froude::device::FROUDE_DEVICE_NS
