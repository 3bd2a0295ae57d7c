#pragma once
// The paper's set-up as one simulated rig: a UR5 driven kinematically along its servo
// trajectory, the 2F-85-like gripper (a dynamic multibody: its fingers, the register model
// and compliant pads), one object held at its grasp frame, the tactile fingertips and the
// ground-truth angle. The physics of the grasp (pad forces, friction, slip) is fully dynamic.
//
// Contact model (see README "Contact model"): each pad touches the object at one point on the
// grasp axis (the pad's collision shape is a sphere whose apex is the pad centre), so Bullet's
// manifold adds no torsion of its own; the torsional friction of the contact patch is solved
// by Bullet's spinning-friction row, its limit set each step from the pads' rubber law
// (engine/core/rubber_pad_friction.h): the static limit mu_s N r_mean while the patch sticks,
// mu(v) N r_mean once it slides (breakaway to kappa mu_s, rising with the slip speed v), both
// shrunk by the tangential load the pad carries (elliptic limit surface).

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/robot_description.h"
#include "engine/core/rubber_pad_friction.h"
#include "engine/core/ur_kinematics.h"
#include "engine/sim/arm_servo.h"
#include "engine/sim/grasp_angle_sensor.h"
#include "engine/sim/pad_compliance.h"
#include "engine/sim/robotiq_gripper_model.h"
#include "engine/sim/world.h"
#include "engine/tactile/tactile_sensor.h"

namespace slip {

struct SlipRigConfig {
  WorldConfig world;                       // 1 ms step, at most 100 PGS iterations (warm-started, the
                                           // pinch converges in one or two; from zero, a cap of 50 binds
                                           // and moves the grid-searched openings by a unit)
  std::string arm_urdf;                    // default: assets/robots/ur5/ur5.urdf
  std::string gripper_urdf;                // default: assets/robots/robotiq_2f85_tactile/...
  std::string object_urdf;                 // required
  Eigen::Vector3d tool_position{0.45, 0.11, 0.35};  // tool0 in the arm base frame at the start [m]
  double object_tilt = 0.0;                // the object starts turned this far from upright in the grasp [rad]
  double grasp_offset = 0.0;               // grasp this far up the object's long axis from its grasp frame [m]
                                           // (pivot() quantities stay those of the nominal grasp frame)
  double friction_scale = 1.0;             // scales the object's Coulomb and torsional friction [-]
  bool limit_surface = true;               // couple torsion to the tangential load (off: independent limits)
  double control_rate_hz = 125.0;          // UR CB3 cycle
  RobotiqGripperConfig gripper;
  PadComplianceConfig pad;
  SurfaceComplianceConfig soft_surface{0.0004, 10.0};  // deformable objects' skin (rigid ones: none)
  /// The pads' sliding law; unset: the object's sidecar `rubber` block, else the gripper pads', else
  /// RubberPadFriction's defaults.
  std::optional<RubberPadFriction> rubber;
  // the patch counts as sticking below this slip speed at its mean radius (the solver's creep while
  // the friction row holds stays far below it) [m/s]
  double stick_speed = 1e-4;
  TactileSettings tactile;
  AccelerometerLabelConfig label;
  uint64_t seed = 1;
};

/// Per-step quantities for recorders and metrics (ground truth included: never for controllers).
struct SlipRigTruth {
  double time = 0.0;                       // [s]
  double angle = 0.0;                      // true in-hand angle [rad], unwrapped
  double label_angle = 0.0;                // accelerometer-model label [rad]
  double angular_velocity = 0.0;           // about the grasp axis, relative to the gripper [rad/s]
  std::array<double, 2> normal_force{};    // per pad [N]
  std::array<double, 2> tangential_force{};  // shear each pad carries in its plane (friction) [N]
  double slip_distance = 0.0;              // grasp point moved along the pads [m]
};

/// What a hand check of the pivot needs (the pivot model of engine/README.md "Physics notes").
struct PivotQuantities {
  double mass = 0.0;                       // [kg]
  double com_distance = 0.0;               // COM from the grasp axis [m]
  double inertia_about_axis = 0.0;         // I_com + m d^2 about the grasp axis [kg m^2]
  double friction = 0.0;                   // combined pad x object Coulomb coefficient [-]
  double patch_mean_radius = 0.0;          // r_mean of the object's contact patch (its torsion radius) [m]
  RubberPadFriction rubber;                // the pads' law
  bool limit_surface = true;               // torsion coupled to the tangential load
  /// Static torsional limit of one pad at normal force N [N m] = friction * N * r_mean (no shear).
  double TorsionalLimit(double normal_force) const { return friction * normal_force * patch_mean_radius; }
};

class SlipRig {
 public:
  explicit SlipRig(const SlipRigConfig& config);
  ~SlipRig();

  // commands (what the paper's procedure or a controller does)
  void CommandGripper(uint8_t position, uint8_t speed, uint8_t force);
  void CommandGripperForce(double newtons_per_finger);
  /// servoj: moves the arm to joint targets [rad] (RTDE order) at the servo's speed/acceleration
  /// limits; the latest target is taken at each UR control cycle. Until the first, the arm holds
  /// its start joints. (A tool rotation becomes joint targets robot-side: ToolRotationServo.)
  void CommandJointTargets(const std::array<double, 6>& q);
  /// While held, gravity does not act on the object (a person holds it until the grasp closes).
  void HoldObject(bool held);

  /// One physics step: arm servo, gripper drive, contact torsion, world step, tactile, truth.
  StepStatus Step();

