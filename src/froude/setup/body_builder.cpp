#include "froude/setup/body_builder.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "froude/geometry/body_mass.hpp"
#include "froude/geometry/box_mesh.hpp"
#include "froude/geometry/mesh_clip.hpp"
#include "froude/geometry/surface_samples.hpp"
#include "froude/io/input_error.hpp"

namespace froude {
namespace {

// Geometric mass properties per unit density: size (volume, or area in 2-D), centroid and the
// second moment tensor about the centroid (in 2-D only S_xx, S_zz of the section matter).
struct Shape {
  double size = 0;
  double centroid[3] = {0, 0, 0};
  double second[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
};

Shape box_shape(const Box& b, int dim) {
  Shape s;
  double e[3];
  for (int a = 0; a < 3; ++a) {
    e[a] = dim == 2 && a == 1 ? 1.0 : b.max[a] - b.min[a];
    s.centroid[a] = dim == 2 && a == 1 ? 0.0 : 0.5 * (b.min[a] + b.max[a]);
  }
  s.size = dim == 2 ? e[0] * e[2] : e[0] * e[1] * e[2];
  for (int a = 0; a < 3; ++a) s.second[a][a] = s.size * e[a] * e[a] / 12;
  if (dim == 2) s.second[1][1] = 0;
  return s;
}

Shape mesh_shape(const TriangleMesh& m, int dim) {
  Shape s;
  if (dim == 3) {
    const MeshProperties p = mesh_properties(m);
    s.size = p.volume;
    for (int i = 0; i < 3; ++i) {
      s.centroid[i] = p.centroid[i];
      for (int k = 0; k < 3; ++k) s.second[i][k] = p.second_moment[i][k];
    }
    return s;
  }
  Plane y0;
  y0.n[0] = 0; y0.n[1] = 1; y0.n[2] = 0;
  const double u[3] = {0, 0, 1}; // v = n x u = x
  const PlaneSection sec = clip_below(m, y0, u).section;
  s.size = std::fabs(sec.area);
  s.centroid[0] = sec.centroid[0];
  s.centroid[2] = sec.centroid[2];
  s.second[0][0] = std::fabs(sec.i_vv); // integral (x - xc)^2 dA
  s.second[2][2] = std::fabs(sec.i_uu); // integral (z - zc)^2 dA
  s.second[0][2] = s.second[2][0] = sec.i_uv * (sec.area < 0 ? -1 : 1);
  return s;
}

bodies::RigidBodySpec rigid_body(const CaseConfig& c, const BodyCase& bc) {
  const GeometryItem& g = c.geometry[bc.geometry];
  const Shape sh = g.mesh ? mesh_shape(*g.mesh, c.dim) : box_shape(g.box, c.dim);
  const std::string label = fmt::format("{}: body '{}'", c.file, bc.name);
  if (!(sh.size > 0)) throw InputError(label + ": its geometry has no volume (2-D: no section at y = 0)");
  bodies::RigidBodySpec r;
  r.name = bc.name;
  r.mass = bc.mass ? *bc.mass : *bc.density * sh.size;
  const double rho = r.mass / sh.size;
  // Uniform body: I = rho (trace(S) 1 - S); a given CoG moves it there (parallel axes), given
  // radii of gyration replace it (the MeshProperties route of body_mass_properties).
  MeshProperties p;
  p.volume = sh.size;
  for (int i = 0; i < 3; ++i) {
    p.centroid[i] = sh.centroid[i];
    for (int k = 0; k < 3; ++k) p.second_moment[i][k] = sh.second[i][k];
  }
  BodyMassInput in;
  in.density = rho;
  in.cog = bc.cog;
  in.gyration = bc.gyration;
  const MassProperties mp = body_mass_properties(p, in, label);
  for (int i = 0; i < 3; ++i) {
    r.cog[i] = mp.cog[i];
    r.velocity[i] = bc.velocity[i];
    r.omega[i] = bc.omega[i];
    for (int k = 0; k < 3; ++k) r.inertia[i][k] = mp.inertia[i][k];
  }
  if (c.dim == 2) r.cog[1] = 0;
  return r;
}

// The body's surface samples (geometry/surface_samples.hpp), relative to its CoG; a box body's
// from its mesh with outward normals.
std::vector<SurfaceSample> surface_samples(const GeometryItem& g, const double* cog, double spacing) {
  const Box& b = g.box;
  const std::vector<MeshSample> ms =
      mesh_samples(g.mesh ? *g.mesh : box_mesh({b.min[0], b.min[1], b.min[2]}, {b.max[0], b.max[1], b.max[2]}), spacing);
  std::vector<SurfaceSample> out(ms.size());
  for (std::size_t i = 0; i < ms.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      out[i].l[k] = ms[i].p[std::size_t(k)] - cog[k];
      out[i].n[k] = ms[i].n[std::size_t(k)];
    }
    out[i].area = ms[i].area;
  }
  return out;
}

} // namespace

BodySystemSpec build_bodies(const CaseConfig& c) {
  BodySystemSpec s;
  s.hold = c.body_hold;
  s.ramp = c.body_ramp;
  s.output_interval = c.body_output_interval;
  s.springs = c.springs;
  std::vector<bool> joined(c.bodies.size(), false);
  for (const JointCase& jc : c.joints) {
    bodies::JointSpec j;
    j.name = jc.name;
    j.type = bodies::JointType(jc.type);
    j.child = jc.body;
    j.parent = jc.parent;
    for (int a = 0; a < 3; ++a) { j.point[a] = jc.point[a]; j.axis[a] = jc.axis[a]; j.axis2[a] = jc.axis2[a]; }
    s.joints.push_back(j);
    s.joint_reported.push_back(true);
    joined[std::size_t(jc.body)] = true;
  }
  for (std::size_t b = 0; b < c.bodies.size(); ++b) {
    const BodyCase& bc = c.bodies[b];
    FloatingBodySpec f;
    f.body = rigid_body(c, bc);
    if (c.dim == 3) f.surface = surface_samples(c.geometry[bc.geometry], f.body.cog, 0.5 * c.dp);
    f.imposed = bc.imposed;
    for (int a = 0; a < 3; ++a) f.imposed_velocity[a] = bc.imposed_velocity[a];
    f.motion_t = bc.motion_t;
    f.motion_v = bc.motion_v;
    s.bodies.push_back(f);
    if (joined[b] || bc.imposed) continue;
    bodies::JointSpec j; // the body's own degrees of freedom, to the world
    j.type = bc.dofs_given ? bodies::JointType::dofs : bodies::JointType::free;
    j.child = int(b);
    for (int a = 0; a < 3; ++a) { j.translate[a] = bc.translate[a]; j.rotate[a] = bc.rotate[a]; }
    s.joints.push_back(j);
    s.joint_reported.push_back(false);
  }
  return s;
}

} // namespace froude
