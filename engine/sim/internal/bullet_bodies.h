#pragma once
// Internal to slip_sim: the Bullet objects behind one World body, and their builders.

#include <btBulletDynamicsCommon.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <memory>
#include <vector>

#include "engine/core/convex_polyhedron.h"
#include "engine/sim/rigid_body_groups.h"
#include "engine/sim/robot_model.h"
#include "engine/sim/world_config.h"

namespace slip::internal {

/// Owns every Bullet object of one body (shapes, colliders, constraints, the body itself).
struct BulletBody {
  std::shared_ptr<const RobotModel> model;
  std::vector<BodyGroup> groups;                     // group 0 = base; group g>0 = multibody link g-1
  std::vector<int> link_group;                       // URDF link -> group
  std::vector<Eigen::Isometry3d> X_RL;               // URDF link -> pose in its group's root frame
  std::vector<int> movable_joints;                   // MovableJoints() of the model
  std::vector<int> joint_mb_link;                    // movable index -> multibody link index

  std::unique_ptr<btMultiBody> multibody;            // articulated models
  std::unique_ptr<btRigidBody> rigid;                // single-body models
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<ConvexPolyhedron>> polyhedra;  // of the polyhedral shapes, in their user pointers
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;   // index = group
  std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints;
  std::vector<btMultiBodyJointMotor*> motors;        // movable index -> motor (null for mimic)

  /// Bullet transform of group g's principal inertia frame C in the world.
  btTransform GroupComTransform(int g) const;
};

/// Builds the Bullet objects of `model` and adds them to `world`.
std::unique_ptr<BulletBody> BuildBulletBody(std::shared_ptr<const RobotModel> model,
                                            const Eigen::Isometry3d& X_WR, bool fixed,
                                            const WorldConfig& config, btMultiBodyDynamicsWorld& world,
                                            int body_id);

btTransform ToBt(const Eigen::Isometry3d& X);
Eigen::Isometry3d FromBt(const btTransform& X);
inline btVector3 ToBt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
inline Eigen::Vector3d FromBt(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

/// Collision objects carry (body id, URDF link of the group root) in their user indices.
constexpr int kUserIndexNone = -1;

}  // namespace slip::internal
