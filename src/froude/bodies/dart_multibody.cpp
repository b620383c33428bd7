// The Multibody interface on DART (libdart-dev): one skeleton holds every body; each body's frame
// sits at its centre of gravity with the world's axes at t = 0. Joints chosen per JointSpec:
// free -> FreeJoint (2-D: PlanarJoint in z-x), dofs -> a chain of prismatic joints through
// near-massless carriers ending in a weld, revolute, universal or ball joint (or Translational /
// Free when all translations are free), fixed -> WeldJoint, slider -> PrismaticJoint, hinge ->
// RevoluteJoint, slider_hinge -> PrismaticJoint to a carriage, then RevoluteJoint at the point.
// Only this file includes DART.
#include <dart/dynamics/BallJoint.hpp>
#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/FreeJoint.hpp>
#include <dart/dynamics/PlanarJoint.hpp>
#include <dart/dynamics/PrismaticJoint.hpp>
#include <dart/dynamics/RevoluteJoint.hpp>
#include <dart/dynamics/Skeleton.hpp>
#include <dart/dynamics/TranslationalJoint.hpp>
#include <dart/dynamics/UniversalJoint.hpp>
#include <dart/dynamics/WeldJoint.hpp>

#include <Eigen/Dense>
#include <stdexcept>

#include "froude/bodies/multibody.hpp"

namespace froude::bodies {
namespace {

using dart::dynamics::BodyNode;
using dart::dynamics::Inertia;
using dart::dynamics::Joint;
using dart::dynamics::SkeletonPtr;

Eigen::Vector3d vec(const double* a) { return {a[0], a[1], a[2]}; }
Eigen::Isometry3d shift(const Eigen::Vector3d& t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = t;
  return T;
}
// Carriers between single-degree-of-freedom joints (the rig's slider carriage, the links of a
// dofs chain) are all but massless: the articulated-body algorithm needs only the chain's end to
// carry mass, and a carriage with real mass would load the reported reactions with its own weight.
// 1e-15 of the body's mass (not zero: DART warns of every zero mass and inertia, four lines on
// every rig run) changes a reaction by 1e-15 of the weight, far below the CSVs' digits.
constexpr double kCarrierMassFraction = 1e-15;

class DartMultibody final : public Multibody {
public:
  void build(int dim, const std::vector<RigidBodySpec>& bodies, const std::vector<JointSpec>& joints,
             const double gravity[3]) override {
    dim_ = dim;
    skel_ = dart::dynamics::Skeleton::create("froude");
    specs_ = bodies;
    nodes_.assign(bodies.size(), nullptr);
    std::vector<int> joint_of(bodies.size(), -1);
    for (std::size_t j = 0; j < joints.size(); ++j) {
      const int c = joints[j].child;
      if (c < 0 || std::size_t(c) >= bodies.size()) throw std::invalid_argument("joint child out of range");
      if (joint_of[std::size_t(c)] >= 0)
        throw std::invalid_argument("body '" + bodies[std::size_t(c)].name + "' has two joints to a parent");
      joint_of[std::size_t(c)] = int(j);
    }
    for (std::size_t b = 0; b < bodies.size(); ++b)
      if (joint_of[b] < 0) throw std::invalid_argument("body '" + bodies[b].name + "' has no joint");
    // Parents before children: repeat passes until every body is placed (a loop never places).
    reaction_joint_.assign(joints.size(), nullptr);
    std::size_t placed = 0;
    for (std::size_t pass = 0; pass <= bodies.size() && placed < bodies.size(); ++pass)
      for (std::size_t b = 0; b < bodies.size(); ++b) {
        if (nodes_[b]) continue;
        const JointSpec& js = joints[std::size_t(joint_of[b])];
        if (js.parent >= 0 && !nodes_[std::size_t(js.parent)]) continue;
        add(b, js, std::size_t(joint_of[b]));
        ++placed;
      }
    if (placed < bodies.size()) throw std::invalid_argument("the joints form a loop");
    skel_->setGravity(vec(gravity));
    set_initial_velocities();
    wrenches_.assign(bodies.size(), Wrench{});
  }

  std::size_t body_count() const override { return nodes_.size(); }
  std::size_t joint_count() const override { return reaction_joint_.size(); }

  void set_wrench(std::size_t b, const Wrench& w) override { wrenches_[b] = w; }

  std::vector<double> positions() const override { return to_std(skel_->getPositions()); }
  std::vector<double> velocities() const override { return to_std(skel_->getVelocities()); }
  void set_positions(const std::vector<double>& q) override { skel_->setPositions(to_eigen(q)); }
  void set_velocities(const std::vector<double>& v) override { skel_->setVelocities(to_eigen(v)); }

  std::vector<double> accelerations() override {
    for (std::size_t b = 0; b < nodes_.size(); ++b) {
      BodyNode* n = nodes_[b];
      n->clearExternalForces();
      n->addExtForce(vec(wrenches_[b].f), Eigen::Vector3d::Zero(), false, true);
      n->addExtTorque(vec(wrenches_[b].m), false);
    }
    skel_->computeForwardDynamics();
    return to_std(skel_->getAccelerations());
  }

