// RobotModel -> Bullet: a fixed-base btMultiBody (articulated models) or a btRigidBody (single
// bodies). Link frames in Bullet are each rigid group's principal inertia frame C.

#include <BulletDynamics/Featherstone/btMultiBodyGearConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <LinearMath/btConvexHullComputer.h>

#include "engine/core/config_error.h"
#include "engine/sim/internal/bullet_bodies.h"
#include "engine/sim/internal/sphere_polyhedron_contact.h"
#include "engine/sim/internal/multibody_contact_solver.h"

namespace slip::internal {

btTransform ToBt(const Eigen::Isometry3d& X) {
  const Eigen::Matrix3d& R = X.linear();
  btMatrix3x3 basis(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2));
  return btTransform(basis, ToBt(Eigen::Vector3d(X.translation())));
}

Eigen::Isometry3d FromBt(const btTransform& X) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  const btMatrix3x3& b = X.getBasis();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out.linear()(r, c) = b[r][c];
  out.translation() = FromBt(X.getOrigin());
  return out;
}

btTransform BulletBody::GroupComTransform(int g) const {
  if (rigid) return rigid->getWorldTransform();
  // every group has a collider, updated after each position step (the links' cached transforms
  // are only refreshed by forward kinematics, one step behind)
  if (colliders[g]) return colliders[g]->getWorldTransform();
  if (g == 0) return multibody->getBaseWorldTransform();
  return multibody->getLink(g - 1).m_cachedWorldTransform;
}

