#include "froude/geometry/conforming_layers.hpp"

#include "froude/geometry/body_frame.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>

namespace froude {
namespace {

// The relaxation: a short-ranged repulsion between particles of one layer, moved along the
// layer only and put back at its depth after every move. 60 iterations of at most 0.1 dp move
// a particle up to a few dp: enough to even out the crowding that the first placement leaves at
// convex edges (the chines, the keel, the transom), where two faces' bands meet.
constexpr int kIterations = 60;
constexpr double kRange = 1.5;   // repulsion range, in dp (the first ring of an even layer)
constexpr double kMaxStep = 0.1; // largest move per iteration, in dp
constexpr double kOnPlane = 0.25; // within this of a mirror plane (in dp) a particle sits on it
constexpr double kSettled = 1e-3; // no particle moves further than this (in dp): relaxed

struct Node {
  double p[3];
  double depth;  // the layer's depth (m)
  int layer;
  unsigned on_plane = 0; // bit m: sits on mirror m
  const MeshSite* site;
};

// Whether p, whose nearest surface point is q, lies inside (on the surface counts as inside, as
// the lattice's sites on a face do). p - q points inwards for a point inside: the nearest
// triangle's normal decides, or (at a sharp re-entrant edge, where it may not) the inside test.
bool inside_near(const MeshSolid& solid, const double p[3], const NearestPoint& q) {
  if (q.distance <= 1e-6 * solid.lattice().dp) return true;
  double s = 0;
  for (int a = 0; a < 3; ++a) s -= (p[a] - q.point[a]) / q.distance * q.normal[a];
  return std::fabs(s) > 0.5 ? s > 0 : solid.contains(p);
}

// Moves p to `depth` inside the surface along the normal of its nearest point; false when the
// surface is out of reach.
bool put_at_depth(const MeshSolid& solid, double depth, double p[3]) {
  NearestPoint q;
  if (!solid.nearest(p, q)) return false;
  const double dp = solid.lattice().dp;
  double in[3] = {-q.normal[0], -q.normal[1], -q.normal[2]};
  if (q.distance > 1e-6 * dp) {
    const bool inside = inside_near(solid, p, q);
    for (int a = 0; a < 3; ++a) in[a] = (inside ? 1 : -1) * (p[a] - q.point[a]) / q.distance;
  }
  if (solid.lattice().dim == 2) {
    in[1] = 0;
    const double n = std::hypot(in[0], in[2]);
    if (!(n > 0)) return false;
    in[0] /= n;
    in[2] /= n;
  }
  for (int a = 0; a < 3; ++a) p[a] = q.point[a] + depth * in[a];
  if (solid.lattice().dim == 2) p[1] = 0;
  return true;
}

void keep_to_domain(const std::vector<MirrorPlane>& mirrors, Node& n) {
  for (std::size_t m = 0; m < mirrors.size(); ++m) {
    const MirrorPlane& pl = mirrors[m];
    double& x = n.p[pl.axis];
    if (n.on_plane & (1u << m)) x = pl.at;
    else if ((x - pl.at) * pl.side < 0) x = 2 * pl.at - x;
  }
}

// Nodes by cell of side kRange dp.
class CellIndex {
public:
  CellIndex(const std::vector<Node>& nodes, double side) : side_(side) {
    for (std::uint32_t i = 0; i < nodes.size(); ++i) cells_[key(nodes[i].p, 0, 0, 0)].push_back(i);
  }
  template <class F>
  void around(const double p[3], F&& f) const {
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const auto it = cells_.find(key(p, dx, dy, dz));
          if (it == cells_.end()) continue;
          for (std::uint32_t j : it->second) f(j);
        }
  }

private:
  std::uint64_t key(const double p[3], int dx, int dy, int dz) const {
    return lattice_key(long(std::floor(p[0] / side_)) + dx, long(std::floor(p[1] / side_)) + dy,
                       long(std::floor(p[2] / side_)) + dz);
  }
  double side_;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells_;
};

// The push on node i from the nodes of its layer (and their mirror images) within range.
void push(const std::vector<Node>& nodes, const CellIndex& cells, const std::vector<MirrorPlane>& mirrors,
          std::size_t i, double range, double out[3]) {
  const Node& a = nodes[i];
  out[0] = out[1] = out[2] = 0;
  const auto add = [&](const double* from) {
    const double d[3] = {a.p[0] - from[0], a.p[1] - from[1], a.p[2] - from[2]};
    const double r = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (!(r > 1e-12 * range) || r >= range) return;
    const double w = (1 - r / range) * (1 - r / range) / r;
    for (int k = 0; k < 3; ++k) out[k] += w * d[k];
  };
  cells.around(a.p, [&](std::uint32_t j) {
    if (j != i && nodes[j].layer == a.layer) add(nodes[j].p);
  });
  // The image of node j across a plane is as far from i as j is from i's image.
  for (std::size_t m = 0; m < mirrors.size(); ++m) {
    const MirrorPlane& pl = mirrors[m];
    if (std::fabs(a.p[pl.axis] - pl.at) >= range) continue;
    double mirrored[3] = {a.p[0], a.p[1], a.p[2]};
    mirrored[pl.axis] = 2 * pl.at - a.p[pl.axis];
    cells.around(mirrored, [&](std::uint32_t j) {
      if (nodes[j].layer != a.layer || (nodes[j].on_plane & (1u << m))) return; // on it: its own image
      double image[3] = {nodes[j].p[0], nodes[j].p[1], nodes[j].p[2]};
      image[pl.axis] = 2 * pl.at - image[pl.axis];
      add(image);
    });
  }
}

// Each layer's band [depth - dp/2, depth + dp/2) as a volume (2-D: an area in the section y = 0),
// on the domain side of the mirrors, summed over a lattice kFine times finer than the case's. The
// case's lattice alone counts a layer's band with a scatter of up to ±10 % on a sphere (the sites
// of a thin shell), which would bring the lattice's cut back as the outer layer's density.
constexpr int kFine = 4;

std::vector<double> band_volumes(const MeshSolid& solid, int layers, double first_depth,
                                 const std::vector<MirrorPlane>& mirrors) {
  const ParticleLattice& L = solid.lattice();
  const double dp = L.dp, deepest = (first_depth + layers - 0.5) * dp;
  const double cell = std::pow(dp / kFine, L.dim);
  const long* lo = solid.index_lo();
  const long* hi = solid.index_hi();
  std::vector<double> volume(std::size_t(layers), 0.0);
  const int ny = L.dim == 3 ? kFine : 1;
  for (long k = lo[2]; k <= hi[2]; ++k)
    for (long j = lo[1]; j <= hi[1]; ++j)
      for (long i = lo[0]; i <= hi[0]; ++i) {
        const double c[3] = {L.coord(0, i), L.dim == 3 ? L.coord(1, j) : 0.0, L.coord(2, k)};
        NearestPoint q;
        if (!solid.nearest(c, q) || q.distance > deepest + dp) continue; // no band reaches this cell
        for (int c2 = 0; c2 < kFine; ++c2)
          for (int c1 = 0; c1 < ny; ++c1)
            for (int c0 = 0; c0 < kFine; ++c0) {
              const int sub[3] = {c0, c1, c2};
              double p[3];
              for (int a = 0; a < 3; ++a)
                p[a] = L.dim == 2 && a == 1 ? 0.0 : c[a] + ((sub[a] + 0.5) / kFine - 0.5) * dp;
              bool beyond = false;
              for (const MirrorPlane& m : mirrors) beyond = beyond || (p[m.axis] - m.at) * m.side < 0;
              NearestPoint s;
              if (beyond || !solid.nearest(p, s) || s.distance >= deepest || !inside_near(solid, p, s)) continue;
              const long band = long(std::floor(s.distance / dp - (first_depth - 0.5)));
              if (band >= 0 && band < layers) volume[std::size_t(band)] += cell;
            }
      }
  return volume;
}

double nearest_in_layer(const std::vector<Node>& nodes, const CellIndex& cells, std::size_t i, std::size_t* who) {
  double best = std::numeric_limits<double>::max();
  cells.around(nodes[i].p, [&](std::uint32_t j) {
    if (j == i || nodes[j].layer != nodes[i].layer) return;
    const double d[3] = {nodes[i].p[0] - nodes[j].p[0], nodes[i].p[1] - nodes[j].p[1], nodes[i].p[2] - nodes[j].p[2]};
    const double r = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (r < best) { best = r; if (who) *who = j; }
  });
  return best;
}

// Brings each layer to its count (its band's volume over dp^dim; a particle on a mirror plane
// stands for half its volume on the domain side): the most crowded particles go, or new ones are
// put half a dp beyond the loneliest, away from their nearest neighbour. The relaxation evens
// out what this leaves.
void match_counts(const MeshSolid& solid, const std::vector<MirrorPlane>& mirrors, const std::vector<double>& volume,
                  std::vector<Node>& nodes) {
  const double dp = solid.lattice().dp, unit = std::pow(dp, solid.lattice().dim);
  for (std::size_t layer = 0; layer < volume.size(); ++layer) {
    const CellIndex cells(nodes, kRange * dp);
    std::vector<std::pair<double, std::size_t>> by_gap; // (nearest neighbour's distance, node)
    std::size_t on_plane = 0;
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      if (nodes[i].layer != int(layer)) continue;
      if (nodes[i].on_plane) { ++on_plane; continue; } // kept: they hold the mirror's seam
      by_gap.emplace_back(nearest_in_layer(nodes, cells, i, nullptr), i);
    }
    const long target = std::lround(volume[layer] / unit + 0.5 * double(on_plane));
    long change = target - long(by_gap.size() + on_plane);
    // Ties (a lattice's equal gaps) go by position, so that a body placed anew, whose coordinates
    // in its frame differ by round-off, makes the same choices.
    const auto key = [&](const std::pair<double, std::size_t>& g) {
      const double* p = nodes[g.second].p;
      return std::array<long long, 4>{std::llround(std::min(g.first / dp, 1e6) * 1e6), std::llround(p[0] / dp * 1e6),
                                      std::llround(p[1] / dp * 1e6), std::llround(p[2] / dp * 1e6)};
    };
    std::sort(by_gap.begin(), by_gap.end(), [&](const auto& x, const auto& y) { return key(x) < key(y); });
    std::vector<char> drop(nodes.size(), 0);
    if (change < 0) {
      for (std::size_t n = 0; n < by_gap.size() && change < 0; ++n) {
        std::size_t partner = by_gap[n].second;
        nearest_in_layer(nodes, cells, by_gap[n].second, &partner);
        if (drop[partner]) continue; // its crowding is already relieved
        drop[by_gap[n].second] = 1;
        ++change;
      }
      std::vector<Node> kept;
      for (std::size_t i = 0; i < nodes.size(); ++i)
        if (!drop[i]) kept.push_back(nodes[i]);
      nodes = std::move(kept);
    }
    // Two lonely particles a dp apart, their neighbours on the far sides, would both put theirs
    // at the middle, on the same point, where the relaxation cannot part them (found on the
    // Fridsma at dp 0.023 m: three pairs): a new particle nearer than half a dp to one already
    // added leaves the place to it.
    const std::size_t first_added = nodes.size();
    auto taken = [&](const double* p) {
      for (std::size_t j = first_added; j < nodes.size(); ++j) {
        const double d[3] = {p[0] - nodes[j].p[0], p[1] - nodes[j].p[1], p[2] - nodes[j].p[2]};
        if (d[0] * d[0] + d[1] * d[1] + d[2] * d[2] < 0.25 * dp * dp) return true;
      }
      return false;
    };
    for (std::size_t n = by_gap.size(); change > 0 && n-- > 0;) {
      const Node a = nodes[by_gap[n].second]; // a copy: push_back below may move the nodes
      std::size_t partner = by_gap[n].second;
      const double r = nearest_in_layer(nodes, cells, by_gap[n].second, &partner);
      Node b = a;
      b.on_plane = 0;
      for (int k = 0; k < 3; ++k)
        b.p[k] += partner != by_gap[n].second ? 0.5 * dp * (a.p[k] - nodes[partner].p[k]) / r : (k == 0 ? 0.5 * dp : 0.0);
      if (!put_at_depth(solid, b.depth, b.p)) continue;
      keep_to_domain(mirrors, b);
      if (taken(b.p)) continue;
      nodes.push_back(b);
      --change;
    }
  }
}

