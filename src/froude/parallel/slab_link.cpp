#include "froude/parallel/slab_link.hpp"

#include <cstring>
#include <stdexcept>

#include "froude/parallel/particle_records.hpp"

namespace froude::parallel {
namespace {

std::uint32_t slot_of(const std::unordered_map<std::uint32_t, std::uint32_t>& m, std::uint32_t id) {
  const auto it = m.find(id);
  if (it == m.end()) throw std::logic_error("halo exchange: a ghost this rank does not hold");
  return it->second;
}

} // namespace

SlabLink::SlabLink(Comm& comm, Slabs slabs, const CellGrid& grid)
    : comm_(comm), slabs_(std::move(slabs)), grid_(grid), me_(comm.rank()) {
  if (slabs_.columns() != grid_.n[0] || slabs_.ranks() != comm_.size())
    throw std::invalid_argument("slabs do not match the grid or the rank count");
  ghost_ranks_ = slabs_.ghost_table();
  ghost_columns_.resize(std::size_t(slabs_.columns()));
  for (int c = 0; c < slabs_.columns(); ++c) ghost_columns_[std::size_t(c)] = slabs_.owner(c) != me_ ? 1 : 0;
  send_.assign(std::size_t(comm_.size()), {});
  wall_send_.assign(std::size_t(comm_.size()), {});
}

void SlabLink::index_walls(ParticleStore& s, bool mark) {
  for (auto& v : wall_send_) v.clear();
  wall_slot_.clear();
  for (std::uint32_t i = 0; i < s.boundary_count(); ++i) {
    const int col = column(s.x[i]);
    if (mark) s.ghost[i] = slabs_.owner(col) != me_ ? 1 : 0;
    if (s.ghost[i]) { wall_slot_[s.id[i]] = i; continue; }
    for (int r : ghost_ranks_[std::size_t(col)]) wall_send_[std::size_t(r)].push_back(i);
  }
  walls_indexed_ = true;
}

std::vector<std::vector<double>> SlabLink::all_gather(const std::vector<double>& mine) {
  Bytes b(mine.size() * sizeof(double));
  if (!mine.empty()) std::memcpy(b.data(), mine.data(), b.size());
  std::vector<std::vector<double>> out;
  for (const Bytes& part : comm_.all_gather(b)) {
    out.emplace_back(part.size() / sizeof(double));
    if (!part.empty()) std::memcpy(out.back().data(), part.data(), part.size());
  }
  return out;
}

void SlabLink::put_wall_densities(const ParticleStore& s, std::vector<Bytes>& out, const WallVelocities* v) const {
  for (std::size_t r = 0; r < out.size(); ++r)
    for (std::uint32_t i : wall_send_[r]) {
      put(out[r], s.id[i]);
      put(out[r], s.rho[i]);
      if (v)
        for (const float* c : *v) put(out[r], c[i]);
    }
}

void SlabLink::take_wall_densities(const Bytes& b, std::size_t& at, std::uint64_t count, ParticleStore& s,
                                   const WallVelocities* v) const {
  for (std::uint64_t k = 0; k < count; ++k) {
    const std::uint32_t i = slot_of(wall_slot_, get<std::uint32_t>(b, at));
    s.rho[i] = get<float>(b, at);
    if (v)
      for (float* c : *v) c[i] = get<float>(b, at);
  }
}

void SlabLink::refresh_walls(ParticleStore& s, const WallVelocities& v) {
  const std::size_t P = send_.size();
  std::vector<Bytes> out(P);
  std::vector<Bytes> walls(P);
  put_wall_densities(s, walls, &v);
  for (std::size_t r = 0; r < P; ++r) {
    if (int(r) == me_ || wall_send_[r].empty()) continue;
    put(out[r], std::uint64_t(wall_send_[r].size()));
    out[r].insert(out[r].end(), walls[r].begin(), walls[r].end());
  }
  const std::vector<Bytes> in = comm_.exchange(out);
  for (std::size_t r = 0; r < P; ++r) {
    if (int(r) == me_ || in[r].empty()) continue;
    std::size_t at = 0;
    const auto nw = get<std::uint64_t>(in[r], at);
    take_wall_densities(in[r], at, nw, s, &v);
  }
}

void SlabLink::sorted(const ParticleStore& s) {
  // The first sort: the marks are those the store came with (cut_store's, by column).
  if (!walls_indexed_) index_walls(const_cast<ParticleStore&>(s), false);
  for (auto& v : send_) v.clear();
  ghost_slot_.clear();
  for (std::uint32_t i = std::uint32_t(s.boundary_count()); i < s.size(); ++i) {
    if (s.ghost[i]) { ghost_slot_[s.id[i]] = i; continue; }
    for (int r : ghost_ranks_[std::size_t(column(s.x[i]))]) send_[std::size_t(r)].push_back(i);
  }
}

void SlabLink::refresh_ghosts(ParticleStore& s) {
  const std::size_t P = send_.size();
  std::vector<Bytes> out(P);
  for (std::size_t r = 0; r < P; ++r) {
    if (send_[r].empty() && wall_send_[r].empty()) continue;
    put(out[r], std::uint64_t(send_[r].size()));
    put(out[r], std::uint64_t(wall_send_[r].size()));
    for (std::uint32_t i : send_[r]) {
      put(out[r], s.id[i]);
      put(out[r], s.x[i]); put(out[r], s.y[i]); put(out[r], s.z[i]);
      put(out[r], s.vx[i]); put(out[r], s.vy[i]); put(out[r], s.vz[i]); put(out[r], s.rho[i]);
      put(out[r], s.kind[i]); // a refinement level's coupling changes kinds between exchanges
    }
    stats_.ghost_values_sent += send_[r].size();
  }
  std::vector<Bytes> walls(P);
  put_wall_densities(s, walls);
  for (std::size_t r = 0; r < P; ++r) out[r].insert(out[r].end(), walls[r].begin(), walls[r].end());
  out[std::size_t(me_)].clear();
  const std::vector<Bytes> in = comm_.exchange(out);
  for (std::size_t r = 0; r < P; ++r) {
    if (int(r) == me_ || in[r].empty()) continue;
    const Bytes& b = in[r];
    std::size_t at = 0;
    const auto nf = get<std::uint64_t>(b, at), nw = get<std::uint64_t>(b, at);
    for (std::uint64_t k = 0; k < nf; ++k) {
      const std::uint32_t i = slot_of(ghost_slot_, get<std::uint32_t>(b, at));
      s.x[i] = get<double>(b, at); s.y[i] = get<double>(b, at); s.z[i] = get<double>(b, at);
      s.vx[i] = get<float>(b, at); s.vy[i] = get<float>(b, at); s.vz[i] = get<float>(b, at);
      s.rho[i] = get<float>(b, at);
      s.kind[i] = get<std::uint8_t>(b, at);
    }
    take_wall_densities(b, at, nw, s);
  }
  ++stats_.refreshes;
}

void SlabLink::exchange(ParticleStore& s, std::vector<std::uint8_t>& flags, std::uint8_t handed_off,
                        const CarriedState& carried) {
  // With floating bodies the walls were just re-sorted and the bodies' particles moved.
  if (!walls_indexed_ || s.has_bodies()) index_walls(s, s.has_bodies());
  const std::size_t P = send_.size(), nb = s.boundary_count(), n = s.size();
  std::vector<Bytes> migrants(P), ghosts(P), walls(P);
  std::vector<std::uint64_t> n_mig(P, 0), n_gho(P, 0);
  for (std::size_t i = nb; i < n; ++i) {
    std::uint8_t& f = flags[i - nb];
    if (s.ghost[i]) { f = handed_off; continue; } // its owner sends it again, current
    if (f != 0) continue;                          // excluded by this rank, its owner
    const int col = column(s.x[i]), dest = slabs_.owner(col);
    bool ghost_here = false;
    for (int r : ghost_ranks_[std::size_t(col)]) {
      if (r == dest) continue;
      if (r == me_) { ghost_here = true; continue; }
      put_fluid(ghosts[std::size_t(r)], s, i, carried);
      ++n_gho[std::size_t(r)];
    }
    if (dest == me_) continue;
    put_fluid(migrants[std::size_t(dest)], s, i, carried);
    ++n_mig[std::size_t(dest)];
    if (ghost_here) s.ghost[i] = 1; // it stays here as a ghost of its new owner
    else f = handed_off;
  }
  put_wall_densities(s, walls);
  std::vector<Bytes> out(P);
  for (std::size_t r = 0; r < P; ++r) {
    if (int(r) == me_ || (n_mig[r] == 0 && n_gho[r] == 0 && walls[r].empty())) continue;
    put(out[r], n_mig[r]);
    put(out[r], n_gho[r]);
    put(out[r], std::uint64_t(wall_send_[r].size()));
    for (const Bytes* b : {&migrants[r], &ghosts[r], &walls[r]}) out[r].insert(out[r].end(), b->begin(), b->end());
    stats_.particles_sent += n_mig[r] + n_gho[r];
    stats_.migrants_sent += n_mig[r];
  }
  const std::vector<Bytes> in = comm_.exchange(out);
  for (std::size_t r = 0; r < P; ++r) {
    if (int(r) == me_ || in[r].empty()) continue;
    const Bytes& b = in[r];
    std::size_t at = 0;
    const auto nm = get<std::uint64_t>(b, at), ng = get<std::uint64_t>(b, at), nw = get<std::uint64_t>(b, at);
    for (std::uint64_t k = 0; k < nm + ng; ++k) {
      append_fluid(b, at, s, k >= nm, carried);
      flags.push_back(0);
    }
    take_wall_densities(b, at, nw, s);
  }
  ++stats_.exchanges;
}

} // namespace froude::parallel
