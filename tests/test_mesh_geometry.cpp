// Pre-processing geometry: mesh integrals against exact values, the checks that refuse
// broken meshes, particles from meshes on the case lattice (inside test, surface layers, volume
// error), transforms, mass-property overrides, and the fluid kept out of a mesh obstacle.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "froude/geometry/body_mass.hpp"
#include "froude/geometry/mesh_particles.hpp"
#include "froude/geometry/mesh_transform.hpp"
#include "froude/geometry/mesh_validation.hpp"
#include "froude/setup/case_builder.hpp"
#include "froude/setup/case_reader.hpp"
#include "froude/io/input_error.hpp"
#include "mesh_shapes.hpp"
#include "test_support.hpp"

using namespace froude;
using froude::test::box_mesh;
using froude::test::sphere_mesh;
using froude::test::wedge_mesh;

namespace {

std::string rejection(const TriangleMesh& m) {
  try {
    require_solid(m, "body.stl");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

ParticleLattice lattice(double dp, int dim = 3, double shift = 0.5) {
  ParticleLattice L;
  L.dp = dp;
  L.dim = dim;
  L.shift = shift;
  return L;
}

MeshFillReport fill(const TriangleMesh& m, const ParticleLattice& L, MeshFill f, int layers, std::size_t* count = nullptr) {
  const MeshSolid solid(m, L, std::max(layers, 1) * L.dp);
  MeshFillReport r;
  const auto sites = mesh_sites(solid, m, f, layers, r);
  if (count) *count = sites.size();
  return r;
}

} // namespace

// Box 0.3 x 0.5 x 0.7 m at (1, 2, 3): V = abc, CoG at the centre, I_xx = m (b^2 + c^2) / 12, no
// products of inertia. Exact for the polyhedron, so to round-off.
TEST(MeshIntegrals, BoxExact) {
  const MeshProperties p = mesh_properties(box_mesh({1, 2, 3}, {1.3, 2.5, 3.7}));
  const MassProperties mp = mass_properties(p, 1000);
  const double a = 0.3, b = 0.5, c = 0.7, m = 1000 * a * b * c;
  EXPECT_NEAR(p.volume / (a * b * c), 1, 1e-12);
  EXPECT_NEAR(mp.cog[0], 1.15, 1e-12);
  EXPECT_NEAR(mp.cog[1], 2.25, 1e-12);
  EXPECT_NEAR(mp.cog[2], 3.35, 1e-12);
  EXPECT_NEAR(mp.inertia[0][0] / (m * (b * b + c * c) / 12), 1, 1e-9);
  EXPECT_NEAR(mp.inertia[1][1] / (m * (a * a + c * c) / 12), 1, 1e-9);
  EXPECT_NEAR(mp.inertia[2][2] / (m * (a * a + b * b) / 12), 1, 1e-9);
  EXPECT_NEAR(mp.inertia[0][1] / mp.inertia[0][0], 0, 1e-9);
  EXPECT_NEAR(mp.inertia[1][2] / mp.inertia[0][0], 0, 1e-9);
}

// Triangular prism (the 2-D wedge extruded): apex down at the origin, deadrise beta, half-breadth
// w, length L along y. Section: area w^2 tan(beta), centroid 2/3 of the height above the keel;
// about the section's centroid I_xx per unit length and density = A (w^2/2 ... ) from the exact
// triangle formulas below.
TEST(MeshIntegrals, WedgeExact) {
  const double beta = 25 * M_PI / 180, w = 0.6, L = 2.0, hgt = w * std::tan(beta);
  const MeshProperties p = mesh_properties(wedge_mesh(beta, w, L));
  const double area = w * hgt;
  EXPECT_NEAR(p.volume / (area * L), 1, 1e-12);
  EXPECT_NEAR(p.centroid[0], 0, 1e-12);
  EXPECT_NEAR(p.centroid[1], 0, 1e-12);
  EXPECT_NEAR(p.centroid[2] / (2.0 / 3.0 * hgt), 1, 1e-12);
  // Second moments of the isosceles triangle (apex down) about its centroid: integral x^2 dA =
  // h (2w)^3 / 48, integral (z - zc)^2 dA = (2w) h^3 / 36; along the length, L^2/12 per volume.
  EXPECT_NEAR(p.second_moment[0][0] / (L * hgt * std::pow(2 * w, 3) / 48), 1, 1e-9);
  EXPECT_NEAR(p.second_moment[2][2] / (L * 2 * w * std::pow(hgt, 3) / 36), 1, 1e-9);
  EXPECT_NEAR(p.second_moment[1][1] / (area * L * L * L / 12), 1, 1e-9);
}

// Sphere: the polyhedron's integrals must agree with the same integrals taken another way
// (volume = sum of face area x plane distance / 3 from the centre, with the mesh moved off the
// origin), to round-off; the analytic sphere is matched to the tessellation's own accuracy.
TEST(MeshIntegrals, SphereExactForThePolyhedronAndCloseToTheSphere) {
  const double r = 0.5, cx = 3, cy = -2, cz = 5;
  const TriangleMesh m = sphere_mesh({cx, cy, cz}, r, 5);
  const MeshProperties p = mesh_properties(m);
  double v = 0;
  for (const auto& t : m.triangles) {
    const auto &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    v += (n[0] * (a[0] - cx) + n[1] * (a[1] - cy) + n[2] * (a[2] - cz)) / 6; // (1/3) area x distance
  }
  EXPECT_NEAR(p.volume / v, 1, 1e-12);
  EXPECT_NEAR(p.centroid[0], cx, 1e-9);
  EXPECT_NEAR(p.centroid[1], cy, 1e-9);
  EXPECT_NEAR(p.centroid[2], cz, 1e-9);
  // 20,480 faces: the inscribed polyhedron is about 1e-3 smaller than the sphere.
  EXPECT_NEAR(p.volume / (4.0 / 3.0 * M_PI * r * r * r), 1, 2e-3);
  const MassProperties mp = mass_properties(p, 1);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(mp.inertia[i][i] / (0.4 * mp.mass * r * r), 1, 3e-3);
  EXPECT_NEAR(mp.inertia[0][1] / mp.inertia[0][0], 0, 1e-9);
}

TEST(MeshChecks, AcceptsClosedSolids) {
  EXPECT_EQ(rejection(box_mesh({0, 0, 0}, {1, 2, 3})), "");
  EXPECT_EQ(rejection(sphere_mesh({0, 0, 0}, 1, 2)), "");
  EXPECT_EQ(rejection(wedge_mesh(0.4, 0.5, 1)), "");
}

TEST(MeshChecks, RejectsHolesFlipsInversionAndSelfIntersection) {
  TriangleMesh open = box_mesh({0, 0, 0}, {1, 1, 1});
  open.triangles.pop_back();
  EXPECT_EQ(rejection(open), "body.stl: the mesh is not closed: 3 of its 11 faces border a hole (an edge no other "
                             "face shares)");
  TriangleMesh flipped = sphere_mesh({0, 0, 0}, 1, 1);
  std::swap(flipped.triangles[7][1], flipped.triangles[7][2]);
  EXPECT_EQ(rejection(flipped), "body.stl: the normals are not consistent: 1 of its 80 faces are flipped against "
                                "their neighbours");
  TriangleMesh inverted = box_mesh({0, 0, 0}, {1, 1, 1});
  for (auto& t : inverted.triangles) std::swap(t[1], t[2]);
  EXPECT_NE(rejection(inverted).find("the normals point inwards (all 12 faces"), std::string::npos);
  // Two boxes overlapping: closed and oriented, but the surfaces cross.
  TriangleMesh two = box_mesh({0, 0, 0}, {1, 1, 1});
  const TriangleMesh other = box_mesh({0.5, 0.5, 0.5}, {1.5, 1.5, 1.5});
  const auto base = std::uint32_t(two.vertices.size());
  two.vertices.insert(two.vertices.end(), other.vertices.begin(), other.vertices.end());
  for (auto t : other.triangles) two.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  const std::string msg = rejection(two);
  EXPECT_NE(msg.find("body.stl: the mesh intersects itself:"), std::string::npos) << msg;
}

// A box whose faces fall between lattice sites: exactly the sites inside, and with 2 layers the
// shell 10^3 - 6^3; on the nodes lattice faces fall on sites, which belong to the solid.
TEST(MeshParticles, LatticeAlignedBoxIsExact) {
  const double dp = 0.1;
  const TriangleMesh b = box_mesh({0, 0, 0}, {1, 1, 1});
  std::size_t n = 0;
  const MeshFillReport solid = fill(b, lattice(dp), MeshFill::solid, 1, &n);
  EXPECT_EQ(n, 1000u);
  EXPECT_NEAR(solid.volume_error(), 0, 1e-12);
  fill(b, lattice(dp), MeshFill::surface, 2, &n);
  EXPECT_EQ(n, 1000u - 216u);
  fill(b, lattice(dp, 3, 0.0), MeshFill::solid, 1, &n);
  EXPECT_EQ(n, 11u * 11u * 11u);
  const TriangleMesh across = box_mesh({0, -0.5, 0}, {1, 0.5, 1});
  const MeshFillReport sec = fill(across, lattice(dp, 2), MeshFill::solid, 1, &n);
  EXPECT_EQ(n, 100u);
  EXPECT_NEAR(sec.mesh_volume, 1.0, 1e-12);
}

// The particle-volume error is under 2 % at 10 particles per smallest dimension. A site belongs to
// the solid when it lies inside, so a flat face between two rows of sites is represented exactly
// only when it falls on a cell face (as every box of a case does): a flat face anywhere else moves
// the count by up to half a row, dp / (2 x thickness) = 5 % here (docs/hulls.md). So the box and
// the wedge (its keel on a lattice corner, its deck 10 dp above) are placed as a case places them,
// and the sphere, which has no flat face, anywhere: its mean error over random centres.
TEST(MeshParticles, VolumeErrorUnderTwoPercentAtTenParticlesAcross) {
  const double dp = 0.01;
  const MeshFillReport b = fill(box_mesh({0.02, 0.01, 0.03}, {0.12, 0.16, 0.28}), lattice(dp), MeshFill::solid, 1);
  EXPECT_LT(std::fabs(b.volume_error()), 1e-12) << b.inside_sites;
  const double beta = 25 * M_PI / 180;
  TriangleMesh w = wedge_mesh(beta, 0.1 / std::tan(beta), 0.1); // 10 dp high and long
  apply_transform(w, {MeshTransform::Kind::translate, {0.3, 0.2, 0.1}});
  const MeshFillReport we = fill(w, lattice(dp), MeshFill::solid, 1);
  EXPECT_LT(std::fabs(we.volume_error()), 0.02) << we.inside_sites;
  double mean = 0, worst = 0;
  const int n = 20;
  for (int k = 0; k < n; ++k) {
    // Centres spread over one cell by a low-discrepancy sequence (reproducible).
    const double c[3] = {dp * std::fmod(0.5 + 0.618034 * k, 1.0), dp * std::fmod(0.5 + 0.754878 * k, 1.0),
                         dp * std::fmod(0.5 + 0.569840 * k, 1.0)};
    const MeshFillReport s = fill(sphere_mesh({c[0], c[1], c[2]}, 0.05, 5), lattice(dp), MeshFill::solid, 1);
    mean += std::fabs(s.volume_error()) / n;
    worst = std::max(worst, std::fabs(s.volume_error()));
  }
  EXPECT_LT(mean, 0.02);
  EXPECT_LT(worst, 0.07); // a sphere of 10 sites across centred on a site or a corner: -6.2 %, +5.5 %
}

// Surface layers: every site within layers x dp of the surface and inside; normals point out.
TEST(MeshParticles, SurfaceLayersAndNormals) {
  const TriangleMesh s = sphere_mesh({0, 0, 0}, 0.3, 4);
  const ParticleLattice L = lattice(0.02);
  const MeshSolid solid(s, L, 3 * L.dp);
  MeshFillReport r;
  const auto sites = mesh_sites(solid, s, MeshFill::surface, 3, r);
  ASSERT_GT(sites.size(), 1000u);
  for (const auto& p : sites) {
    const double rad = std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
    EXPECT_LT(rad, 0.3);
    EXPECT_GT(rad, 0.3 - 3 * L.dp - 1e-3); // the polyhedron lies within 1e-3 of the sphere
    const double dot = (p.normal[0] * p.x + p.normal[1] * p.y + p.normal[2] * p.z) / rad;
    EXPECT_GT(dot, 0.95);
    EXPECT_NEAR(p.depth, 0.3 - rad, 1.5e-3);
  }
}

TEST(MeshTransforms, RotateScaleTranslate) {
  TriangleMesh b = box_mesh({0, 0, 0}, {1, 2, 3});
  MeshTransform rot{MeshTransform::Kind::rotate};
  rot.axis[0] = 0; rot.axis[1] = 0; rot.axis[2] = 1;
  rot.angle = M_PI / 2;
  rot.point[0] = 1; // about the vertical through (1, 0)
  apply_transforms(b, {rot, {MeshTransform::Kind::translate, {0, 0, 10}}});
  MeshProperties p = mesh_properties(b);
  EXPECT_NEAR(p.lo[0], -1, 1e-12); EXPECT_NEAR(p.hi[0], 1, 1e-12);
  EXPECT_NEAR(p.lo[1], -1, 1e-12); EXPECT_NEAR(p.hi[1], 0, 1e-12);
  EXPECT_NEAR(p.lo[2], 10, 1e-12);
  // A mirroring scale keeps the normals outward.
  apply_transform(b, {MeshTransform::Kind::scale, {-2, 1, 1}});
  p = mesh_properties(b);
  EXPECT_NEAR(p.volume, 12, 1e-9);
  EXPECT_EQ(rejection(b), "");
}

TEST(BodyMass, OverridesForBallastedModels) {
  const MeshProperties p = mesh_properties(box_mesh({0, -0.5, 0}, {2, 0.5, 0.5}));
  BodyMassInput in;
  in.mass = 100;
  const MassProperties uniform = body_mass_properties(p, in, "hull.stl");
  EXPECT_NEAR(uniform.inertia[1][1], 100 * (4 + 0.25) / 12, 1e-9);
  in.cog = std::array<double, 3>{0.8, 0, 0.1};
  const MassProperties moved = body_mass_properties(p, in, "hull.stl");
  EXPECT_NEAR(moved.cog[0], 0.8, 1e-12);
  // Parallel axes: d = (-0.2, 0, -0.15); I_yy grows by m (dx^2 + dz^2).
  EXPECT_NEAR(moved.inertia[1][1] - uniform.inertia[1][1], 100 * (0.04 + 0.0225), 1e-9);
  EXPECT_NEAR(moved.inertia[0][2], -100 * (-0.2 * -0.15), 1e-9);
  in.gyration = std::array<double, 3>{0.2, 0.5, 0.55};
  const MassProperties given = body_mass_properties(p, in, "hull.stl");
  EXPECT_NEAR(given.inertia[1][1], 100 * 0.25, 1e-12);
  EXPECT_EQ(given.inertia[0][2], 0);
  BodyMassInput none;
  EXPECT_THROW(body_mass_properties(p, none, "hull.stl"), InputError);
}

// A mesh obstacle in a case file: transforms applied, its particles on the case lattice, no fluid
// inside it or closer than dp/2, and its report in the built case.
TEST(MeshObstacle, CaseFileKeepsFluidOut) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / fmt::format("froude-mesh-obstacle-{}", ::getpid());
  fs::create_directories(dir);
  write_stl(sphere_mesh({0, 0, 0}, 1.0, 4), (dir / "ball.stl").string(), "ball");
  const std::string text = R"(name: ball
dimensions: 3
dp: 0.04
end_time: 0.1
geometry:
  - fluid: {min: [0, 0, 0], max: [1, 1, 0.8]}
  - obstacle:
      mesh: ball.stl
      transform: [{scale: 0.2}, {translate: [0.5, 0.5, 0.4]}]
)";
  std::ofstream((dir / "case.yaml").string()) << text;
  const CaseConfig c = read_case((dir / "case.yaml").string(), {});
  const BuiltCase b = build_case(c);
  ASSERT_EQ(b.mesh_reports.size(), 1u);
  const auto& rep = b.mesh_reports[0];
  EXPECT_EQ(rep.layers, int(std::ceil(2 * b.physics.h / c.dp - 1e-9)));
  EXPECT_EQ(rep.report.particles, b.particles.boundary_count());
  EXPECT_LT(std::fabs(rep.report.volume_error()), 0.07); // 10 sites across, centred half on sites
  const ParticleStore& s = b.particles;
  std::size_t fluid = 0;
  for (std::size_t i = s.fluid_begin(); i < s.size(); ++i) {
    const double r = std::sqrt(std::pow(s.x[i] - 0.5, 2) + std::pow(s.y[i] - 0.5, 2) + std::pow(s.z[i] - 0.4, 2));
    EXPECT_GE(r, 0.2 + 0.5 * c.dp - 2e-3) << "fluid particle inside or within dp/2 of the ball";
    ++fluid;
  }
  EXPECT_GT(fluid, 10000u);
  for (std::size_t i = 0; i < s.boundary_count(); ++i) {
    const double r = std::sqrt(std::pow(s.x[i] - 0.5, 2) + std::pow(s.y[i] - 0.5, 2) + std::pow(s.z[i] - 0.4, 2));
    EXPECT_LT(r, 0.2);
  }
  fs::remove_all(dir);
}