void relax(const MeshSolid& solid, const std::vector<MirrorPlane>& mirrors, std::vector<Node>& nodes) {
  const double dp = solid.lattice().dp, range = kRange * dp;
  std::vector<double> move(3 * nodes.size());
  for (int it = 0; it < kIterations; ++it) {
    const CellIndex cells(nodes, range);
    const double cap = kMaxStep * dp * (1 - 0.9 * it / kIterations); // shrinking moves settle it
    double largest = 0;
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      double f[3];
      push(nodes, cells, mirrors, i, range, f);
      const double n = std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]) * dp;
      const double scale = n > cap ? cap / n : 1.0;
      for (int k = 0; k < 3; ++k) move[3 * i + k] = f[k] * dp * scale;
      largest = std::max(largest, n * scale);
    }
    if (largest < kSettled * dp) break;
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      Node& n = nodes[i];
      double p[3] = {n.p[0] + move[3 * i], n.p[1] + move[3 * i + 1], n.p[2] + move[3 * i + 2]};
      if (!put_at_depth(solid, n.depth, p)) continue; // (cannot happen within the reach; stays)
      for (int k = 0; k < 3; ++k) n.p[k] = p[k];
      keep_to_domain(mirrors, n);
    }
  }
}

void measure(const MeshSolid& solid, const std::vector<Node>& nodes, ConformingStats& stats) {
  const double dp = solid.lattice().dp;
  const CellIndex cells(nodes, kRange * dp);
  double min_r = std::numeric_limits<double>::max(), sum = 0;
  std::size_t counted = 0;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const double nearest = nearest_in_layer(nodes, cells, i, nullptr);
    if (nearest == std::numeric_limits<double>::max()) continue;
    min_r = std::min(min_r, nearest);
    sum += nearest;
    ++counted;
  }
  stats.layer_particles = nodes.size();
  stats.min_spacing = counted ? min_r / dp : 0;
  stats.mean_spacing = counted ? sum / double(counted) / dp : 0;
}