  void integrate_positions(double dt) override { skel_->integratePositions(dt); }

  BodyState body(std::size_t b) const override {
    const BodyNode* n = nodes_[b];
    BodyState s;
    const Eigen::Isometry3d& T = n->getWorldTransform();
    const Eigen::Vector3d v = n->getLinearVelocity(), w = n->getAngularVelocity();
    for (int i = 0; i < 3; ++i) {
      s.x[i] = T.translation()[i];
      s.v[i] = v[i];
      s.w[i] = w[i];
      for (int k = 0; k < 3; ++k) s.R[i][k] = T.linear()(i, k);
    }
    return s;
  }

  Wrench joint_reaction(std::size_t j) const override {
    const Joint* joint = reaction_joint_[j];
    const BodyNode* child = joint->getChildBodyNode();
    // DART's wrench "to the child" is, in this version, the load the child puts on the joint
    // (checked with a hanging mass in tests/test_multibody.cpp): the reaction is its opposite.
    // It is expressed in the child's frame, about the child's origin.
    const Eigen::Vector6d W = joint->getWrenchToChildBodyNode(child);
    const Eigen::Matrix3d R = child->getWorldTransform().linear();
    const Eigen::Vector3d f = -(R * W.tail<3>()), m_c = -(R * W.head<3>());
    const Eigen::Vector3d c = child->getWorldTransform().translation();
    const Eigen::Vector3d p = (child->getWorldTransform() * joint->getTransformFromChildBodyNode()).translation();
    const Eigen::Vector3d m_p = m_c + (c - p).cross(f);
    Wrench out;
    for (int i = 0; i < 3; ++i) { out.f[i] = f[i]; out.m[i] = m_p[i]; }
    return out;
  }

private:
  static std::vector<double> to_std(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }
  static Eigen::VectorXd to_eigen(const std::vector<double>& v) {
    return Eigen::Map<const Eigen::VectorXd>(v.data(), Eigen::Index(v.size()));
  }

  Inertia inertia_of(const RigidBodySpec& s) const {
    Eigen::Matrix3d I;
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) I(i, k) = s.inertia[i][k];
    if (dim_ == 2) { // only I_yy matters in the x-z plane; keep the tensor regular
      const double iyy = I(1, 1);
      I = Eigen::Matrix3d::Identity() * iyy;
    }
    return Inertia(s.mass, Eigen::Vector3d::Zero(), I);
  }

  // Creates joint type J from `parent` (nullptr: the world) to a new body node; the joint frame
  // sits at world point p with world axes; the new node's frame at world point `at`.
  template <class J>
  std::pair<J*, BodyNode*> attach(BodyNode* parent, const Eigen::Vector3d& parent_origin, const Eigen::Vector3d& p,
                                  const Eigen::Vector3d& at, typename J::Properties props, const std::string& name) {
    props.mName = name;
    props.mT_ParentBodyToJoint = shift(p - parent_origin);
    props.mT_ChildBodyToJoint = shift(p - at);
    BodyNode::Properties bp;
    bp.mName = name + "_node";
    return skel_->createJointAndBodyNodePair<J>(parent, props, bp);
  }

  Eigen::Vector3d origin_of(BodyNode* n) const {
    return n ? Eigen::Vector3d(n->getWorldTransform().translation()) : Eigen::Vector3d::Zero();
  }

  void add(std::size_t b, const JointSpec& js, std::size_t j) {
    const RigidBodySpec& s = specs_[b];
    BodyNode* parent = js.parent >= 0 ? nodes_[std::size_t(js.parent)] : nullptr;
    const Eigen::Vector3d po = origin_of(parent), c = vec(s.cog), p = vec(js.point);
    const std::string name = js.name.empty() ? s.name : js.name;
    using namespace dart::dynamics;
    BodyNode* node = nullptr;
    Joint* reaction = nullptr;
    switch (js.type) {
    case JointType::free:
      if (dim_ == 2) {
        auto pr = attach<PlanarJoint>(parent, po, c, c, PlanarJoint::Properties(), name);
        pr.first->setZXPlane();
        node = pr.second; reaction = pr.first;
      } else {
        auto pr = attach<FreeJoint>(parent, po, c, c, FreeJoint::Properties(), name);
        node = pr.second; reaction = pr.first;
      }
      break;
    case JointType::fixed: {
      auto pr = attach<WeldJoint>(parent, po, p, c, WeldJoint::Properties(), name);
      node = pr.second; reaction = pr.first;
      break;
    }
    case JointType::slider: {
      PrismaticJoint::Properties jp;
      jp.mAxis = vec(js.axis).normalized();
      auto pr = attach<PrismaticJoint>(parent, po, p, c, jp, name);
      node = pr.second; reaction = pr.first;
      break;
    }
    case JointType::hinge: {
      RevoluteJoint::Properties jp;
      jp.mAxis = vec(js.axis).normalized();
      auto pr = attach<RevoluteJoint>(parent, po, p, c, jp, name);
      node = pr.second; reaction = pr.first;
      break;
    }
    case JointType::slider_hinge: {
      PrismaticJoint::Properties sp;
      sp.mAxis = vec(js.axis).normalized();
      auto carriage = attach<PrismaticJoint>(parent, po, p, p, sp, name + "_slider");
      carriage.second->setInertia(carrier_inertia(s));
      RevoluteJoint::Properties hp;
      hp.mAxis = vec(js.axis2).normalized();
      auto pr = attach<RevoluteJoint>(carriage.second, p, p, c, hp, name);
      node = pr.second; reaction = pr.first;
      break;
    }
    case JointType::dofs:
      std::tie(node, reaction) = add_dofs(parent, po, c, js, s, name);
      break;
    }
    node->setInertia(inertia_of(s));
    nodes_[b] = node;
    reaction_joint_[j] = reaction;
  }