namespace {

// a convex hull shrunk by the margin, so hull + margin = the mesh's own surface
std::unique_ptr<btCollisionShape> MeshHullShape(const MeshData& mesh, double margin) {
  std::vector<double> coords;
  coords.reserve(mesh.mesh.vertices.size() * 3);
  for (const auto& v : mesh.mesh.vertices) coords.insert(coords.end(), {v.x(), v.y(), v.z()});
  btConvexHullComputer hull;
  const btScalar shrunk = hull.compute(coords.data(), 3 * sizeof(double),
                                       static_cast<int>(mesh.mesh.vertices.size()), margin, 0.25 * margin);
  auto shape = std::make_unique<btConvexHullShape>();
  if (shrunk < 0 || hull.vertices.size() < 4) {
    // too thin to shrink: take the raw points with the margin on top
    for (const auto& v : mesh.mesh.vertices) shape->addPoint(ToBt(v), false);
  } else {
    for (int i = 0; i < hull.vertices.size(); ++i) shape->addPoint(hull.vertices[i], false);
  }
  shape->recalcLocalAabb();
  shape->setMargin(margin);
  // polyhedral features let convex-convex contact clip faces: a full patch of points per step
  // instead of one GJK point that the manifold only collects over many steps
  shape->initializePolyhedralFeatures();
  return shape;
}

std::unique_ptr<btCollisionShape> MakeShape(const Geometry& g, double margin, const std::string& link) {
  std::unique_ptr<btCollisionShape> shape;
  switch (g.type) {
    case GeometryType::kBox: {
      auto box = std::make_unique<btBoxShape>(ToBt(Eigen::Vector3d(0.5 * g.box_size)));
      box->setMargin(margin);
      box->initializePolyhedralFeatures();
      return box;
    }
    case GeometryType::kCylinder:
      shape = std::make_unique<btCylinderShapeZ>(btVector3(g.radius, g.radius, 0.5 * g.length));
      break;
    case GeometryType::kSphere:
      shape = std::make_unique<btSphereShape>(g.radius);
      return shape;  // a sphere's margin is its radius
    case GeometryType::kMesh:
      if (!g.mesh)
        ThrowConfigError({g.mesh_file, 0, "link", link}, "mesh was not loaded",
                         "load the URDF with meshes to simulate it");
      return MeshHullShape(*g.mesh, margin);
  }
  // boxes and cylinders keep the margin inside their extents
  shape->setMargin(margin);
  return shape;
}

// compound of every collision shape of the group, in its principal frame C
btCompoundShape* BuildGroupShape(BulletBody& body, const BodyGroup& group, double margin) {
  auto compound = std::make_unique<btCompoundShape>(false);
  const Eigen::Isometry3d X_CR = group.X_RC.inverse();
  for (size_t k = 0; k < group.links.size(); ++k) {
    const LinkModel& link = body.model->links[group.links[k]];
    for (const Shape& s : link.collisions) {
      auto child = MakeShape(s.geometry, margin, link.name);
      // the exact sphere contact reads a box's or a hull's core in this form
      if (std::unique_ptr<ConvexPolyhedron> core = CorePolyhedronOf(*child)) {
        child->setUserPointer(core.get());
        body.polyhedra.push_back(std::move(core));
      }
      compound->addChildShape(ToBt(X_CR * group.X_RL[k] * s.X_LS), child.get());
      body.shapes.push_back(std::move(child));
    }
  }
  btCompoundShape* raw = compound.get();
  body.shapes.push_back(std::move(compound));
  return raw;
}

// the group has one collider, so one material: a link's sidecar material first (e.g. a pad
// welded to its finger), else the first link with collision shapes
ContactMaterial GroupMaterial(const BulletBody& body, const BodyGroup& group) {
  for (int l : group.links)
    if (body.model->links[l].material.from_sidecar && !body.model->links[l].collisions.empty())
      return body.model->links[l].material;
  for (int l : group.links)
    if (!body.model->links[l].collisions.empty()) return body.model->links[l].material;
  return body.model->links[group.root_link].material;
}

void ApplyMaterial(btCollisionObject& object, const ContactMaterial& m) {
  object.setFriction(m.lateral_friction);
  object.setSpinningFriction(m.spinning_friction);
  // rigid-rigid contacts only solve spinning friction with a non-zero rolling friction (Bullet #4188);
  // the multibody contact solver drops the placeholder again where it would only add rows
  object.setRollingFriction(m.rolling_friction > 0.0 ? m.rolling_friction : kRollingFrictionPlaceholder);
  object.setRestitution(m.restitution);
  if (m.contact_stiffness > 0.0) object.setContactStiffnessAndDamping(m.contact_stiffness, m.contact_damping);
  object.setCollisionFlags(object.getCollisionFlags() | btCollisionObject::CF_HAS_FRICTION_ANCHOR);
}

btVector3 InertiaOrFloor(const BodyGroup& g) {
  // massless groups (pure frames) get a tiny inertia so Featherstone stays regular
  const double floor = 1e-9;
  return btVector3(std::max(g.principal_inertia.x(), floor), std::max(g.principal_inertia.y(), floor),
                   std::max(g.principal_inertia.z(), floor));
}

void BuildRigid(BulletBody& body, const Eigen::Isometry3d& X_WR, bool fixed, const WorldConfig& config,
                btMultiBodyDynamicsWorld& world, int body_id) {
  const BodyGroup& g = body.groups[0];
  btCompoundShape* shape = BuildGroupShape(body, g, config.collision_margin);
  const double mass = fixed ? 0.0 : g.mass;
  btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, shape, fixed ? btVector3(0, 0, 0) : InertiaOrFloor(g));
  info.m_startWorldTransform = ToBt(X_WR * g.X_RC);
  info.m_linearDamping = 0.0;
  info.m_angularDamping = 0.0;
  body.rigid = std::make_unique<btRigidBody>(info);
  body.rigid->setActivationState(DISABLE_DEACTIVATION);
  body.rigid->setUserIndex(body_id);
  body.rigid->setUserIndex2(0);
  ApplyMaterial(*body.rigid, GroupMaterial(body, g));
  world.addRigidBody(body.rigid.get());
}

