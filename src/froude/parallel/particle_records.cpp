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
  put(b, s.x[i]); put(b, s.y[i]); put(b, s.z[i]);
  put(b, s.vx[i]); put(b, s.vy[i]); put(b, s.vz[i]); put(b, s.rho[i]);
  put(b, s.id[i]); put(b, s.kind[i]);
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
  s.x.push_back(get<double>(b, at)); s.y.push_back(get<double>(b, at)); s.z.push_back(get<double>(b, at));
  s.vx.push_back(get<float>(b, at)); s.vy.push_back(get<float>(b, at)); s.vz.push_back(get<float>(b, at));
  s.rho.push_back(get<float>(b, at));
  s.id.push_back(get<std::uint32_t>(b, at));
  s.kind.push_back(get<std::uint8_t>(b, at));
  s.ghost.push_back(ghost ? 1 : 0);
  // The sender carried the same arrays (every rank runs the same integrator at the same step).
  for (std::size_t k = 0; k < carried.doubles.size(); ++k)
    if (d_here[k]) { const double v = get<double>(b, at); carried.doubles[k]->push_back(ghost ? 0.0 : v); }
  for (std::size_t k = 0; k < carried.floats.size(); ++k)
    if (f_here[k]) { const float v = get<float>(b, at); carried.floats[k]->push_back(ghost ? 0.f : v); }
}

void StoreAssembler::put(Bytes& b, const ParticleStore& s, const VerletHistory& h, std::size_t i, bool ghost) {
  const bool wall = i < s.boundary_count();
  parallel::put(b, std::uint8_t(wall)); parallel::put(b, std::uint8_t(ghost));
  parallel::put(b, s.x[i]); parallel::put(b, s.y[i]); parallel::put(b, s.z[i]);
  parallel::put(b, s.vx[i]); parallel::put(b, s.vy[i]); parallel::put(b, s.vz[i]); parallel::put(b, s.rho[i]);
  parallel::put(b, s.id[i]); parallel::put(b, s.kind[i]);
  const bool surf = wall && !s.wall_nx.empty();
  parallel::put(b, std::uint8_t(surf));
  if (surf) {
    parallel::put(b, s.wall_nx[i]); parallel::put(b, s.wall_ny[i]); parallel::put(b, s.wall_nz[i]);
    parallel::put(b, s.wall_dist[i]);
  }
  const bool on_body = wall && s.has_bodies();
  parallel::put(b, std::uint8_t(on_body));
  if (on_body) {
    parallel::put(b, s.body[i]);
    parallel::put(b, s.body_lx[i]); parallel::put(b, s.body_ly[i]); parallel::put(b, s.body_lz[i]);
  }
  const bool hist = h.vx.size() == s.size();
  parallel::put(b, std::uint8_t(hist));
  if (hist) { parallel::put(b, h.vx[i]); parallel::put(b, h.vy[i]); parallel::put(b, h.vz[i]); parallel::put(b, h.rho[i]); }
}

void StoreAssembler::take(const Bytes& b) {
  std::size_t at = 0;
  while (at < b.size()) {
    Record r;
    const bool wall = get<std::uint8_t>(b, at) != 0;
    r.ghost = get<std::uint8_t>(b, at) != 0;
    r.p.x = get<double>(b, at); r.p.y = get<double>(b, at); r.p.z = get<double>(b, at);
    r.p.vx = get<float>(b, at); r.p.vy = get<float>(b, at); r.p.vz = get<float>(b, at); r.p.rho = get<float>(b, at);
    r.id = get<std::uint32_t>(b, at);
    r.kind = get<std::uint8_t>(b, at);
    if (get<std::uint8_t>(b, at)) {
      for (float& v : r.p.wall_normal) v = get<float>(b, at);
      r.p.wall_dist = get<float>(b, at);
    }
    if (get<std::uint8_t>(b, at)) {
      r.body = get<std::uint16_t>(b, at);
      for (double& v : r.body_l) v = get<double>(b, at);
    }
    if (get<std::uint8_t>(b, at))
      for (float& v : r.hist) v = get<float>(b, at);
    (wall ? walls_ : fluid_).push_back(r);
  }
}

ParticleSet StoreAssembler::assemble() {
  auto by_id = [](const Record& a, const Record& b) { return a.id < b.id; };
  std::sort(walls_.begin(), walls_.end(), by_id);
  std::sort(fluid_.begin(), fluid_.end(), by_id);
  ParticleSet out;
  ParticleStore& s = out.store;
  const std::size_t n = walls_.size() + fluid_.size();
  for (auto* v : {&s.x, &s.y, &s.z}) v->reserve(n);
  auto add = [&](const Record& r) {
    s.x.push_back(r.p.x); s.y.push_back(r.p.y); s.z.push_back(r.p.z);
    s.vx.push_back(r.p.vx); s.vy.push_back(r.p.vy); s.vz.push_back(r.p.vz); s.rho.push_back(r.p.rho);
    s.id.push_back(r.id); s.kind.push_back(r.kind); s.ghost.push_back(r.ghost ? 1 : 0);
    if (history_) {
      out.history.vx.push_back(r.hist[0]); out.history.vy.push_back(r.hist[1]);
      out.history.vz.push_back(r.hist[2]); out.history.rho.push_back(r.hist[3]);
    }
  };
  for (const Record& r : walls_) {
    add(r);
    if (surfaces_) {
      s.wall_nx.push_back(r.p.wall_normal[0]); s.wall_ny.push_back(r.p.wall_normal[1]);
      s.wall_nz.push_back(r.p.wall_normal[2]); s.wall_dist.push_back(r.p.wall_dist);
    }
    if (bodies_) {
      s.body.push_back(r.body);
      s.body_lx.push_back(r.body_l[0]); s.body_ly.push_back(r.body_l[1]); s.body_lz.push_back(r.body_l[2]);
    }
  }
  for (const Record& r : fluid_) add(r);
  s.set_boundary_count(walls_.size());
  walls_.clear();
  fluid_.clear();
  return out;
}

} // namespace froude::parallel
