#include "froude/run/continued_flow.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <unordered_map>

#include "froude/geometry/mesh_solid.hpp"
#include "froude/geometry/particle_lattice.hpp"

namespace froude {
namespace {

// Points (body particles) in cells of side dp, for the fluid's distance to them.
class BodyParticleCells {
public:
  BodyParticleCells(const std::vector<std::array<double, 3>>& points, double dp) : dp_(dp) {
    for (const auto& p : points) cells_[key(p[0], p[1], p[2])].push_back(p);
  }
  bool empty() const { return cells_.empty(); }
  // The distance from p to the nearest body particle, up to dp (dp when none is nearer).
  double distance(const double p[3]) const {
    double best = dp_ * dp_;
    const long c[3] = {cell(p[0]), cell(p[1]), cell(p[2])};
    for (long k = c[2] - 1; k <= c[2] + 1; ++k)
      for (long j = c[1] - 1; j <= c[1] + 1; ++j)
        for (long i = c[0] - 1; i <= c[0] + 1; ++i) {
          const auto it = cells_.find(lattice_key(i, j, k));
          if (it == cells_.end()) continue;
          for (const auto& q : it->second) {
            const double dx = p[0] - q[0], dy = p[1] - q[1], dz = p[2] - q[2];
            best = std::min(best, dx * dx + dy * dy + dz * dz);
          }
        }
    return std::sqrt(best);
  }

private:
  long cell(double v) const { return long(std::floor(v / dp_)); }
  std::uint64_t key(double x, double y, double z) const { return lattice_key(cell(x), cell(y), cell(z)); }
  double dp_;
  std::unordered_map<std::uint64_t, std::vector<std::array<double, 3>>> cells_;
};

// The case's floating bodies' solids (mesh or box) and their particles, for the fluid they cover.
class BodyCover {
public:
  BodyCover(const CaseConfig& c, const ParticleStore& built, double contact)
      : dim_(c.dim), contact_(contact), particles_(body_points(built), c.dp) {
    const ParticleLattice L{{c.lattice_origin[0], c.lattice_origin[1], c.lattice_origin[2]},
                            c.dp, c.lattice == Lattice::centred ? 0.5 : 0.0, c.dim};
    for (const GeometryItem& g : c.geometry) {
      if (g.kind != GeometryKind::obstacle || g.body < 0) continue;
      items_.push_back({g.box, g.mesh ? std::make_unique<MeshSolid>(*g.mesh, L, c.dp) : nullptr});
    }
  }
  bool covers(const double p[3]) const {
    if (particles_.distance(p) < contact_) return true;
    for (const Item& it : items_) {
      bool in_box = true;
      for (int a = 0; a < 3; ++a)
        if (!(dim_ == 2 && a == 1)) in_box = in_box && p[a] > it.box.min[a] && p[a] < it.box.max[a];
      if (in_box && (!it.mesh || it.mesh->contains(p))) return true;
    }
    return false;
  }

private:
  struct Item {
    Box box;
    std::unique_ptr<MeshSolid> mesh;
  };
  int dim_;
  double contact_;
  BodyParticleCells particles_;
  std::vector<Item> items_;
};

// Appends particle i of `from` to `to` under id; the walls' arrays only for a wall (to's boundary
// range), a body particle's body coordinates left to be set when its body is attached.
void append(ParticleStore& to, const ParticleStore& from, std::size_t i, std::uint32_t id, bool wall) {
  for_each_field_of([&](const FieldInfo& f, auto& w, const auto& v) {
    if (f.set != FieldSet::ghost_marks && !v.empty() && (wall || !walls_only(f.set))) w.push_back(v[i]);
  }, to, from);
  to.id.back() = id;
  if (wall && from.has_bodies())
    for (auto* v : {&to.body_lx, &to.body_ly, &to.body_lz}) v->back() = 0;
}

bool is_body(const ParticleStore& s, std::size_t i) { return s.has_bodies() && s.body[i] != 0; }

} // namespace

std::vector<std::array<double, 3>> body_points(const ParticleStore& s) {
  std::vector<std::array<double, 3>> p;
  for (std::size_t i = 0; i < s.boundary_count(); ++i)
    if (s.has_bodies() && s.body[i] != 0 && !s.is_ghost(i)) p.push_back({s.x[i], s.y[i], s.z[i]});
  return p;
}

double contact_distance(const ParticleStore& s, const std::vector<std::array<double, 3>>& bodies, double dp) {
  const BodyParticleCells cells(bodies, dp);
  double d = dp;
  if (cells.empty()) return d;
  for (std::size_t i = s.fluid_begin(); i < s.size(); ++i) {
    if (s.is_ghost(i)) continue;
    const double p[3] = {s.x[i], s.y[i], s.z[i]};
    d = std::min(d, cells.distance(p));
  }
  return d;
}

std::size_t fixed_wall_count(const ParticleStore& s) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < s.boundary_count(); ++i) n += is_body(s, i) || s.is_ghost(i) ? 0 : 1;
  return n;
}

ContinuedFlow continue_flow(const CaseConfig& c, const ParticleStore& built, const CheckpointData& previous,
                            bool with_bodies, double contact) {
  const ParticleStore& old = previous.particles;
  ContinuedFlow out;
  out.clock = previous.clock;
  // The counters of what this run does start from zero; time and step count go on.
  out.clock.excluded = 0;
  out.clock.dt_clamped = 0;
  out.clock.interactions = 0;
  ParticleStore& s = out.particles;
  // Fixed walls: this case's particle of the same id (the builder numbers its particles by their
  // index), with the checkpoint's density and velocity (a DBC wall's density is its own state).
  for (std::size_t i = 0; i < old.boundary_count(); ++i) {
    if (is_body(old, i) || old.is_ghost(i)) continue;
    const std::uint32_t id = old.id[i];
    if (id >= built.boundary_count() || is_body(built, id) || built.x[id] != old.x[i] || built.y[id] != old.y[i] ||
        built.z[id] != old.z[i]) {
      ++out.foreign_walls;
      continue;
    }
    append(s, built, id, id, true);
    s.rho.back() = old.rho[i];
    s.vx.back() = old.vx[i]; s.vy.back() = old.vy[i]; s.vz.back() = old.vz[i];
    ++out.fixed_walls;
  }
  // The bodies as this case places them, numbered after every particle the run has made.
  auto& next_id = out.clock.open_boundaries.next_id;
  for (std::size_t i = 0; i < built.boundary_count(); ++i)
    if (is_body(built, i)) {
      if (with_bodies) append(s, built, i, std::uint32_t(next_id), true);
      ++next_id; // on every rank: the clock is the run's
    }
  out.ids_exhausted = next_id > 0xffffffffULL;
  const std::size_t nb = s.x.size();
  out.contact = std::clamp(contact, 0.5 * c.dp, c.dp);
  const BodyCover cover(c, built, out.contact);
  for (std::size_t i = old.fluid_begin(); i < old.size(); ++i) {
    if (old.is_ghost(i)) continue;
    const double p[3] = {old.x[i], old.y[i], old.z[i]};
    if (cover.covers(p)) { ++out.removed; continue; }
    append(s, old, i, old.id[i], false);
  }
  s.set_boundary_count(nb);
  return out;
}

} // namespace froude