// The layers on `solid`'s lattice, in the frame the mesh is given in.
std::vector<MeshSite> layer_sites(const MeshSolid& solid, const TriangleMesh& mesh, MeshFill fill, int layers,
                                  double first_depth, const std::vector<MirrorPlane>& mirrors,
                                  MeshFillReport& report, ConformingStats& stats) {
  const double dp = solid.lattice().dp;
  const double last = first_depth + (layers - 1); // the deepest layer's depth, in dp
  const int bands = int(std::ceil(last + 0.5 - 1e-9));
  const std::vector<MeshSite> sites = mesh_sites(solid, mesh, fill, bands, report);
  std::vector<MeshSite> out;
  std::vector<Node> nodes;
  for (const MeshSite& s : sites) {
    bool beyond = false;
    unsigned on_plane = 0;
    const double xyz[3] = {s.x, s.y, s.z};
    for (std::size_t m = 0; m < mirrors.size(); ++m) {
      const double off = (xyz[mirrors[m].axis] - mirrors[m].at) * mirrors[m].side;
      if (off < -kOnPlane * dp) beyond = true;
      else if (off < kOnPlane * dp) on_plane |= 1u << m;
    }
    if (beyond) continue;
    // Site s proposes a particle for the layer whose band [depth - dp/2, depth + dp/2) holds it.
    const double depth = s.depth / dp;
    const long band = s.deep ? layers : long(std::floor(depth - (first_depth - 0.5)));
    if (band < 0) continue; // in the gap in front of the first layer (DBC)
    if (band >= layers) {
      if (fill == MeshFill::solid && (s.deep || depth >= last + 0.75)) out.push_back(s); // the solid's inside
      continue;
    }
    Node n{{s.x, s.y, s.z}, (first_depth + double(band)) * dp, int(band), on_plane, &s};
    if (!put_at_depth(solid, n.depth, n.p)) continue;
    keep_to_domain(mirrors, n);
    nodes.push_back(n);
  }
  match_counts(solid, mirrors, band_volumes(solid, layers, first_depth, mirrors), nodes);
  relax(solid, mirrors, nodes);
  measure(solid, nodes, stats);
  for (const Node& n : nodes) {
    MeshSite s = *n.site;
    s.x = n.p[0]; s.y = n.p[1]; s.z = n.p[2];
    NearestPoint q;
    if (!solid.nearest(n.p, q) || !(q.distance > 0)) continue;
    // Where the body is thinner than twice a layer's depth, that layer folds over the middle and
    // its particles come nearer to the opposite face than the layer's depth: a shallower layer
    // from that face already fills the place.
    if (q.distance < n.depth - 0.5 * dp) {
      ++stats.dropped;
      continue;
    }
    for (int a = 0; a < 3; ++a) s.normal[a] = float((q.point[a] - n.p[a]) / q.distance);
    s.depth = float(q.distance);
    stats.max_depth_error = std::max(stats.max_depth_error, std::fabs(q.distance - n.depth) / dp);
    s.deep = false;
    out.push_back(s);
  }
  stats.layer_particles -= stats.dropped;
  report.particles = out.size();
  return out;
}

