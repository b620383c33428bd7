#include "froude/setup/symmetry_check.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "froude/io/input_error.hpp"

namespace froude {
namespace {

constexpr const char* kAxis[3] = {"x", "y", "z"};

std::string face_name(int a, bool lo) { return fmt::format("{}{}", kAxis[a], lo ? "min" : "max"); }

// The mirror plane of axis a that cuts box [lo, hi] strictly inside (0: none, 1: the lo face,
// 2: the hi face); `touch` is set to the plane when a face of the box lies on it instead.
int cutting_plane(const Domain& d, int a, double lo, double hi, double tol, std::optional<double>& touch) {
  for (int side = 0; side < 2; ++side) {
    const bool on = side == 0 ? d.mirror_lo[a] : d.mirror_hi[a];
    if (!on) continue;
    const double p = side == 0 ? d.lo[a] : d.hi[a];
    if (lo < p - tol && hi > p + tol) return side + 1;
    if (std::fabs(lo - p) <= tol || std::fabs(hi - p) <= tol) touch = p;
  }
  return 0;
}

bool parallel_to(const double v[3], int a) {
  const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  return n > 0 && std::fabs(std::fabs(v[a]) / n - 1.0) < 1e-9;
}
bool normal_to(const double v[3], int a) {
  const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  return n > 0 && std::fabs(v[a]) / n < 1e-9;
}

// The degrees of freedom and motions that keep a body symmetric about a plane normal to axis a
// through `plane`; throws naming the first that does not.
void check_held_symmetric(const CaseConfig& c, std::size_t b, int a, double plane, double tol,
                          const std::vector<int>& cut_axis) {
  const BodyCase& bc = c.bodies[b];
  const std::string who = fmt::format("{}: body '{}' is cut by the mirror plane {} = {:.6g} m", c.file, bc.name, kAxis[a], plane);
  const int r1 = (a + 1) % 3, r2 = (a + 2) % 3; // the rotations that would tilt it off the plane
  auto fail = [&](const std::string& key, const std::string& why) {
    throw InputError(fmt::format("{} (key '{}'): {}", who, key, why));
  };
  if (bc.velocity[a] != 0 || bc.omega[r1] != 0 || bc.omega[r2] != 0)
    fail(fmt::format("bodies.{}.velocity", b), fmt::format("its initial motion must keep the symmetry: no velocity along {} "
                                                          "and no rotation about {} or {}", kAxis[a], kAxis[r1], kAxis[r2]));
  if (bc.imposed) {
    bool ok = bc.imposed_velocity[a] == 0;
    for (const auto& v : bc.motion_v) ok = ok && v[std::size_t(a)] == 0;
    if (!ok) fail(fmt::format("bodies.{}.motion", b), fmt::format("an imposed motion without a component along {}", kAxis[a]));
    return;
  }
  bool joined = false;
  for (std::size_t j = 0; j < c.joints.size(); ++j) {
    const JointCase& jc = c.joints[j];
    if (std::size_t(jc.body) != b) continue;
    joined = true;
    const std::string key = fmt::format("joints.{}", j);
    const auto type = bodies::JointType(jc.type);
    if (jc.parent >= 0 && cut_axis[std::size_t(jc.parent)] != a)
      fail(key + ".parent", "a parent body cut by the same mirror plane (or the world)");
    const bool point_on = std::fabs(jc.point[a] - plane) <= tol;
    if (type == bodies::JointType::slider && !normal_to(jc.axis, a))
      fail(key + ".axis", fmt::format("a slider direction in the mirror plane (no component along {})", kAxis[a]));
    if (type == bodies::JointType::hinge && (!parallel_to(jc.axis, a) || !point_on))
      fail(key, fmt::format("a hinge about the {} axis through a point on the mirror plane", kAxis[a]));
    if (type == bodies::JointType::slider_hinge &&
        (!normal_to(jc.axis, a) || !parallel_to(jc.axis2, a) || !point_on))
      fail(key, fmt::format("a slider in the mirror plane and a hinge about {} through a point on it", kAxis[a]));
    if (type == bodies::JointType::free || type == bodies::JointType::dofs)
      fail(key + ".type", "a joint that keeps the symmetry (fixed, slider, hinge or slider_hinge)");
  }
  if (joined) return;
  const bool three = c.dim == 3;
  const bool sway = bc.translate[a], roll = (three || r1 == 1) && bc.rotate[r1], yaw = (three || r2 == 1) && bc.rotate[r2];
  if (sway || roll || yaw) {
    // The hint: the motions the symmetry allows.
    std::string tr, rot = three ? kAxis[a] : "";
    for (int k = 0; k < 3; ++k)
      if (k != a && (three || k != 1)) tr += std::string(tr.empty() ? "" : ", ") + kAxis[k];
    fail(fmt::format("bodies.{}.dofs", b),
         fmt::format("its free motions must keep the symmetry: no translation along {}, no rotation about another axis "
                     "(dofs: {{translate: [{}], rotate: [{}]}} at most)",
                     kAxis[a], tr, rot));
  }
}

} // namespace

void check_symmetry_planes(const CaseConfig& c, const PhysicsParams& p, const Domain& d) {
  for (int a = 0; a < 3; ++a)
    for (int side = 0; side < 2; ++side) {
      if (!(side == 0 ? d.mirror_lo[a] : d.mirror_hi[a])) continue;
      const double plane = side == 0 ? d.lo[a] : d.hi[a];
      // Centred sites sit at origin + (k + 1/2) dp, nodes at origin + k dp: a plane at a node
      // (centred) or midway (nodes) reflects the lattice onto itself with no site on the plane.
      const double k = (plane - c.lattice_origin[a]) / c.dp + (c.lattice == Lattice::centred ? 0.0 : 0.5);
      if (std::fabs(k - std::round(k)) > 1e-6 * std::max(1.0, std::fabs(k)))
        throw InputError(fmt::format("{}: key 'symmetry': the mirror plane {} ({} = {} m) must lie midway between two "
                                     "lattice planes: (plane - lattice_origin) / dp {} (got {:.6g}); move the domain face "
                                     "or lattice_origin",
                                     c.file, face_name(a, side == 0), kAxis[a], plane,
                                     c.lattice == Lattice::centred ? "a whole number (lattice: centred)"
                                                                   : "a whole number and a half (lattice: nodes)",
                                     k - (c.lattice == Lattice::centred ? 0.0 : 0.5)));
      if (d.hi[a] - d.lo[a] < p.min_cell_side() * (1 - 1e-12))
        throw InputError(fmt::format("{}: key 'symmetry': the domain's length along {} ({} m) must be at least one "
                                     "neighbour cell, {:.6g} m (1.04 x 2h)",
                                     c.file, kAxis[a], d.hi[a] - d.lo[a], p.min_cell_side()));
    }
}

void cut_bodies_at_mirrors(const CaseConfig& c, const Domain& d, BodySystemSpec& s) {
  if (!d.any_mirror()) return;
  const double tol = 1e-6 * c.dp;
  std::vector<int> cut_axis(c.bodies.size(), -1);
  std::vector<int> cut_side(c.bodies.size(), 0);
  for (std::size_t b = 0; b < c.bodies.size(); ++b) {
    const Box& box = c.geometry[c.bodies[b].geometry].box;
    for (int a = 0; a < 3; ++a) {
      if (c.dim == 2 && a == 1) continue;
      std::optional<double> touch;
      const int side = cutting_plane(d, a, box.min[a], box.max[a], tol, touch);
      if (touch)
        throw InputError(fmt::format("{}: body '{}' ends on the mirror plane {} = {:.6g} m: give the body whole "
                                     "(both halves, its CoG on the plane); froude keeps the half inside the domain",
                                     c.file, c.bodies[b].name, kAxis[a], *touch));
      if (!side) continue;
      if (cut_axis[b] >= 0)
        throw InputError(fmt::format("{}: body '{}' is cut by two mirror planes ({} and {}); at most one may cut a body",
                                     c.file, c.bodies[b].name, kAxis[cut_axis[b]], kAxis[a]));
      cut_axis[b] = a;
      cut_side[b] = side;
    }
  }
  for (std::size_t b = 0; b < c.bodies.size(); ++b) {
    const int a = cut_axis[b];
    if (a < 0) continue;
    const double plane = cut_side[b] == 1 ? d.lo[a] : d.hi[a];
    FloatingBodySpec& f = s.bodies[b];
    const Box& box = c.geometry[c.bodies[b].geometry].box;
    if (std::fabs(f.body.cog[a] - plane) > 1e-6 * std::max(c.dp, box.max[a] - box.min[a]))
      throw InputError(fmt::format("{}: body '{}' is cut by the mirror plane {} = {:.6g} m but its CoG is at {} = {:.6g} m: "
                                   "a body cut by a mirror plane must be symmetric about it, its CoG on the plane",
                                   c.file, c.bodies[b].name, kAxis[a], plane, kAxis[a], f.body.cog[a]));
    check_held_symmetric(c, b, a, plane, tol, cut_axis);
    f.mirror_axes = {a};
    // Surface samples (relative to the CoG, which is on the plane) on the domain side; one on the
    // plane stands for both halves' share, so it counts half.
    const double keep = cut_side[b] == 1 ? 1.0 : -1.0;
    std::vector<SurfaceSample> kept;
    for (SurfaceSample q : f.surface) {
      const double side = keep * q.l[a];
      if (side < -tol) continue;
      if (side <= tol) q.area *= 0.5;
      kept.push_back(q);
    }
    f.surface = std::move(kept);
  }
  for (std::size_t k = 0; k < c.springs.size(); ++k) {
    const SpringSpec& sp = c.springs[k];
    for (int body : {sp.body, sp.other}) {
      if (body < 0 || cut_axis[std::size_t(body)] < 0) continue;
      const int a = cut_axis[std::size_t(body)];
      const double plane = cut_side[std::size_t(body)] == 1 ? d.lo[a] : d.hi[a];
      if (std::fabs(sp.point[a] - plane) > tol || std::fabs(sp.anchor[a] - plane) > tol)
        throw InputError(fmt::format("{}: key 'springs.{}': a spring on body '{}', which a mirror plane cuts, must have "
                                     "both ends on the plane ({} = {:.6g} m)",
                                     c.file, k, c.bodies[std::size_t(body)].name, kAxis[a], plane));
    }
  }
}

} // namespace froude
