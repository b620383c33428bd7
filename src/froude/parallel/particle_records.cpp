#include "froude/parallel/particle_records.hpp"

#include <algorithm>
#include <stdexcept>

namespace froude::parallel {
namespace {

// Only the arrays as long as the store travel (Verlet's history is empty before its first step).
template <class V>
bool carried_here(const V* v, std::size_t n) { return v->size() == n; }

} // namespace

void put_fluid(Bytes& b, const ParticleStore& s, std::size_t i, const CarriedState& carried) {
  for_each_field(s, [&](const FieldInfo& f, const auto& v) {
    if (f.set == FieldSet::core) put(b, v[i]);
  });
  const std::size_t n = s.size();
  for (const auto* v : carried.doubles) if (carried_here(v, n)) put(b, (*v)[i]);
  for (const auto* v : carried.floats) if (carried_here(v, n)) put(b, (*v)[i]);
}

void append_fluid(const Bytes& b, std::size_t& at, ParticleStore& s, bool ghost, const CarriedState& carried) {
  const std::size_t n = s.size();
  // Decide which carried arrays take a value before the store grows.
  bool d_here[8] = {}, f_here[8] = {};
  for (std::size_t k = 0; k < carried.doubles.size(); ++k) d_here[k] = carried_here(carried.doubles[k], n);
  for (std::size_t k = 0; k < carried.floats.size(); ++k) f_here[k] = carried_here(carried.floats[k], n);
  for_each_field(s, [&](const FieldInfo& f, auto& v) {
    if (f.set == FieldSet::core) v.push_back(get<typename std::decay_t<decltype(v)>::value_type>(b, at));
  });
  s.ghost.push_back(ghost ? 1 : 0);
  // The sender carried the same arrays (every rank runs the same integrator at the same step).
  for (std::size_t k = 0; k < carried.doubles.size(); ++k)
    if (d_here[k]) { const double v = get<double>(b, at); carried.doubles[k]->push_back(ghost ? 0.0 : v); }
  for (std::size_t k = 0; k < carried.floats.size(); ++k)
    if (f_here[k]) { const float v = get<float>(b, at); carried.floats[k]->push_back(ghost ? 0.f : v); }
}

namespace {

// A whole particle's record: wall, ghost and history marks, its id (to sort by), which of the
// store's fields follow (bit k for the k-th field of for_each_field), those fields, Verlet's history.
std::uint32_t record_fields(const ParticleStore& s, std::size_t i) {
  const bool wall = i < s.boundary_count();
  std::uint32_t mask = 0, bit = 1;
  for_each_field(s, [&](const FieldInfo& f, const auto& v) {
    const bool here = f.set == FieldSet::core || (walls_only(f.set) && wall && !v.empty());
    if (here) mask |= bit;
    bit <<= 1;
  });
  return mask;
}

// The bytes of the fields in mask.
std::size_t fields_size(std::uint32_t mask) {
  const ParticleStore none;
  std::size_t bytes = 0, bit = 1;
  for_each_field(none, [&](const FieldInfo&, const auto& v) {
    if (mask & bit) bytes += sizeof(typename std::decay_t<decltype(v)>::value_type);
    bit <<= 1;
  });
  return bytes;
}

constexpr std::size_t kHistoryBytes = 4 * sizeof(float);

} // namespace

void StoreAssembler::put(Bytes& b, const ParticleStore& s, const VerletHistory& h, std::size_t i, bool ghost) {
  const bool hist = h.vx.size() == s.size();
  parallel::put(b, std::uint8_t(i < s.boundary_count()));
  parallel::put(b, std::uint8_t(ghost));
  parallel::put(b, std::uint8_t(hist));
  parallel::put(b, s.id[i]);
  const std::uint32_t mask = record_fields(s, i);
  parallel::put(b, mask);
  std::uint32_t bit = 1;
  for_each_field(s, [&](const FieldInfo&, const auto& v) {
    if (mask & bit) parallel::put(b, v[i]);
    bit <<= 1;
  });
  if (hist) { parallel::put(b, h.vx[i]); parallel::put(b, h.vy[i]); parallel::put(b, h.vz[i]); parallel::put(b, h.rho[i]); }
}

void StoreAssembler::take(const Bytes& b) {
  std::size_t at = 0;
  while (at < b.size()) {
    Record r;
    const bool wall = get<std::uint8_t>(b, at) != 0;
    r.ghost = get<std::uint8_t>(b, at) != 0;
    const bool hist = get<std::uint8_t>(b, at) != 0;
    r.id = get<std::uint32_t>(b, at);
    r.fields = get<std::uint32_t>(b, at);
    r.history = hist;
    r.at = data_.size();
    const std::size_t len = fields_size(r.fields) + (hist ? kHistoryBytes : 0);
    data_.insert(data_.end(), b.begin() + std::ptrdiff_t(at), b.begin() + std::ptrdiff_t(at + len));
    at += len;
    (wall ? walls_ : fluid_).push_back(r);
  }
}

void StoreAssembler::add(ParticleSet& out, const Record& r, bool wall) const {
  ParticleStore& s = out.store;
  std::size_t at = r.at;
  std::uint32_t bit = 1;
  // A wall's optional arrays are kept where the run keeps them; a record without them gives zeros.
  for_each_field(s, [&](const FieldInfo& f, auto& v) {
    using T = typename std::decay_t<decltype(v)>::value_type;
    const bool here = (r.fields & bit) != 0;
    bit <<= 1;
    const bool kept = f.set == FieldSet::core || (wall && ((f.set == FieldSet::wall_surfaces && surfaces_) ||
                                                           (f.set == FieldSet::wall_bodies && bodies_)));
    const T value = here ? get<T>(data_, at) : T{};
    if (kept) v.push_back(value);
  });
  s.ghost.push_back(r.ghost ? 1 : 0);
  if (!history_) return;
  float hist[4] = {0, 0, 0, 0};
  if (r.history)
    for (float& v : hist) v = get<float>(data_, at);
  out.history.vx.push_back(hist[0]); out.history.vy.push_back(hist[1]);
  out.history.vz.push_back(hist[2]); out.history.rho.push_back(hist[3]);
}

ParticleSet StoreAssembler::assemble() {
  auto by_id = [](const Record& a, const Record& b) { return a.id < b.id; };
  std::sort(walls_.begin(), walls_.end(), by_id);
  std::sort(fluid_.begin(), fluid_.end(), by_id);
  ParticleSet out;
  for (const Record& r : walls_) add(out, r, true);
  for (const Record& r : fluid_) add(out, r, false);
  out.store.set_boundary_count(walls_.size());
  walls_.clear();
  fluid_.clear();
  data_.clear();
  return out;
}

} // namespace froude::parallel
