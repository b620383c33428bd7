// Body particles in layers along the surface (geometry/conforming_layers.hpp, case key
// `layout: conforming`): every particle at its layer's depth below the exact surface wherever the
// lattice cuts the body, as many per layer as the layer's area holds at one per dp^2, spread
// evenly (no pair much closer than the lattice's), mirror planes respected; and in a case, the
// fluid kept dp/2 off a conforming box. References: the exact offset surfaces of a sphere and of
// a triangular prism (areas and perimeters in closed form).
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "froude/geometry/conforming_layers.hpp"
#include "froude/io/input_error.hpp"
#include "froude/setup/case_builder.hpp"
#include "froude/setup/case_reader.hpp"
#include "froude/towtank/planing_hulls.hpp"
#include "mesh_shapes.hpp"

using namespace froude;
using froude::test::sphere_mesh;
using froude::test::wedge_mesh;

namespace {

constexpr double kPi = 3.14159265358979323846;

ParticleLattice lattice(double dp, int dim, double offset) {
  ParticleLattice L;
  L.dp = dp;
  L.dim = dim;
  for (double& o : L.origin) o = offset * dp;
  return L;
}

struct Layers {
  std::vector<MeshSite> sites;
  ConformingStats stats;
};

Layers make(const TriangleMesh& m, const ParticleLattice& L, int layers, const std::vector<MirrorPlane>& mirrors = {}) {
  MeshFillReport r;
  Layers out;
  out.sites = conforming_sites(m, L, MeshFill::surface, layers, 0.5, mirrors, r, out.stats);
  return out;
}

// Layer index of a site from its depth (layers at 0.5, 1.5, ... dp).
int layer_of(const MeshSite& s, double dp) { return int(std::floor(s.depth / dp)); }

double nearest_in_layer(const std::vector<MeshSite>& v, std::size_t i, double dp) {
  double best = 1e9;
  for (std::size_t j = 0; j < v.size(); ++j)
    if (j != i && layer_of(v[j], dp) == layer_of(v[i], dp))
      best = std::min(best, std::hypot(v[i].x - v[j].x, v[i].y - v[j].y, v[i].z - v[j].z));
  return best;
}

} // namespace

// A sphere of radius 0.3 m at dp 0.02 m, the lattice shifted by 0, dp/3 and 2 dp/3: each layer at
// its depth within 0.01 dp (the polyhedron's own distance; it lies within 4e-4 m of the sphere), the normal radial, as many particles as 4 pi (r - d)^2 / dp^2 within 3 %,
// nearest neighbours 0.9-1.1 dp apart on average and never under 0.6 dp; the counts of the three
// cuts within 1 % of each other.
TEST(ConformingLayers, SphereLayersAtTheirDepthsEvenlySpreadWhereverTheLatticeCuts) {
  const double r0 = 0.16, dp = 0.02;
  const TriangleMesh s = sphere_mesh({0, 0, 0}, r0, 3);
  std::vector<std::size_t> totals;
  for (double offset : {0.0, 0.2, 0.5}) {
    const Layers l = make(s, lattice(dp, 3, offset), 3);
    std::map<int, std::size_t> per_layer;
    for (const MeshSite& p : l.sites) {
      const int k = layer_of(p, dp);
      ASSERT_GE(k, 0);
      ASSERT_LT(k, 3);
      EXPECT_NEAR(p.depth, (k + 0.5) * dp, 0.01 * dp);
      const double rad = std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
      EXPECT_GT((p.normal[0] * p.x + p.normal[1] * p.y + p.normal[2] * p.z) / rad, 0.99);
      ++per_layer[k];
    }
    for (int k = 0; k < 3; ++k) {
      const double rk = r0 - (k + 0.5) * dp, expected = 4 * kPi * rk * rk / (dp * dp);
      std::printf("layer %d: %zu particles, %.4f of 4 pi r^2 / dp^2\n", k, per_layer[k], double(per_layer[k]) / expected);
      EXPECT_NEAR(double(per_layer[k]) / expected, 1.0, 0.03) << "layer " << k << " offset " << offset;
    }
    EXPECT_GT(l.stats.mean_spacing, 0.9);
    EXPECT_LT(l.stats.mean_spacing, 1.1);
    EXPECT_GT(l.stats.min_spacing, 0.6);
    EXPECT_LT(l.stats.max_depth_error, 0.01);
    std::printf("offset %.3f dp: %zu particles, spacing mean %.3f min %.3f dp, depth error %.1e dp\n", offset,
                l.sites.size(), l.stats.mean_spacing, l.stats.min_spacing, l.stats.max_depth_error);
    totals.push_back(l.sites.size());
  }
  for (std::size_t n : totals) EXPECT_NEAR(double(n) / double(totals[0]), 1.0, 0.01);
}

