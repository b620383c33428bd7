#include "froude/geometry/mesh_validation.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <fmt/format.h>

#include <array>
#include <cstdint>
#include <iterator>
#include <set>
#include <unordered_map>
#include <utility>
#include <vector>

#include "froude/io/input_error.hpp"

namespace froude {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;

struct EdgeUse {
  std::uint32_t face;
  bool forward; // walked from the lower to the higher vertex index
};

std::size_t self_intersections(const TriangleMesh& m, std::size_t& faces) {
  SurfaceMesh sm;
  std::vector<SurfaceMesh::Vertex_index> vi;
  vi.reserve(m.vertices.size());
  for (const auto& p : m.vertices) vi.push_back(sm.add_vertex(Kernel::Point_3(p[0], p[1], p[2])));
  for (const auto& t : m.triangles) sm.add_face(vi[t[0]], vi[t[1]], vi[t[2]]);
  std::vector<std::pair<SurfaceMesh::Face_index, SurfaceMesh::Face_index>> pairs;
  CGAL::Polygon_mesh_processing::self_intersections(sm, std::back_inserter(pairs));
  std::set<std::size_t> involved;
  for (const auto& [a, b] : pairs) { involved.insert(std::size_t(a)); involved.insert(std::size_t(b)); }
  faces = involved.size();
  return pairs.size();
}

} // namespace

MeshDefects find_mesh_defects(const TriangleMesh& m) {
  MeshDefects d;
  const std::size_t nf = m.triangles.size();
  std::unordered_map<std::uint64_t, std::vector<EdgeUse>> edges;
  edges.reserve(nf * 2);
  for (std::uint32_t f = 0; f < nf; ++f)
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t i = m.triangles[f][e], j = m.triangles[f][(e + 1) % 3];
      edges[(std::uint64_t(std::min(i, j)) << 32) | std::max(i, j)].push_back({f, i < j});
    }
  std::vector<char> hole(nf, 0), nonman(nf, 0);
  std::vector<std::vector<std::pair<std::uint32_t, bool>>> nbr(nf); // neighbour, same direction
  for (const auto& [key, uses] : edges) {
    if (uses.size() == 1) hole[uses[0].face] = 1;
    if (uses.size() > 2)
      for (const auto& u : uses) nonman[u.face] = 1;
    if (uses.size() == 2) {
      const bool same = uses[0].forward == uses[1].forward;
      nbr[uses[0].face].push_back({uses[1].face, same});
      nbr[uses[1].face].push_back({uses[0].face, same});
    }
  }
  for (std::size_t f = 0; f < nf; ++f) { d.hole_faces += hole[f]; d.non_manifold_faces += nonman[f]; }
  // Orientation: propagate a parity over each connected patch; faces walking a shared edge the
  // same way as their neighbour get the other parity. The smaller class per patch is "flipped".
  std::vector<int> parity(nf, -1);
  std::vector<std::uint32_t> stack;
  for (std::uint32_t s = 0; s < nf; ++s) {
    if (parity[s] >= 0) continue;
    std::size_t count[2] = {0, 0};
    parity[s] = 0;
    stack.push_back(s);
    while (!stack.empty()) {
      const std::uint32_t f = stack.back();
      stack.pop_back();
      ++count[parity[f]];
      for (const auto& [g, same] : nbr[f])
        if (parity[g] < 0) {
          parity[g] = parity[f] ^ int(same);
          stack.push_back(g);
        }
    }
    d.flipped_faces += std::min(count[0], count[1]);
  }
  if (d.hole_faces == 0 && d.non_manifold_faces == 0 && d.flipped_faces == 0) {
    d.inverted = mesh_properties(m).volume < 0;
    d.intersecting_pairs = self_intersections(m, d.intersecting_faces);
  }
  return d;
}

void require_solid(const TriangleMesh& m, const std::string& label) {
  const MeshDefects d = find_mesh_defects(m);
  const std::size_t nf = m.triangles.size();
  if (d.hole_faces)
    throw InputError(fmt::format("{}: the mesh is not closed: {} of its {} faces border a hole (an edge no other face "
                                 "shares)", label, d.hole_faces, nf));
  if (d.non_manifold_faces)
    throw InputError(fmt::format("{}: the mesh is not a manifold: {} of its {} faces share an edge with more than one "
                                 "other face", label, d.non_manifold_faces, nf));
  if (d.flipped_faces)
    throw InputError(fmt::format("{}: the normals are not consistent: {} of its {} faces are flipped against their "
                                 "neighbours", label, d.flipped_faces, nf));
  if (d.inverted)
    throw InputError(fmt::format("{}: the normals point inwards (all {} faces; the enclosed volume is negative): "
                                 "reverse the vertex order of every face", label, nf));
  if (d.intersecting_pairs)
    throw InputError(fmt::format("{}: the mesh intersects itself: {} pairs of faces cross ({} of its {} faces)", label,
                                 d.intersecting_pairs, d.intersecting_faces, nf));
}

} // namespace froude