// The repository's hull case: the Fridsma STL placed by the case file, its particle set within the
// volume error the case's comment states, and no fluid inside the hull's bounding outline.
TEST(MeshObstacle, RepositoryHullCase) {
  const CaseConfig c = froude::test::load_case("cases/hull-obstacle-3d.yaml", {"dp=0.05"});
  const BuiltCase b = build_case(c);
  ASSERT_EQ(b.mesh_reports.size(), 1u);
  EXPECT_GT(b.mesh_reports[0].report.particles, 100u);
  const BuiltCase fine = build_case(froude::test::load_case("cases/hull-obstacle-3d.yaml"));
  EXPECT_NEAR(fine.mesh_reports[0].report.volume_error(), 0.0413, 0.0005);
  // The hull occupies x in [1.507, 2.65] bow first (stem at 1.507, transom at 2.65), |y - 0.5125| <
  // 0.1143 above its keel at z = 0.4297: no fluid in the prismatic part's V (checked from the
  // transom to the mid-body, away from the bow).
  const ParticleStore& s = fine.particles;
  const double tb = std::tan(20 * M_PI / 180);
  for (std::size_t i = s.fluid_begin(); i < s.size(); ++i) {
    if (s.x[i] < 1.85 || s.x[i] > 2.65) continue;
    const double dy = std::fabs(s.y[i] - 0.5125), dz = s.z[i] - 0.4297;
    EXPECT_FALSE(dy < 0.1143 && dz > dy * tb && dz < 0.1845) << s.x[i] << " " << s.y[i] << " " << s.z[i];
  }
}