// A sphere cut by a mirror plane y = 0 (the domain at y >= 0): no particle beyond it; those
// within dp/4 of it on it; no particle nearer than 0.6 dp to another's image (the fluid sees the
// images); centred on the plane, half the full sphere's count within 3 %.
TEST(ConformingLayers, MirrorPlaneKeepsTheHalfAndItsImagesApart) {
  const double r0 = 0.12, dp = 0.02;
  const ParticleLattice L = lattice(dp, 3, 0.0);
  // Centred on the plane, the body's lattice has no site on it; dp/2 off it, a row of sites.
  for (double centre : {0.0, 0.5 * dp}) {
    const TriangleMesh s = sphere_mesh({0, centre, 0}, r0, 3);
    const Layers full = make(s, L, 2);
    const Layers half = make(s, L, 2, {MirrorPlane{1, 0.0, 1}});
    std::size_t on_plane = 0;
    for (const MeshSite& p : half.sites) {
      EXPECT_GE(p.y, 0.0);
      if (p.y < 0.25 * dp) {
        EXPECT_EQ(p.y, 0.0);
        ++on_plane;
      }
    }
    if (centre > 0) {
      EXPECT_GT(on_plane, 20u);
    }
    double closest_image = 1e9;
    for (const MeshSite& a : half.sites)
      for (const MeshSite& b : half.sites)
        if (layer_of(a, dp) == layer_of(b, dp) && b.y > 0)
          closest_image = std::min(closest_image, std::hypot(a.x - b.x, a.y + b.y, a.z - b.z));
    EXPECT_GT(closest_image, 0.6 * dp);
    if (centre == 0) {
      EXPECT_NEAR(double(half.sites.size()) / (0.5 * double(full.sites.size())), 1.0, 0.03);
    }
  }
}

// 2-D: the section y = 0 of a prism whose section is a triangle (a wedge of 30 deg deadrise). The
// layer at depth d is the triangle's inner offset, of perimeter P - 2 d sum cot(A_i / 2); each layer
// holds that over dp within 3 particles (the corners), every particle on y = 0 at its depth (90 %
// within 0.01 dp, all within 0.1 dp: near a corner's bisector the other face may be nearer).
TEST(ConformingLayers, TwoDimensionalWedgeSectionLayersFollowTheInnerOffsets) {
  const double dp = 0.01, beta = 30 * kPi / 180, w = 0.2;
  const TriangleMesh m = wedge_mesh(beta, w, 1.0);
  const double side = w / std::cos(beta), top = 2 * w, P = 2 * side + top;
  // Angles: beta at the two deck corners' bottoms... the keel's angle 180 - 2 beta, the deck corners beta each.
  const double cot_sum = 1 / std::tan((kPi - 2 * beta) / 2) + 2 / std::tan(beta / 2);
  for (double offset : {0.0, 0.5}) {
    const Layers l = make(m, lattice(dp, 2, offset), 3);
    std::map<int, std::size_t> per_layer;
    std::size_t exact = 0;
    for (const MeshSite& p : l.sites) {
      EXPECT_EQ(p.y, 0.0);
      const int k = layer_of(p, dp);
      // At a corner's bisector a particle may sit nearer the other face: there, within 0.1 dp.
      EXPECT_NEAR(p.depth, (k + 0.5) * dp, 0.1 * dp);
      exact += std::fabs(p.depth - (k + 0.5) * dp) < 0.01 * dp;
      ++per_layer[k];
    }
    EXPECT_GT(double(exact), 0.9 * double(l.sites.size()));
    for (int k = 0; k < 3; ++k) {
      const double d = (k + 0.5) * dp, expected = (P - 2 * d * cot_sum) / dp;
      EXPECT_NEAR(double(per_layer[k]), expected, 3.0) << "layer " << k << " offset " << offset;
    }
    for (std::size_t i = 0; i < l.sites.size(); ++i) EXPECT_GT(nearest_in_layer(l.sites, i, dp), 0.6 * dp);
  }
}

