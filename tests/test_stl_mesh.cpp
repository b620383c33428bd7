// STL reading and mesh checks: exact volumes and areas of closed meshes (unit cube, octahedron),
// detection of holes and flipped triangles, and one clear message for malformed files.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "froude/geometry/stl_mesh.hpp"
#include "froude/io/input_error.hpp"
#include "process.hpp"
#include "test_support.hpp"

using froude::InputError;
using froude::mesh_properties;
using froude::parse_stl;
using froude::TriangleMesh;

namespace {

TriangleMesh cube() { return froude::read_stl(froude::test::source_path("tests/data/stl/unit-cube-ascii.stl")); }

// A binary STL of the mesh, every vertex mapped by f.
template <class F>
std::string to_binary(const TriangleMesh& m, F&& f) {
  std::string b(80, ' ');
  const auto n = std::uint32_t(m.triangles.size());
  b.append(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : m.triangles) {
    const float normal[3] = {0, 0, 0};
    b.append(reinterpret_cast<const char*>(normal), 12);
    for (const auto v : t) {
      const auto p = f(m.vertices[v]);
      const float c[3] = {float(p[0]), float(p[1]), float(p[2])};
      b.append(reinterpret_cast<const char*>(c), 12);
    }
    b.append(2, '\0');
  }
  return b;
}

// ASCII STL of the octahedron |x| + |y| + |z| <= 1 with outward normals.
std::string octahedron_stl() {
  std::string s = "solid octa\n";
  const double v[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (int sx : {0, 1})
    for (int sy : {2, 3})
      for (int sz : {4, 5}) {
        // Outward order: (x, y, z) is counter-clockwise seen from outside when the signs' product is > 0.
        const bool ccw = ((sx == 0) == (sy == 2)) == (sz == 4);
        s += "facet normal 0 0 0\nouter loop\n";
        for (int k : {sx, ccw ? sy : sz, ccw ? sz : sy}) s += fmt::format("vertex {} {} {}\n", v[k][0], v[k][1], v[k][2]);
        s += "endloop\nendfacet\n";
      }
  return s + "endsolid octa\n";
}

std::string expect_error(const std::string& text) {
  try {
    parse_stl(text, "hull.stl");
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted: " << text.substr(0, 60);
  return "";
}

} // namespace

TEST(StlMesh, AsciiUnitCube) {
  const TriangleMesh m = cube();
  EXPECT_FALSE(m.binary);
  EXPECT_EQ(m.triangles.size(), 12u);
  EXPECT_EQ(m.vertices.size(), 8u);
  const auto p = mesh_properties(m);
  EXPECT_TRUE(p.closed());
  EXPECT_TRUE(p.oriented());
  EXPECT_NEAR(p.volume, 1.0, 1e-12); // exact for a polyhedron
  EXPECT_NEAR(p.area, 6.0, 1e-12);
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(p.centroid[a], 0.5, 1e-12);
    EXPECT_EQ(p.lo[a], 0.0);
    EXPECT_EQ(p.hi[a], 1.0);
  }
}

TEST(StlMesh, BinaryScaledAndShiftedCube) {
  // 2 x 3 x 4 box shifted by (10, -5, 1): volume 24, area 52, centroid (11, -3.5, 3).
  const std::string b = to_binary(cube(), [](const std::array<double, 3>& v) {
    return std::array<double, 3>{10 + 2 * v[0], -5 + 3 * v[1], 1 + 4 * v[2]};
  });
  const TriangleMesh m = parse_stl(b, "box.stl");
  EXPECT_TRUE(m.binary);
  const auto p = mesh_properties(m);
  EXPECT_TRUE(p.oriented());
  EXPECT_NEAR(p.volume, 24.0, 1e-9);
  EXPECT_NEAR(p.area, 52.0, 1e-9);
  EXPECT_NEAR(p.centroid[0], 11.0, 1e-9);
  EXPECT_NEAR(p.centroid[1], -3.5, 1e-9);
  EXPECT_NEAR(p.centroid[2], 3.0, 1e-9);
}

TEST(StlMesh, OctahedronVolume) {
  // Vertices at +-1 on each axis: volume 4/3, area 8 * sqrt(3)/2 * 2 = 4 sqrt(3).
  const std::string s = octahedron_stl();
  const auto p = mesh_properties(parse_stl(s, "octa.stl"));
  EXPECT_TRUE(p.oriented());
  EXPECT_NEAR(p.volume, 4.0 / 3.0, 1e-12);
  EXPECT_NEAR(p.area, 4.0 * std::sqrt(3.0), 1e-12);
}

TEST(StlMesh, DetectsHolesFlipsAndInwardNormals) {
  TriangleMesh m = cube();
  TriangleMesh holed = m;
  holed.triangles.pop_back();
  const auto ph = mesh_properties(holed);
  EXPECT_FALSE(ph.closed());
  EXPECT_EQ(ph.boundary_edges, 3u);

  TriangleMesh flipped = m;
  std::swap(flipped.triangles[0][1], flipped.triangles[0][2]);
  const auto pf = mesh_properties(flipped);
  EXPECT_TRUE(pf.closed());
  EXPECT_FALSE(pf.oriented());
  EXPECT_EQ(pf.flipped_edges, 3u);

  for (auto& t : m.triangles) std::swap(t[1], t[2]);
  const auto pi = mesh_properties(m);
  EXPECT_TRUE(pi.oriented());
  EXPECT_NEAR(pi.volume, -1.0, 1e-12);
}

TEST(StlMesh, DropsDegenerateTriangles) {
  const std::string s =
      "solid d\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 0 0 0\nvertex 1 0 0\nendloop\nendfacet\n"
      "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid d\n";
  const TriangleMesh m = parse_stl(s, "d.stl");
  EXPECT_EQ(m.triangles.size(), 1u);
  EXPECT_EQ(m.degenerate_dropped, 1u);
}

TEST(StlMesh, MalformedFilesNameFileAndLine) {
  const std::string head = "solid x\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n";
  EXPECT_EQ(expect_error(head + "  vertex 0 1 zz\n"), "hull.stl:6: expected a vertex z (a finite number), got 'zz'");
  EXPECT_EQ(expect_error(head + "  vertex 0 1 nan\n"), "hull.stl:6: expected a vertex z (a finite number), got 'nan'");
  EXPECT_EQ(expect_error(head + "  vertex 0 1 0\n endloop\nendfacet\n"),
            "hull.stl:8: expected 'facet' or 'endsolid', got the end of the file");
  EXPECT_EQ(expect_error(head + "  vertex 0 1 0\n endloop\n"), "hull.stl:7: expected 'endfacet', got the end of the file");
  EXPECT_EQ(expect_error("solid x\nfacet normal 0 0 1\n outer lop\n"), "hull.stl:3: expected 'loop', got 'lop'");
  EXPECT_EQ(expect_error("solid empty\nendsolid empty\n"), "hull.stl: the mesh has no (non-degenerate) triangles");
  EXPECT_NE(expect_error("PK\x03\x04 zip file").find("hull.stl: not an STL file"), std::string::npos);
  EXPECT_NE(expect_error("").find("not an STL file"), std::string::npos);
  // Binary with a NaN coordinate in its second triangle.
  std::string b = to_binary(cube(), [](const std::array<double, 3>& v) { return v; });
  const float nan = NAN;
  std::memcpy(b.data() + 84 + 50 + 12 + 4, &nan, 4);
  EXPECT_EQ(expect_error(b), "hull.stl: triangle 2: vertex 1 has a non-finite coordinate");
}

TEST(StlMesh, CliReportsAndRejects) {
  const std::string bin = FROUDE_BINARY;
  auto r = froude::test::run_process({bin, "mesh", froude::test::source_path("tests/data/stl/unit-cube-ascii.stl")});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const auto bad = std::filesystem::temp_directory_path() / "froude_bad_mesh.stl";
  std::ofstream(bad) << "solid s\nfacet normal 0 0 1\nouter loop\nvertex 1 2\n";
  r = froude::test::run_process({bin, "mesh", bad.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "froude: error: " + bad.string() + ":4: expected a vertex z, got the end of the file\n");
}

TEST(StlMesh, MassPropertiesExact) {
  // Box 2 x 3 x 4 shifted to (10, -5, 1), rotated 30 deg about z through its centre, density 500:
  // m = 12,000 kg, I = R diag(m (b^2 + c^2) / 12, ...) R^T about the CoG (11, -3.5, 3).
  const double ang = 30 * M_PI / 180, ca = std::cos(ang), sa = std::sin(ang);
  const std::string b = to_binary(cube(), [&](const std::array<double, 3>& v) {
    const double x = 2 * v[0] - 1, y = 3 * v[1] - 1.5, z = 4 * v[2] - 2; // centred box
    return std::array<double, 3>{11 + ca * x - sa * y, -3.5 + sa * x + ca * y, 3 + z};
  });
  const auto mp = froude::mass_properties(mesh_properties(parse_stl(b, "box.stl")), 500);
  const double m = 12000, Ix = m * (9 + 16) / 12, Iy = m * (4 + 16) / 12, Iz = m * (4 + 9) / 12;
  EXPECT_NEAR(mp.mass, m, 1e-6 * m); // float32 STL coordinates: 1e-6 relative
  EXPECT_NEAR(mp.cog[0], 11, 1e-6 * 11);
  EXPECT_NEAR(mp.cog[1], -3.5, 1e-6 * 3.5);
  EXPECT_NEAR(mp.cog[2], 3, 1e-6 * 3);
  EXPECT_NEAR(mp.inertia[0][0], ca * ca * Ix + sa * sa * Iy, 1e-5 * Ix);
  EXPECT_NEAR(mp.inertia[1][1], sa * sa * Ix + ca * ca * Iy, 1e-5 * Ix);
  EXPECT_NEAR(mp.inertia[0][1], ca * sa * (Ix - Iy), 1e-5 * Ix);
  EXPECT_NEAR(mp.inertia[2][2], Iz, 1e-5 * Iz);
  EXPECT_NEAR(mp.inertia[0][2], 0, 1e-5 * Ix);
  EXPECT_NEAR(mp.inertia[1][2], 0, 1e-5 * Ix);
}

TEST(StlMesh, OctahedronInertia) {
  // |x| + |y| + |z| <= 1: integral x^2 dV = 8 x 2/5! = 2/15, so I_xx = 4/15 at density 1.
  const std::string s = octahedron_stl();
  const auto mp = froude::mass_properties(mesh_properties(parse_stl(s, "octa.stl")), 1.0);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(mp.inertia[i][j], i == j ? 4.0 / 15.0 : 0.0, 1e-12) << i << j;
}