void BuildMultiBody(BulletBody& body, const Eigen::Isometry3d& X_WR, const WorldConfig& config,
                    btMultiBodyDynamicsWorld& world, int body_id) {
  const RobotModel& model = *body.model;
  const int n_links = static_cast<int>(body.groups.size()) - 1;
  const BodyGroup& base = body.groups[0];
  body.multibody = std::make_unique<btMultiBody>(n_links, base.mass, InertiaOrFloor(base), true, false);
  btMultiBody& mb = *body.multibody;
  mb.setBaseWorldTransform(ToBt(X_WR * base.X_RC));
  mb.setLinearDamping(0.0);
  mb.setAngularDamping(0.0);
  mb.setMaxCoordinateVelocity(1e3);
  mb.setHasSelfCollision(false);

  body.joint_mb_link.assign(body.movable_joints.size(), -1);
  for (int g = 1; g <= n_links; ++g) {
    const BodyGroup& child = body.groups[g];
    const BodyGroup& parent = body.groups[child.parent_group];
    const JointModel& joint = model.joints[child.parent_joint];
    const LinkInGroup parent_link = FindLinkInGroups(body.groups, joint.parent);
    // parent COM -> joint frame; joint frame (child root R) -> child COM
    const Eigen::Isometry3d X_PcJ = parent.X_RC.inverse() * parent_link.X_RL * joint.X_PJ;
    const Eigen::Isometry3d X_CcJ = child.X_RC.inverse();
    const btTransform offset_in_a = ToBt(X_PcJ);
    const btTransform offset_in_b = ToBt(X_CcJ);
    const btQuaternion rot_parent_to_this = offset_in_b.getRotation() * offset_in_a.inverse().getRotation();
    const btVector3 axis = quatRotate(offset_in_b.getRotation(), ToBt(joint.axis));
    const int link = g - 1;
    const int parent_index = child.parent_group - 1;
    if (joint.type == JointType::kPrismatic) {
      mb.setupPrismatic(link, child.mass, InertiaOrFloor(child), parent_index, rot_parent_to_this, axis,
                        offset_in_a.getOrigin(), -offset_in_b.getOrigin(), true);
    } else {
      mb.setupRevolute(link, child.mass, InertiaOrFloor(child), parent_index, rot_parent_to_this, axis,
                       offset_in_a.getOrigin(), -offset_in_b.getOrigin(), true);
    }
    btMultibodyLink& l = mb.getLink(link);
    l.m_jointDamping = joint.damping;
    l.m_jointFriction = joint.friction;
    l.m_jointLowerLimit = joint.lower;
    l.m_jointUpperLimit = joint.upper;
    l.m_jointMaxForce = joint.effort_limit;
    l.m_jointMaxVelocity = joint.velocity_limit;
    for (size_t k = 0; k < body.movable_joints.size(); ++k)
      if (body.movable_joints[k] == child.parent_joint) body.joint_mb_link[k] = link;
  }
  mb.finalizeMultiDof();
  world.addMultiBody(&mb);

  // colliders, one per group; a group without shapes still gets an empty one that collides
  // with nothing, because Bullet only solves motors and constraints of links in a simulation island
  body.colliders.resize(body.groups.size());
  for (size_t g = 0; g < body.groups.size(); ++g) {
    const BodyGroup& group = body.groups[g];
    bool has_shapes = false;
    for (int l : group.links) has_shapes = has_shapes || !model.links[l].collisions.empty();
    btCompoundShape* shape = BuildGroupShape(body, group, config.collision_margin);
    auto collider = std::make_unique<btMultiBodyLinkCollider>(&mb, static_cast<int>(g) - 1);
    collider->setCollisionShape(shape);
    collider->setUserIndex(body_id);
    collider->setUserIndex2(static_cast<int>(g));
    ApplyMaterial(*collider, GroupMaterial(body, group));
    const int mask_all = has_shapes ? btBroadphaseProxy::AllFilter : 0;
    if (g == 0) {
      collider->setWorldTransform(mb.getBaseWorldTransform());
      world.addCollisionObject(collider.get(), btBroadphaseProxy::StaticFilter,
                               mask_all & ~btBroadphaseProxy::StaticFilter);
      mb.setBaseCollider(collider.get());
    } else {
      world.addCollisionObject(collider.get(), btBroadphaseProxy::DefaultFilter, mask_all);
      mb.getLink(static_cast<int>(g) - 1).m_collider = collider.get();
    }
    body.colliders[g] = std::move(collider);
  }

  // limits, servos (motors start free), mimic gears
  body.motors.assign(body.movable_joints.size(), nullptr);
  for (size_t k = 0; k < body.movable_joints.size(); ++k) {
    const JointModel& joint = model.joints[body.movable_joints[k]];
    const int link = body.joint_mb_link[k];
    if (joint.type != JointType::kContinuous && joint.lower < joint.upper) {
      auto limit = std::make_unique<btMultiBodyJointLimitConstraint>(&mb, link, joint.lower, joint.upper);
      world.addMultiBodyConstraint(limit.get());
      body.constraints.push_back(std::move(limit));
    }
    if (joint.mimic) {
      const int leader_joint = model.FindJoint(joint.mimic->joint);
      int leader_link = -1;
      for (size_t m = 0; m < body.movable_joints.size(); ++m)
        if (body.movable_joints[m] == leader_joint) leader_link = body.joint_mb_link[m];
      auto gear = std::make_unique<btMultiBodyGearConstraint>(&mb, leader_link, &mb, link, btVector3(0, 0, 0),
                                                              btVector3(0, 0, 0), btMatrix3x3::getIdentity(),
                                                              btMatrix3x3::getIdentity());
      // gear row: qd_leader + ratio * qd_follower = 0  ->  ratio = -1 / multiplier
      gear->setGearRatio(-1.0 / joint.mimic->multiplier);
      gear->setRelativePositionTarget(joint.mimic->offset / joint.mimic->multiplier);
      gear->setErp(0.2);
      gear->setMaxAppliedImpulse(std::max(joint.effort_limit, 1.0) * 10.0 * config.dt);
      world.addMultiBodyConstraint(gear.get());
      body.constraints.push_back(std::move(gear));
      continue;
    }
    auto motor = std::make_unique<btMultiBodyJointMotor>(&mb, link, 0.0, 0.0);
    motor->setPositionTarget(0.0, 0.0);
    motor->setVelocityTarget(0.0, 0.0);
    world.addMultiBodyConstraint(motor.get());
    motor->finalizeMultiDof();
    body.motors[k] = motor.get();
    body.constraints.push_back(std::move(motor));
  }
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_m;
  mb.forwardKinematics(scratch_q, scratch_m);
  mb.updateCollisionObjectWorldTransforms(scratch_q, scratch_m);
}

}  // namespace