// A case with a conforming body box (2-D, mDBC), its faces between lattice sites: its outer
// particles dp/2 inside every face, none of the fluid nearer than dp/2 to the box, and a bad
// layout named with its key.
TEST(ConformingLayers, CaseKeepsTheFluidHalfADpOffAConformingBox) {
  const double dp = 0.02, x0 = 0.4 + dp / 3, z0 = 0.3 + dp / 3, x1 = x0 + 0.2, z1 = z0 + 0.16;
  const auto text = [&](const std::string& layout) {
    return fmt::format("name: b\ndimensions: 2\ndp: {}\nend_time: 0.1\nphysics: {{boundary: mdbc}}\n"
                       "geometry:\n  - fluid: {{min: [0, 0], max: [1.0, 0.4]}}\n"
                       "  - wall: {{min: [0, 0], max: [1.0, 0.6], faces: [left, right, bottom], layers: 3}}\n"
                       "bodies:\n  - name: box\n    box: {{min: [{}, {}], max: [{}, {}]}}\n    density: 500\n"
                       "    layout: {}\n",
                       dp, x0, z0, x1, z1, layout);
  };
  const BuiltCase b = build_case(parse_case(text("conforming"), "b.yaml"));
  const auto box_distance = [&](double x, double z) { // outside: > 0
    const double dx = std::max({x0 - x, 0.0, x - x1}), dz = std::max({z0 - z, 0.0, z - z1});
    if (dx > 0 || dz > 0) return std::hypot(dx, dz);
    return -std::min({x - x0, x1 - x, z - z0, z1 - z});
  };
  std::size_t outer = 0;
  for (std::size_t i = 0; i < b.particles.boundary_count(); ++i) {
    if (b.particles.body.empty() || b.particles.body[i] == 0) continue;
    const double d = box_distance(b.particles.x[i], b.particles.z[i]);
    EXPECT_LT(d, -0.49 * dp);
    if (d > -0.51 * dp) ++outer;
  }
  EXPECT_GE(outer, std::size_t(2 * (0.2 + 0.16) / dp) - 4);
  for (std::size_t i = b.particles.fluid_begin(); i < b.particles.size(); ++i)
    EXPECT_GE(box_distance(b.particles.x[i], b.particles.z[i]), 0.5 * dp - 1e-9);
  try {
    parse_case(text("grid"), "b.yaml");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("layout"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("conforming"), std::string::npos) << e.what();
  }
}

// The particles stand the same way relative to the body wherever it is placed and however it is
// turned (the lattice that proposes them is laid in the body's frame): the 2-D wedge and a 3-D
// wedge turned by 7 deg about y and moved by fractions of dp give the same particles, mapped back
// by the same motion, within 1e-9 m. The case's lattice does not (the sites shift with the cut).
TEST(ConformingLayers, SameParticlesRelativeToTheBodyWhereverItIsPlaced) {
  const double dp = 0.02, angle = 7 * kPi / 180, c = std::cos(angle), s = std::sin(angle);
  const double move[3] = {0.37 * dp, 0.0, 0.61 * dp};
  for (int dim : {2, 3}) {
    const TriangleMesh base = wedge_mesh(25 * kPi / 180, 0.3, dim == 2 ? 1.0 : 0.3);
    TriangleMesh placed = base;
    for (auto& v : placed.vertices) {
      const double x = c * v[0] + s * v[2], z = -s * v[0] + c * v[2];
      v = {x + move[0], v[1] + (dim == 3 ? 0.23 * dp : 0.0), z + move[2]};
    }
    const ParticleLattice L = lattice(dp, dim, 0.0);
    const Layers a = make(base, L, 3), b = make(placed, L, 3);
    EXPECT_TRUE(a.stats.body_frame);
    ASSERT_EQ(a.sites.size(), b.sites.size()) << dim << "-D";
    double worst = 0; // over a's particles moved, the distance to the nearest of b's
    for (const MeshSite& p : a.sites) {
      const double x = c * p.x + s * p.z + move[0], z = -s * p.x + c * p.z + move[2];
      const double y = p.y + (dim == 3 ? 0.23 * dp : 0.0);
      double nearest = 1e9;
      for (const MeshSite& q : b.sites) nearest = std::min(nearest, std::hypot(x - q.x, y - q.y, z - q.z));
      worst = std::max(worst, nearest);
    }
    EXPECT_LT(worst, 1e-9) << dim << "-D";
  }
}

