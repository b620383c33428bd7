#pragma once
// Triangle meshes from STL files (binary or ASCII), with the checks a hull or body needs before
// particles are generated from it: closed, consistently oriented, outward normals, its volume.
// Our own reader (rather than a library's) so that every malformed file gets one message naming
// the file and the line or triangle; it is fuzzed (tools/fuzz.sh).
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace froude {

struct TriangleMesh {
  std::vector<std::array<double, 3>> vertices;        // file units; equal coordinates merged
  std::vector<std::array<std::uint32_t, 3>> triangles; // indices into vertices, file order
  std::size_t degenerate_dropped = 0;                 // triangles with a repeated vertex
  bool binary = false;
};

// Throws InputError ("FILE:LINE: ..." for ASCII, "FILE: triangle N: ..." for binary).
TriangleMesh parse_stl(std::string_view bytes, const std::string& label);
TriangleMesh read_stl(const std::string& path);

struct MeshProperties {
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  double area = 0;
  double volume = 0;                // signed: > 0 when the normals point outwards
  double centroid[3] = {0, 0, 0};   // of the enclosed volume (meaningful when closed)
  // Second moment of the enclosed volume about its centroid, S_ij = integral (x_i - c_i)(x_j - c_j) dV
  // (exact for the polyhedron, by the divergence theorem over tetrahedra); the inertia tensor
  // of a body of density rho is rho (trace(S) I - S).
  double second_moment[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  std::size_t boundary_edges = 0;   // used by one triangle only: a hole
  std::size_t non_manifold_edges = 0; // used by more than two triangles
  std::size_t flipped_edges = 0;    // two triangles walking the edge the same way
  bool closed() const { return boundary_edges == 0 && non_manifold_edges == 0; }
  bool oriented() const { return closed() && flipped_edges == 0; }
};

MeshProperties mesh_properties(const TriangleMesh& m);

// Mass properties of a closed mesh filled with uniform density: mass, centre of gravity and the
// inertia tensor about it.
struct MassProperties {
  double mass = 0;
  double cog[3] = {0, 0, 0};
  double inertia[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
};
MassProperties mass_properties(const MeshProperties& p, double density);

} // namespace froude