std::unique_ptr<BulletBody> BuildBulletBody(std::shared_ptr<const RobotModel> model, const Eigen::Isometry3d& X_WR,
                                            bool fixed, const WorldConfig& config,
                                            btMultiBodyDynamicsWorld& world, int body_id) {
  auto body = std::make_unique<BulletBody>();
  body->model = model;
  body->groups = GroupRigidBodies(*model);
  body->movable_joints = model->MovableJoints();
  body->link_group.assign(model->links.size(), -1);
  body->X_RL.assign(model->links.size(), Eigen::Isometry3d::Identity());
  for (size_t g = 0; g < body->groups.size(); ++g)
    for (size_t k = 0; k < body->groups[g].links.size(); ++k) {
      body->link_group[body->groups[g].links[k]] = static_cast<int>(g);
      body->X_RL[body->groups[g].links[k]] = body->groups[g].X_RL[k];
    }
  if (body->movable_joints.empty()) {
    if (!fixed && body->groups[0].mass <= 0.0)
      ThrowConfigError({model->source_file, 0, "link", model->links[model->root].name}, "free body without mass",
                       "give the object an <inertial>");
    BuildRigid(*body, X_WR, fixed, config, world, body_id);
  } else {
    BuildMultiBody(*body, X_WR, config, world, body_id);
  }
  return body;
}

}  // namespace slip::internal