// The mirror planes in the body's frame; false when one is not normal to a body axis.
bool planes_in_frame(const BodyFrame& f, const std::vector<MirrorPlane>& in, std::vector<MirrorPlane>& out) {
  for (const MirrorPlane& m : in) {
    int k = -1;
    for (int b = 0; b < 3; ++b)
      if (std::fabs(f.axis[b][m.axis]) > 1 - 1e-9) k = b;
    if (k < 0) return false;
    const double sign = f.axis[k][m.axis] > 0 ? 1.0 : -1.0;
    out.push_back({k, sign * (m.at - f.origin[m.axis]), m.side * int(sign)});
  }
  return true;
}

} // namespace

std::vector<MeshSite> conforming_sites(const TriangleMesh& mesh, const ParticleLattice& lattice, MeshFill fill,
                                       int layers, double first_depth, const std::vector<MirrorPlane>& mirrors,
                                       MeshFillReport& report, ConformingStats& stats) {
  const double reach = (first_depth + layers + 1) * lattice.dp;
  BodyFrame f = body_frame(mesh, lattice.dim);
  std::vector<MirrorPlane> planes;
  stats.body_frame = planes_in_frame(f, mirrors, planes);
  if (!stats.body_frame) { // the case's lattice proposes the sites
    const MeshSolid solid(mesh, lattice, reach);
    return layer_sites(solid, mesh, fill, layers, first_depth, mirrors, report, stats);
  }
  // In its own frame the body's vertices are the same wherever it is, to round-off. Rounded to
  // 1e-7 dp they are the same bit for bit, and so is everything made from them: the relaxation
  // would otherwise grow round-off into differences of a fraction of dp.
  TriangleMesh local = mesh;
  const double quantum = 1e-7 * lattice.dp;
  for (auto& v : local.vertices) {
    const double p[3] = {v[0], v[1], v[2]};
    f.to_body(p, v.data());
    for (double& x : v) x = std::round(x / quantum) * quantum;
  }
  ParticleLattice body_lattice;
  body_lattice.dp = lattice.dp;
  body_lattice.dim = lattice.dim;
  const MeshSolid solid(local, body_lattice, reach);
  std::vector<MeshSite> sites = layer_sites(solid, local, fill, layers, first_depth, planes, report, stats);
  for (MeshSite& s : sites) {
    const double q[3] = {s.x, s.y, s.z}, n[3] = {s.normal[0], s.normal[1], s.normal[2]};
    double p[3], w[3];
    f.to_case(q, p);
    f.to_case(n, w, true);
    s.x = p[0]; s.y = lattice.dim == 2 ? 0.0 : p[1]; s.z = p[2];
    for (int a = 0; a < 3; ++a) s.normal[a] = float(w[a]);
  }
  return sites;
}

} // namespace froude