  Inertia carrier_inertia(const RigidBodySpec& s) const {
    const double m = kCarrierMassFraction * s.mass;
    return Inertia(m, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity() * m * 1e-2);
  }

  // Free translations one prismatic joint each, through carriers at the CoG; then the rotations.
  std::pair<BodyNode*, Joint*> add_dofs(BodyNode* parent, const Eigen::Vector3d& po, const Eigen::Vector3d& c,
                                        const JointSpec& js, const RigidBodySpec& s, const std::string& name) {
    using namespace dart::dynamics;
    bool t[3], r[3];
    for (int a = 0; a < 3; ++a) {
      t[a] = js.translate[a] && (dim_ == 3 || a != 1);
      r[a] = js.rotate[a] && (dim_ == 3 || a == 1);
    }
    const int nt = int(t[0]) + int(t[1]) + int(t[2]), nr = int(r[0]) + int(r[1]) + int(r[2]);
    if (nt == 3 && nr == 3) {
      auto pr = attach<FreeJoint>(parent, po, c, c, FreeJoint::Properties(), name);
      return {pr.second, pr.first};
    }
    BodyNode* at = parent;
    Eigen::Vector3d at_origin = po;
    if (nt == 3) {
      auto pr = attach<TranslationalJoint>(at, at_origin, c, c, TranslationalJoint::Properties(), name + "_t");
      at = pr.second; at_origin = c;
      if (nr > 0) at->setInertia(carrier_inertia(s));
      else return {pr.second, pr.first};
    } else {
      for (int a = 0; a < 3; ++a) {
        if (!t[a]) continue;
        PrismaticJoint::Properties jp;
        jp.mAxis = Eigen::Vector3d::Unit(a);
        auto pr = attach<PrismaticJoint>(at, at_origin, c, c, jp, name + "_t" + char('x' + a));
        pr.second->setInertia(carrier_inertia(s));
        at = pr.second; at_origin = c;
      }
    }
    std::pair<BodyNode*, Joint*> last;
    if (nr == 0) {
      auto pr = attach<WeldJoint>(at, at_origin, c, c, WeldJoint::Properties(), name);
      last = {pr.second, pr.first};
    } else if (nr == 1) {
      RevoluteJoint::Properties jp;
      for (int a = 0; a < 3; ++a)
        if (r[a]) jp.mAxis = Eigen::Vector3d::Unit(a);
      auto pr = attach<RevoluteJoint>(at, at_origin, c, c, jp, name);
      last = {pr.second, pr.first};
    } else if (nr == 2) {
      UniversalJoint::Properties jp;
      int k = 0;
      for (int a = 0; a < 3; ++a)
        if (r[a]) jp.mAxis[std::size_t(k++)] = Eigen::Vector3d::Unit(a);
      auto pr = attach<UniversalJoint>(at, at_origin, c, c, jp, name);
      last = {pr.second, pr.first};
    } else {
      auto pr = attach<BallJoint>(at, at_origin, c, c, BallJoint::Properties(), name);
      last = {pr.second, pr.first};
    }
    return last;
  }

  // Generalised velocities that give every body its initial CoG velocity and angular velocity
  // as closely as its joints allow (least squares on the stacked world Jacobians).
  void set_initial_velocities() {
    const Eigen::Index nd = Eigen::Index(skel_->getNumDofs());
    if (nd == 0) return;
    const Eigen::Index nb = Eigen::Index(nodes_.size());
    Eigen::MatrixXd J(6 * nb, nd);
    Eigen::VectorXd target(6 * nb);
    for (Eigen::Index b = 0; b < nb; ++b) {
      J.middleRows(6 * b, 6) = skel_->getWorldJacobian(nodes_[std::size_t(b)]);
      target.segment<3>(6 * b) = vec(specs_[std::size_t(b)].omega);
      target.segment<3>(6 * b + 3) = vec(specs_[std::size_t(b)].velocity);
    }
    skel_->setVelocities(J.completeOrthogonalDecomposition().solve(target));
  }

  int dim_ = 3;
  SkeletonPtr skel_;
  std::vector<RigidBodySpec> specs_;
  std::vector<BodyNode*> nodes_;
  std::vector<Joint*> reaction_joint_;
  std::vector<Wrench> wrenches_;
};

} // namespace

std::unique_ptr<Multibody> make_dart_multibody() { return std::make_unique<DartMultibody>(); }

} // namespace froude::bodies