  // observation (what the real robot provides)
  const RobotiqGripperStatus& gripper_status() const { return gripper_.status(); }
  const TactileSensor& tactile() const { return *tactile_; }
  const std::vector<double>& arm_joints() const;
  const std::vector<double>& arm_joint_velocities() const;  ///< [rad/s]
  const UrKinematics& kinematics() const { return kinematics_; }
  /// The pads' midpoint frame in tool0 (x = grasp axis, z = upright in the slip pose) [m].
  const Eigen::Isometry3d& X_tool_pads() const { return X_tool_pads_; }
  /// tool0 in the arm base at the start, as configured (the arm base is the world origin) [m].
  const Eigen::Isometry3d& X_base_tool_start() const { return X_W_tool_start_; }
  /// The arm and gripper as built: joint limits and speed from the arm's URDF, the servo's
  /// acceleration limit and control rate, the tactile frame rate, the grasp frame X_tool_pads().
  /// (tick_rate_hz is the caller's: the rig has no control tick of its own.)
  const RobotDescription& description() const { return description_; }
  /// True when the next Step starts a UR control cycle (it takes the latest joint target then).
  bool ArmCycleDue() const;
  int gripper_body() const { return gripper_body_; }
  int object_body() const { return object_body_; }
  /// The arm is kinematic (not a World body): its model and its links' poses in the world (the
  /// arm base sits at the world origin) at the servo's current joints, for rendering.
  const RobotModel& arm_model() const { return *arm_; }
  Eigen::Isometry3d ArmLinkPose(int link) const;

  // ground truth (recorders and metrics only)
  const SlipRigTruth& truth() const { return truth_; }
  const PivotQuantities& pivot() const { return pivot_; }
  const RobotModel& object_model() const { return *object_; }
  World& world() { return *world_; }
  const World& world() const { return *world_; }
  double time() const { return world_->time(); }
  const SlipRigConfig& config() const { return config_; }

 private:
  void DriveArm();
  void DriveFingers();
  void ApplyContactTorsion();
  void UpdateTactileAndTruth();
  Eigen::Isometry3d GraspFrameInWorld() const;

  SlipRigConfig config_;
  std::unique_ptr<World> world_;
  std::shared_ptr<const RobotModel> arm_;
  std::shared_ptr<const RobotModel> object_;
  UrKinematics kinematics_;
  std::unique_ptr<ArmServo> servo_;
  RobotiqGripperModel gripper_;
  std::unique_ptr<TactileSensor> tactile_;
  GraspAngleSensor angle_sensor_;
  AccelerometerLabelModel label_model_;
  PivotQuantities pivot_;
  SlipRigTruth truth_;

  int gripper_body_ = -1, object_body_ = -1;
  int arm_tool_link_ = -1;
  int pad_links_[2] = {-1, -1};
  int finger_groups_[2] = {-1, -1};        // link naming the finger's rigid group in contacts
  int object_grasp_link_ = -1;
  double finger_upper_ = 0.0;              // finger joint value with the pads touching [m]
  double follower_share_ = 1.0;            // 1 + sum |mimic multipliers|
  Eigen::Isometry3d X_W_tool_start_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_tool_pads_ = Eigen::Isometry3d::Identity();   // pad mid frame in tool0 (fingers closed on the object)
  Eigen::Isometry3d X_W_base_prev_ = Eigen::Isometry3d::Identity();  // gripper base, latest step
  Eigen::Vector3d base_velocity_ = Eigen::Vector3d::Zero();          // of the base origin [m/s]
  Eigen::Vector3d base_omega_ = Eigen::Vector3d::Zero();             // [rad/s]
  bool has_joint_targets_ = false;         // a servoj target was commanded (else: hold the start)
  std::array<double, 6> joint_targets_{};  // [rad]
  // preallocated at construction so a step allocates nothing
  std::vector<int> arm_movable_;           // the arm's movable joints (RobotModel::MovableJoints)
  std::vector<double> arm_q_all_;          // every arm joint's value, for its forward kinematics [rad]
  Eigen::Isometry3d X_W_tool_ = Eigen::Isometry3d::Identity();  // tool0 at arm_q_all_
  bool tool_pose_known_ = false;
  std::vector<double> servo_target_;       // joint_targets_ as the servo takes them [rad]
  RobotDescription description_;
  double next_control_tick_ = 0.0;         // [s]
  double next_gap_time_ = 0.0;             // [s]
  std::array<Eigen::Vector3d, kTaxelsPerPad> taxel_points_[2];
  PadContactInput pad_input_[2];
  SurfaceComplianceConfig surface_;        // the object's skin in series with the pads
  double spinning_friction_ = 0.0;         // the object's patch torsion length, uncoupled [m]
  double pad_friction_ = 1.0;              // the pads' Coulomb coefficient [-]
  bool patch_sticking_ = true;             // the patches stick (static limit) rather than slide
  RubberPadFriction rubber_;               // the sliding law in use
  std::array<double, 2> tangential_force_{};  // friction force each pad carries [N]
};

/// The rig's arm and gripper from their URDFs alone, before a rig is built: as SlipRig::description()
/// (the grasp frame from the gripper's pad frames with the fingers open; the built rig's agrees within
/// rounding). Throws ConfigError when a URDF does not load or lacks what the rig needs.
RobotDescription DescribeSlipRig(const SlipRigConfig& config);

/// The config with the bundled UR5 and 2F-85 where it names no arm or gripper URDF.
SlipRigConfig WithDefaultRobots(SlipRigConfig config);

/// The bundled object URDF for an id (train_a, train_b, object_3..8), or the argument itself if it
/// is a path to a file. Throws ConfigError for an unknown id.
std::string ResolveObjectUrdf(const std::string& name_or_file);

}  // namespace slip