// A body that is its own mirror image (symmetric_about: y) gets its half's layers and their
// reflection: the whole body in a whole domain holds exactly the particles of its half in a half
// domain cut at that plane (symmetry: [ymin]), and their mirror images. (Without the key the two
// were relaxed differently, and a towed hull's resistance differed by 4.5 % between the half
// tank and the whole at dp 0.04 m.) A body that is not symmetric about the plane through its cog,
// or a lattice layout, is refused naming the key.
TEST(ConformingLayers, SymmetricBodyHalfAndWholeHoldTheSameParticles) {
  const double dp = 0.05, yc = 0.3;
  const auto text = [&](double y_lo, const std::string& extra, double cog_y, const std::string& layout) {
    return fmt::format("name: s\ndimensions: 3\ndp: {}\nend_time: 0.1\nphysics: {{boundary: mdbc}}\n"
                       "domain: {{min: [0, {}, 0], max: [1.2, 0.6, 0.6]}}\n{}"
                       "geometry:\n  - fluid: {{min: [0, {}, 0], max: [1.2, 0.6, 0.3]}}\n"
                       "bodies:\n  - name: b\n    box: {{min: [{}, {}, {}], max: [{}, {}, {}]}}\n    density: 500\n"
                       "    cog: [0.5, {}, 0.3]\n    dofs: {{translate: [x, z], rotate: [y]}}\n    layout: {}\n    symmetric_about: y\n",
                       dp, y_lo, extra, y_lo, 0.35 + dp / 3, yc - 0.11, 0.23 + dp / 7, 0.65 + dp / 3, yc + 0.11,
                       0.37 + dp / 7, cog_y, layout);
  };
  using P = std::array<double, 3>;
  const auto body_particles = [](const BuiltCase& b, double y_min) {
    std::vector<P> out;
    for (std::size_t i = 0; i < b.particles.boundary_count(); ++i)
      if (!b.particles.body.empty() && b.particles.body[i] == 1 && b.particles.y[i] >= y_min)
        out.push_back({b.particles.x[i], b.particles.y[i], b.particles.z[i]});
    std::sort(out.begin(), out.end());
    return out;
  };
  const BuiltCase whole = build_case(parse_case(text(0, "", yc, "conforming"), "w.yaml"));
  const BuiltCase half = build_case(parse_case(text(yc, "symmetry: [ymin]\n", yc, "conforming"), "h.yaml"));
  const std::vector<P> w = body_particles(whole, yc - 1e-9), hf = body_particles(half, -1);
  ASSERT_GT(hf.size(), 30u);
  ASSERT_EQ(w.size(), hf.size());
  for (std::size_t i = 0; i < w.size(); ++i)
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(w[i][std::size_t(a)], hf[i][std::size_t(a)], 1e-12) << i;
  // The other side is the mirror image of this one.
  std::vector<P> mirrored;
  for (const P& p : body_particles(whole, -1))
    if (p[1] <= yc + 1e-9) mirrored.push_back({p[0], 2 * yc - p[1], p[2]});
  std::sort(mirrored.begin(), mirrored.end());
  ASSERT_EQ(mirrored.size(), w.size());
  for (std::size_t i = 0; i < w.size(); ++i) EXPECT_NEAR(mirrored[i][1], w[i][1], 1e-12) << i;
  for (const auto& bad : {text(0, "", yc + 0.02, "conforming"), text(0, "", yc, "lattice")}) {
    try {
      parse_case(bad, "w.yaml");
      FAIL() << "expected an InputError";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("symmetric_about"), std::string::npos) << e.what();
    }
  }
}

// Where the layer lacks particles, new ones go half a dp beyond the loneliest. Two lonely
// particles a dp apart with their neighbours on the far sides once put theirs on the same point
// at the middle, which the relaxation cannot part: the Fridsma hull (tows/fridsma.yaml) at dp
// 0.023 m, made for one side of its centre plane as the tow makes it, held three such pairs (its
// nearest neighbours "never under 0.00 dp"). No pair of a layer is now closer than half a dp.
TEST(ConformingLayers, AddedParticlesNeverShareAPlace) {
  const TriangleMesh hull = prismatic_hull(fridsma_spec({}));
  for (const double dp : {0.019, 0.023, 0.028}) {
    const Layers l = make(hull, lattice(dp, 3, 0), 4, {MirrorPlane{1, 0.0, 1}});
    ASSERT_GT(l.sites.size(), 500u) << dp;
    EXPECT_GT(l.stats.min_spacing, 0.5) << dp;
    double nearest = 1e9;
    for (std::size_t i = 0; i < l.sites.size(); ++i) nearest = std::min(nearest, nearest_in_layer(l.sites, i, dp));
    EXPECT_GT(nearest, 0.5 * dp) << dp;
  }
}
