#pragma once
// The physics world: owns the Bullet multibody dynamics world and every body in it.
// Fixed step, deterministic (same inputs -> bit-identical trajectories). A NaN or runaway
// velocity marks the world failed (a warning, not a crash); a failed world stops advancing.
// No Bullet type appears here.

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "engine/sim/robot_model.h"
#include "engine/sim/world_config.h"

namespace slip {

enum class StepStatus { kOk, kFailed };

/// What a joint servo of the world tracks: a Bullet joint motor, an implicit velocity-level row
/// bounded by max_effort * dt. Per step it changes the joint velocity by
///   position_gain * (position - velocity * dt - q) / dt + velocity_gain * (velocity - qd),
/// so with both gains 1 the joint lands on `position` at the end of the step moving at
/// `velocity` (when the effort allows). Position 0-gain + velocity gain 1 is velocity control.
struct JointServoCommand {
  double position = 0.0;        // target at the end of the step [rad] or [m]
  double velocity = 0.0;        // target velocity [rad/s] or [m/s]
  double position_gain = 1.0;   // fraction of the position error removed per step [-]
  double velocity_gain = 1.0;   // fraction of the velocity error removed per step [-]
  double max_effort = 0.0;      // [N m] or [N]; 0 = joint free
};

/// One contact point between two bodies, read after a step.
struct ContactPoint {
  int body_a = -1, link_a = -1;            // link = URDF link index
  int body_b = -1, link_b = -1;
  Eigen::Vector3d p_W_on_a = Eigen::Vector3d::Zero();  // [m]
  Eigen::Vector3d p_W_on_b = Eigen::Vector3d::Zero();  // [m]
  Eigen::Vector3d normal_W = Eigen::Vector3d::Zero();  // unit, from b toward a
  double distance = 0.0;                  // negative = penetration [m]
  double normal_force = 0.0;              // [N]
  Eigen::Vector3d friction_force_W = Eigen::Vector3d::Zero();  // on a [N]
};

class World {
 public:
  explicit World(const WorldConfig& config = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const WorldConfig& config() const;

  /// Adds a model with its root link frame at X_WR. A model with moving joints becomes a
  /// fixed-base btMultiBody; one without becomes a free rigid body (static if `fixed`).
  /// Returns the body id. Throws ConfigError on a model Bullet cannot take.
  int AddModel(std::shared_ptr<const RobotModel> model, const Eigen::Isometry3d& X_WR, bool fixed = false);
  /// A static plane z = height with the given friction.
  void AddGroundPlane(double height = 0.0, double friction = 0.5);

  /// Advances one fixed step of config().dt.
  StepStatus Step();
  double time() const;            // [s]
  int64_t step_count() const;
  /// Narrowphase calls of convex pairs skipped because a distance bound proved the pair apart
  /// (WorldConfig::skip_separated_pairs), all steps together.
  int64_t skipped_pair_checks() const;
  /// The constraint solver's PGS sweeps so far, all steps and all of a step's solver calls together.
  int64_t solver_sweeps() const;
  bool failed() const;
  const std::string& failure() const;

  int num_bodies() const;
  const RobotModel& model(int body) const;
  bool is_multibody(int body) const;

  /// Pose of a URDF link frame in the world.
  Eigen::Isometry3d LinkPose(int body, int link) const;
  /// Linear velocity of the body's (group's) COM and angular velocity, world frame [m/s], [rad/s].
  Eigen::Vector3d LinkComLinearVelocity(int body, int link) const;
  Eigen::Vector3d LinkAngularVelocity(int body, int link) const;
  /// World position of the COM of the rigid group holding `link` [m].
  Eigen::Vector3d LinkGroupCom(int body, int link) const;

  /// The top link of the rigid group (links welded by fixed joints) holding `link`; contact
  /// points name links this way.
  int LinkGroupRoot(int body, int link) const;

  /// Joint positions/velocities of the movable joints in RobotModel::MovableJoints() order.
  std::vector<double> JointPositions(int body) const;
  std::vector<double> JointVelocities(int body) const;
  /// Position [rad] or [m] / velocity [rad/s] or [m/s] of movable joint k alone; no allocation.
  double JointPosition(int body, int k) const;
  double JointVelocity(int body, int k) const;
  /// Teleports joints (positions, and velocities if given); for set-up, not control.
  void ResetJointState(int body, const std::vector<double>& q, const std::vector<double>& qd = {});
  /// Teleports a free body (root link frame) and sets its velocity to zero.
  void ResetBodyPose(int body, const Eigen::Isometry3d& X_WR);
  /// Moves the base of a fixed-base multibody kinematically: its root link frame goes to X_WR
  /// with the given velocity of the root frame origin and angular velocity (world frame), and
  /// the links follow. For an arm driven along its servo trajectory.
  void SetBaseMotion(int body, const Eigen::Isometry3d& X_WR, const Eigen::Vector3d& v_W,
                     const Eigen::Vector3d& w_W);
  /// Gravity on one free body (e.g. zero while a person holds it) [m/s^2].
  void SetBodyGravity(int body, const Eigen::Vector3d& gravity);
  /// Sets the spinning (torsional) friction length of the collider of `link`'s group [m].
  void SetSpinningFriction(int body, int link, double spinning);
  /// Casts rays from[i] -> from[i] + length * direction against one body only and writes each
  /// hit distance [m] (or +inf) into distances[i]; no allocation.
  void RayDistances(int body, const Eigen::Vector3d* from, int count, const Eigen::Vector3d& direction,
                    double length, double* distances) const;

  /// Sets the servo of movable joint k (MovableJoints() order). Mimic joints are constrained
  /// to their leader and take no servo.
  void SetJointServo(int body, int k, const JointServoCommand& command);

  /// Contact points between two bodies after the last step (every manifold point); body -1
  /// is the static world (the ground plane).
  std::vector<ContactPoint> Contacts(int body_a, int body_b) const;
  /// The same points, in the same order, handed to `visit(const ContactPoint&)` one by one; no
  /// allocation (for per-step code).
  template <class Visitor>
  void ForEachContact(int body_a, int body_b, Visitor&& visit) const {
    using V = std::remove_reference_t<Visitor>;
    VisitContacts(body_a, body_b, [](const ContactPoint& c, void* v) { (*static_cast<V*>(v))(c); },
                  const_cast<void*>(static_cast<const void*>(&visit)));
  }

 private:
  void VisitContacts(int body_a, int body_b, void (*visit)(const ContactPoint&, void*), void* context) const;

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace slip
