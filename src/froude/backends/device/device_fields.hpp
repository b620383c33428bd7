#pragma once
// The store's per-particle fields on the device (included by device_state.hpp, once per device
// system). They carry the store's member names, so the one field list (for_each_field_of,
// particles/particle_store.hpp) walks the device's copy as it walks the store's: a field added
// there is uploaded, downloaded, sorted, resized and counted here without another line.
#include <utility>

#include "froude/backends/device/device_common.hpp"
#include "froude/particles/particle_store.hpp"

namespace froude::device::FROUDE_DEVICE_NS {
namespace {

// Every field in the store's type but the positions, which live here as float offsets from the
// corner of the cell the particle was last sorted into (Corners; the engine converts them).
struct DeviceFields {
  dvec<float> x, y, z;
  dvec<float> vx, vy, vz, rho;
  dvec<std::uint32_t> id;
  dvec<std::uint8_t> kind;
  dvec<float> wall_nx, wall_ny, wall_nz, wall_dist;
  dvec<std::uint16_t> body;
  dvec<double> body_lx, body_ly, body_lz;
  dvec<std::uint8_t> ghost;
};

// f(info, host array, device array) for every field but the positions.
template <class Store, class Fields, class F>
void for_each_value_field(Store& host, Fields& dev, F&& f) {
  for_each_field_of(
      [&](const FieldInfo& info, auto& h, auto& d) {
        if constexpr (std::is_same_v<typename std::decay_t<decltype(h)>::value_type,
                                     typename std::decay_t<decltype(d)>::value_type>) {
          if (!info.position) f(info, h, d);
        }
      },
      host, dev);
}

// f(info, device array) for every field the device holds now (a field a case does not keep is
// empty on both sides), positions included.
template <class Fields, class F>
void for_each_held_field(Fields& dev, F&& f) {
  for_each_field_of([&](const FieldInfo& info, auto& d) { if (!d.empty()) f(info, d); }, dev);
}

template <class T>
void down(std::vector<T>& h, const dvec<T>& d) {
  h.resize(d.size());
  thrust::copy(d.begin(), d.end(), h.begin());
}

// Host range [from, to) of h into the same range of d.
template <class T>
void put(dvec<T>& d, const std::vector<T>& h, Index from, Index to) {
  thrust::copy(h.begin() + long(from), h.begin() + long(to), d.begin() + long(from));
}

inline void upload_values(DeviceFields& d, const ParticleStore& s) {
  for_each_value_field(s, d, [](const FieldInfo&, const auto& h, auto& v) { v.assign(h.begin(), h.end()); });
}
inline void download_values(const DeviceFields& d, ParticleStore& s) {
  for_each_value_field(s, d, [](const FieldInfo&, auto& h, const auto& v) { down(h, v); });
}
// Every particle's (not walls-only) values in [from, to), where both sides hold the field.
inline void put_particle_values(DeviceFields& d, const ParticleStore& s, Index from, Index to) {
  for_each_value_field(s, d, [&](const FieldInfo& info, const auto& h, auto& v) {
    if (!walls_only(info.set) && h.size() >= to && v.size() >= to) put(v, h, from, to);
  });
}
// The per-particle fields (positions included) to n particles; the walls' own stay.
inline void resize_particles(DeviceFields& d, Index n) {
  for_each_held_field(d, [&](const FieldInfo& info, auto& v) { if (!walls_only(info.set)) v.resize(n); });
}
inline double field_bytes(const DeviceFields& d) {
  double total = 0;
  for_each_field_of(
      [&](const FieldInfo&, const auto& v) {
        total += double(v.capacity() * sizeof(typename std::decay_t<decltype(v)>::value_type));
      },
      d);
  return total;
}

} // namespace
} // namespace froude::device::FROUDE_DEVICE_NS