// A broken mesh in a case file is refused when the case is read, naming the file, the key and the
// check; so is a transform with a bad value.
TEST(MeshObstacle, BrokenMeshInACaseNamesKeyAndCheck) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / fmt::format("froude-mesh-broken-{}", ::getpid());
  fs::create_directories(dir);
  TriangleMesh open = box_mesh({0.2, 0.2, 0.2}, {0.4, 0.4, 0.4});
  open.triangles.pop_back();
  write_stl(open, (dir / "open.stl").string(), "open");
  const auto message = [&](const std::string& item) {
    std::ofstream((dir / "case.yaml").string()) << "name: b\ndimensions: 3\ndp: 0.05\ngeometry:\n"
                                                   "  - fluid: {min: [0, 0, 0], max: [1, 1, 1]}\n"
                                                << item;
    try {
      read_case((dir / "case.yaml").string(), {});
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  std::string m = message("  - obstacle: {mesh: open.stl}\n");
  EXPECT_NE(m.find("key 'geometry.1.obstacle.mesh'"), std::string::npos) << m;
  EXPECT_NE(m.find("the mesh is not closed: 3 of its 11 faces"), std::string::npos) << m;
  write_stl(box_mesh({0.2, 0.2, 0.2}, {0.4, 0.4, 0.4}), (dir / "box.stl").string(), "box");
  m = message("  - obstacle: {mesh: box.stl, transform: [{rotate: {axis: w, angle_deg: 3}}]}\n");
  EXPECT_NE(m.find("key 'geometry.1.obstacle.transform.0.rotate.axis'"), std::string::npos) << m;
  m = message("  - wall: {mesh: box.stl}\n");
  EXPECT_NE(m.find("meshes make obstacles and voids only"), std::string::npos) << m;
  m = message("  - obstacle: {mesh: box.stl, fill: hollow}\n");
  EXPECT_NE(m.find("key 'geometry.1.obstacle.fill'"), std::string::npos) << m;
  EXPECT_EQ(message("  - obstacle: {mesh: box.stl, fill: solid}\n"), "");
  fs::remove_all(dir);
}

// Any point's inside test (MeshSolid::contains, for fluid carried over from another run): agrees
// with the lattice columns' test at every site near a sphere, and with the exact sphere for random
// points off the polyhedron's skin (its faces lie within 1e-3 m of the sphere of radius 0.3 m).
TEST(MeshSolid, ContainsAnyPoint) {
  const TriangleMesh s = sphere_mesh({0.01, -0.02, 0.03}, 0.3, 4);
  const ParticleLattice L = lattice(0.02);
  const MeshSolid solid(s, L, 3 * L.dp);
  std::size_t sites = 0, in = 0;
  for (long k = solid.index_lo()[2]; k <= solid.index_hi()[2]; ++k)
    for (long j = solid.index_lo()[1]; j <= solid.index_hi()[1]; ++j)
      for (long i = solid.index_lo()[0]; i <= solid.index_hi()[0]; ++i) {
        const double p[3] = {L.coord(0, i), L.coord(1, j), L.coord(2, k)};
        ASSERT_EQ(solid.contains(p), solid.inside(i, j, p[2])) << p[0] << " " << p[1] << " " << p[2];
        ++sites;
        in += solid.inside(i, j, p[2]) ? 1 : 0;
      }
  EXPECT_GT(sites, 30000u);
  EXPECT_GT(in, 10000u);
  std::uint64_t seed = 12345;
  auto uniform = [&](double lo, double hi) {
    seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * double(seed >> 11) / double(1ULL << 53);
  };
  int checked = 0;
  for (int n = 0; n < 20000; ++n) {
    const double p[3] = {uniform(-0.5, 0.5), uniform(-0.5, 0.5), uniform(-0.5, 0.5)};
    const double r = std::sqrt(std::pow(p[0] - 0.01, 2) + std::pow(p[1] + 0.02, 2) + std::pow(p[2] - 0.03, 2));
    if (std::fabs(r - 0.3) < 2e-3) continue;
    ASSERT_EQ(solid.contains(p), r < 0.3) << p[0] << " " << p[1] << " " << p[2];
    ++checked;
  }
  EXPECT_GT(checked, 19000);
}
