#include "engine/sim/slip_rig.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "engine/core/config_error.h"
#include "engine/core/grasp_frame.h"
#include "engine/core/pivot_model.h"
#include "engine/sim/object_defaults.h"
#include "engine/sim/palm_clearance.h"
#include "engine/sim/rigid_body_groups.h"
#include "engine/sim/urdf_loader.h"
#include "slip_build_info.h"

namespace slip {
namespace {

constexpr double kRayBackoff = 0.005;      // rays start this far behind the pad surface [m]
constexpr double kRayLength = 0.035;       // [m]

std::string AssetPath(const std::string& relative) { return std::string(SLIP_SOURCE_DIR) + "/assets/" + relative; }

// tool0 in the arm base at the start: approach +x, fingers closing along y, grasp axis horizontal
Eigen::Isometry3d StartToolPose(const SlipRigConfig& config) {
  Eigen::Isometry3d X_B_tool = Eigen::Isometry3d::Identity();
  X_B_tool.linear() << 0, 0, 1, 0, 1, 0, -1, 0, 0;
  X_B_tool.translation() = config.tool_position;
  return X_B_tool;
}

void CheckArm(const RobotModel& arm, const std::string& file) {
  if (arm.FindLink("tool0") < 0 || arm.MovableJoints().size() != 6)
    ThrowConfigError({file, 0, "", ""}, "the slip rig needs a 6-joint UR arm with a tool0 frame",
                     "use assets/robots/ur5/ur5.urdf");
}

void CheckGripper(const RobotModel& gripper, const std::string& file) {
  if (gripper.FindLink("pad_0") < 0 || gripper.FindLink("pad_1") < 0 || gripper.MovableJoints().empty())
    ThrowConfigError({file, 0, "", ""}, "gripper without pad_0/pad_1 frames or finger joint",
                     "see assets/robots/robotiq_2f85_tactile");
}

// what the rig's arm and servo give a robot description: the URDF's joint limits and speeds, the
// servo's acceleration limit and cycle, the tactile frame rate
RobotDescription ArmDescription(const SlipRigConfig& config, const RobotModel& arm, double acceleration_limit) {
  RobotDescription d;
  std::array<ArmJointLimits, kArmJoints> limits;
  const std::vector<int> movable = arm.MovableJoints();
  for (int j = 0; j < kArmJoints; ++j) {
    const JointModel& joint = arm.joints[movable[j]];
    limits[j] = {joint.lower, joint.upper, joint.velocity_limit};
  }
  SetArmJointLimits(d, limits);
  d.joint_acceleration_limit = acceleration_limit;
  d.arm_control_rate_hz = config.control_rate_hz;
  d.tactile_rate_hz = config.tactile.frame_rate_hz;
  return d;
}

Eigen::Vector3d AngularVelocity(const Eigen::Matrix3d& R_prev, const Eigen::Matrix3d& R_next, double dt) {
  const Eigen::AngleAxisd aa(R_next * R_prev.transpose());
  return aa.axis() * aa.angle() / dt;
}

struct BodyGroupMass {
  double mass = 0.0;                // [kg]
  double com_distance = 0.0;        // [m]
  double inertia_about_axis = 0.0;  // [kg m^2]
};

// mass properties of a single-body object about the x axis of its grasp frame
BodyGroupMass ObjectMassAbout(const RobotModel& model, int grasp_link) {
  const BodyGroup g = GroupRigidBodies(model)[0];
  const Eigen::Isometry3d X_RG = model.LinkPoseInRoot(grasp_link);
  const Eigen::Vector3d a = X_RG.linear().col(0);
  const Eigen::Vector3d r = g.X_RC.translation() - X_RG.translation();
  BodyGroupMass out;
  out.mass = g.mass;
  out.com_distance = (r - r.dot(a) * a).norm();
  const Eigen::Matrix3d I = g.X_RC.linear() * g.principal_inertia.asDiagonal() * g.X_RC.linear().transpose();
  out.inertia_about_axis = a.dot(I * a) + g.mass * out.com_distance * out.com_distance;
  return out;
}

}  // namespace

SlipRigConfig WithDefaultRobots(SlipRigConfig config) {
  if (config.arm_urdf.empty()) config.arm_urdf = AssetPath("robots/ur5/ur5.urdf");
  if (config.gripper_urdf.empty()) config.gripper_urdf = BundledGripperUrdf();
  return config;
}

std::string ResolveObjectUrdf(const std::string& name_or_file) {
  std::error_code ec;
  if (std::filesystem::is_regular_file(name_or_file, ec)) return name_or_file;
  const std::string bundled = AssetPath("objects/" + name_or_file + "/" + name_or_file + ".urdf");
  if (std::filesystem::is_regular_file(bundled, ec)) return bundled;
  ThrowConfigError({name_or_file, 0, "", ""}, "no such object or file",
                   "use an id from `slipsim objects` or a path to an object URDF");
}

RobotDescription DescribeSlipRig(const SlipRigConfig& config_in) {
  const SlipRigConfig config = WithDefaultRobots(config_in);
  UrdfLoadOptions frames_only;
  frames_only.load_meshes = false;
  frames_only.load_contact_sidecar = false;
  const auto arm = LoadUrdf(config.arm_urdf, frames_only);
  CheckArm(*arm, config.arm_urdf);
  const auto gripper = LoadUrdf(config.gripper_urdf, frames_only);
  CheckGripper(*gripper, config.gripper_urdf);
  RobotDescription d = ArmDescription(config, *arm, ArmServoConfig{}.acceleration_limit);
  // the gripper's root sits on tool0; fingers open; upright = against gravity at the start pose
  const Eigen::Vector3d up_T = StartToolPose(config).linear().transpose() * -config.world.gravity.normalized();
  d.X_tool_grasp = GraspFrameFromPads(gripper->LinkPoseInRoot(gripper->FindLink("pad_0")),
                                      gripper->LinkPoseInRoot(gripper->FindLink("pad_1")), up_T);
  return d;
}

SlipRig::SlipRig(const SlipRigConfig& config)
    : config_(WithDefaultRobots(config)), gripper_(config.gripper), label_model_(config.label) {
  world_ = std::make_unique<World>(config_.world);
  world_->AddGroundPlane(0.0);

  // arm: initial joints from the closed-form IK of the start tool pose
  arm_ = LoadUrdf(config_.arm_urdf);
  CheckArm(*arm_, config_.arm_urdf);
  arm_tool_link_ = arm_->FindLink("tool0");
  arm_movable_ = arm_->MovableJoints();
  arm_q_all_.assign(arm_->joints.size(), 0.0);
  servo_target_.assign(arm_movable_.size(), 0.0);
  const Eigen::Isometry3d X_B_tool = StartToolPose(config_);
  JointVector q_ref;
  q_ref << 0.0, -M_PI / 2, M_PI / 2, -M_PI / 2, -M_PI / 2, 0.0;
  const auto q0 = kinematics_.InverseNearest(X_B_tool, q_ref);
  if (!q0)
    ThrowConfigError({config_.arm_urdf, 0, "", ""}, "start tool pose out of reach",
                     "move tool_position closer to the base");
  ArmServoConfig servo;
  servo.control_period = 1.0 / config_.control_rate_hz;
  for (int k : arm_movable_) {
    servo.velocity_limits.push_back(arm_->joints[k].velocity_limit);
    servo.effort_limits.push_back(arm_->joints[k].effort_limit);
  }
  servo_ = std::make_unique<ArmServo>(servo);
  description_ = ArmDescription(config_, *arm_, servo.acceleration_limit);
  servo_->Reset(std::vector<double>(q0->data(), q0->data() + 6));
  X_W_tool_start_ = X_B_tool;  // arm base at the world origin

  // gripper on the tool flange, fingers on the object's surface
  const auto gripper_model = LoadUrdf(config_.gripper_urdf);
  CheckGripper(*gripper_model, config_.gripper_urdf);
  gripper_body_ = world_->AddModel(gripper_model, X_W_tool_start_);
  X_W_base_prev_ = X_W_tool_start_;
  pad_links_[0] = gripper_model->FindLink("pad_0");
  pad_links_[1] = gripper_model->FindLink("pad_1");
  const auto movable = gripper_model->MovableJoints();
  finger_upper_ = gripper_model->joints[movable[0]].upper;
  for (size_t k = 1; k < movable.size(); ++k)
    if (gripper_model->joints[movable[k]].mimic) follower_share_ += std::abs(gripper_model->joints[movable[k]].mimic->multiplier);
  for (int p = 0; p < 2; ++p) finger_groups_[p] = world_->LinkGroupRoot(gripper_body_, pad_links_[p]);

  // object: torsional friction of its patch, placed upright with its grasp frame between the pads
  const auto object = LoadObjectUrdf(config_.object_urdf);
  if (!object->object)
    ThrowConfigError({ContactSidecarPath(config_.object_urdf), 0, "key", "object"},
                     "the object needs an object block naming its grasp_frame",
                     "see assets/README.md (contact sidecar)");
  object_grasp_link_ = object->FindLink(object->object->grasp_frame);
  const LinkModel& body = object->links[object->root];
  const double patch_w = body.material.patch_width, patch_l = body.material.patch_length;
  if (!(patch_w > 0.0 && patch_l > 0.0))
    ThrowConfigError({ContactSidecarPath(config_.object_urdf), 0, "link", body.name},
                     "no contact patch", "give patch_length_mm and patch_width_mm");
  // the pad frame hangs on the pad link, which carries the contact material
  const int pad_joint = gripper_model->ParentJointOf(pad_links_[0]);
  const int pad_link = pad_joint < 0 ? pad_links_[0] : gripper_model->joints[pad_joint].parent;
  pad_friction_ = gripper_model->links[pad_link].material.lateral_friction;
  pivot_.friction = pad_friction_ * body.material.lateral_friction * config_.friction_scale;
  // the sliding law: the config's, else the object's, else the pads', else the defaults
  const ContactMaterial& pad_material = gripper_model->links[pad_link].material;
  rubber_ = config_.rubber                ? *config_.rubber
            : body.material.rubber        ? *body.material.rubber
            : pad_material.rubber         ? *pad_material.rubber
                                          : RubberPadFriction{};
  CheckRubberPadFriction(rubber_);
  pivot_.rubber = rubber_;
  pivot_.limit_surface = config_.limit_surface;
  if (object->object->deformable || body.material.deformable) surface_ = config_.soft_surface;
  // the pad-object contact is rigid in Bullet: every compliance lives in the drive's series law
  auto rigid_contact = std::make_shared<RobotModel>(*object);
  for (LinkModel& l : rigid_contact->links) {
    l.material.contact_stiffness = 0.0;
    l.material.contact_damping = 0.0;
    l.material.lateral_friction *= config_.friction_scale;
    l.material.spinning_friction *= config_.friction_scale;
  }
  object_ = rigid_contact;
  spinning_friction_ = object_->links[object_->root].material.spinning_friction;
  // the torsion radius: the patch's r_mean, or what a sidecar's explicit spinning friction implies
  // (Bullet's limit s_obj mu_pad N = mu N r)
  pivot_.patch_mean_radius = spinning_friction_ > 0.0 && pivot_.friction > 0.0
                                 ? spinning_friction_ * pad_friction_ / pivot_.friction
                                 : RectangleMeanRadius(patch_w, patch_l);

  // fingers open, the object's grasp frame between the pad centres, upright
  std::vector<double> q(movable.size(), 0.0);
  world_->ResetJointState(gripper_body_, q);
  const Eigen::Isometry3d X0 = world_->LinkPose(gripper_body_, pad_links_[0]);
  const Eigen::Isometry3d X1 = world_->LinkPose(gripper_body_, pad_links_[1]);
  // the rig's grasp axis points from pad 1 to pad 0: with the tool of the rig, turning the
  // wrist positively about it swings the object out in front of the fingertips, away from the palm
  const Eigen::Isometry3d X_WG = GraspFrameFromPads(X0, X1, -config_.world.gravity.normalized());
  const Eigen::Vector3d axis = X_WG.linear().col(0);
  const Eigen::Vector3d up = X_WG.linear().col(2);
  Eigen::Isometry3d tilt = Eigen::Isometry3d::Identity();
  tilt.linear() = Eigen::AngleAxisd(config_.object_tilt, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Isometry3d shift(Eigen::Translation3d(0.0, 0.0, -config_.grasp_offset));
  object_body_ = world_->AddModel(object_, X_WG * tilt * shift * object_->LinkPoseInRoot(object_grasp_link_).inverse());
  // close each finger onto the object's surface (found by ray casting, whatever the shape)
  double gap = kRayLength;
  for (const Eigen::Isometry3d& X : {X0, X1}) {
    const Eigen::Vector3d from = X.translation() - kRayBackoff * X.linear().col(2);
    double hit = 0.0;
    world_->RayDistances(object_body_, &from, 1, X.linear().col(2), 0.1, &hit);
    if (!std::isfinite(hit))
      ThrowConfigError({config_.object_urdf, 0, "", ""}, "the object is not between the pads at its grasp frame",
                       "the grasp frame's x axis must cross the object's collision shape");
    gap = std::min(gap, hit - kRayBackoff);
  }
  if (gap < 0.0)
    ThrowConfigError({config_.object_urdf, 0, "", ""},
                     "the object is " + std::to_string(static_cast<int>(std::lround((2.0 * finger_upper_ - 2.0 * gap) * 1e3))) +
                         " mm wide at its grasp frame, more than the gripper's " +
                         std::to_string(static_cast<int>(std::lround(2.0 * finger_upper_ * 1e3))) + " mm stroke",
                     "grasp it where it is narrower");
  const double q_finger = std::min(finger_upper_, gap);
  for (size_t k = 0; k < movable.size(); ++k) {
    const JointModel& j = gripper_model->joints[movable[k]];
    q[k] = j.mimic ? j.mimic->multiplier * q_finger + j.mimic->offset : q_finger;
  }
  world_->ResetJointState(gripper_body_, q);
  gripper_.Reset(2.0 * (finger_upper_ - q_finger));

  X_tool_pads_ = X_W_tool_start_.inverse() * X_WG;
  description_.X_tool_grasp = X_tool_pads_;

  // the hand-check quantities of the pivot
  const BodyGroupMass mp = ObjectMassAbout(*object_, object_grasp_link_);
  pivot_.mass = mp.mass;
  pivot_.com_distance = mp.com_distance;
  pivot_.inertia_about_axis = mp.inertia_about_axis;

  // sensors: the fingertips are stepped at the physics rate
  config_.tactile.input_rate_hz = 1.0 / config_.world.dt;
  tactile_ = std::make_unique<TactileSensor>(config_.tactile, config_.seed);
  label_model_.Reset(config_.seed ^ 0x9e3779b97f4a7c15ull);
  const Eigen::Isometry3d X_WB = world_->LinkPose(gripper_body_, gripper_model->root);
  const Eigen::Isometry3d X_WO = world_->LinkPose(object_body_, object_->root);
  const Eigen::Vector3d long_axis_O = object_->LinkPoseInRoot(object_grasp_link_).linear().col(2);
  angle_sensor_.Reset(X_WB.linear().transpose() * axis, X_WB.linear().transpose() * up, long_axis_O,
                      X_WB.inverse() * X_WO);
  for (int p = 0; p < 2; ++p) {
    for (int i = 0; i < kTaxelsPerPad; ++i) {
      const Eigen::Vector2d c = config_.tactile.layout.centre[i];
      taxel_points_[p][i] = Eigen::Vector3d(c.x(), c.y(), -kRayBackoff);
    }
    pad_input_[p] = PadContactInput::NoContact();
  }
  UpdateTactileAndTruth();
}

SlipRig::~SlipRig() = default;

const std::vector<double>& SlipRig::arm_joints() const { return servo_->reference_position(); }

void SlipRig::CommandGripper(uint8_t position, uint8_t speed, uint8_t force) {
  gripper_.Command(position, speed, force, world_->time());
}

void SlipRig::CommandGripperForce(double newtons_per_finger) { gripper_.CommandForce(newtons_per_finger); }

void SlipRig::CommandJointTargets(const std::array<double, 6>& q) {
  has_joint_targets_ = true;
  joint_targets_ = q;
}

bool SlipRig::ArmCycleDue() const { return world_->time() + 1e-12 >= next_control_tick_; }

const std::vector<double>& SlipRig::arm_joint_velocities() const { return servo_->reference_velocity(); }

Eigen::Isometry3d SlipRig::ArmLinkPose(int link) const {
  std::vector<double> q_all(arm_->joints.size(), 0.0);
  for (size_t k = 0; k < arm_movable_.size(); ++k) q_all[arm_movable_[k]] = servo_->reference_position()[k];
  return arm_->LinkPoseInRoot(link, q_all);
}

void SlipRig::HoldObject(bool held) {
  world_->SetBodyGravity(object_body_, held ? Eigen::Vector3d::Zero() : config_.world.gravity);
}

void SlipRig::DriveArm() {
  const double dt = config_.world.dt;
  const double t = world_->time();
  if (t + 1e-12 >= next_control_tick_) {
    next_control_tick_ += servo_->config().control_period;
    if (has_joint_targets_) {
      std::copy(joint_targets_.begin(), joint_targets_.end(), servo_target_.begin());
      servo_->CommandPosition(servo_target_);
    }
  }
  servo_->Advance(dt);
  // kinematic arm: the gripper base follows the servo reference exactly
  // forward kinematics only when a joint moved (a still arm keeps its tool pose, bit for bit)
  bool moved = !tool_pose_known_;
  for (size_t k = 0; k < arm_movable_.size(); ++k) {
    const double q = servo_->reference_position()[k];
    moved = moved || q != arm_q_all_[arm_movable_[k]];
    arm_q_all_[arm_movable_[k]] = q;
  }
  if (moved) X_W_tool_ = arm_->LinkPoseInRoot(arm_tool_link_, arm_q_all_);
  tool_pose_known_ = true;
  const Eigen::Isometry3d& X_W_tool = X_W_tool_;
  const Eigen::Vector3d v = (X_W_tool.translation() - X_W_base_prev_.translation()) / dt;
  const Eigen::Vector3d w = AngularVelocity(X_W_base_prev_.linear(), X_W_tool.linear(), dt);
  world_->SetBaseMotion(gripper_body_, X_W_tool, v, w);
  base_velocity_ = v;
  base_omega_ = w;
  X_W_base_prev_ = X_W_tool;
}

void SlipRig::DriveFingers() {
  const double dt = config_.world.dt;
  const double q = world_->JointPosition(gripper_body_, 0);
  const double force = 0.5 * (truth_.normal_force[0] + truth_.normal_force[1]);
  // the encoder sees the finger body: the pad surfaces' opening less both pads' compression
  const double surface_opening = 2.0 * (finger_upper_ - q);
  const double measured_opening = surface_opening - 2.0 * SeriesCompression(config_.pad, surface_, force);
  const GripperDrive drive = gripper_.Step(world_->time(), dt, measured_opening, force);
  // the finger body's commanded joint value; the pad spring sits between it and the surface
  const double x_cmd = finger_upper_ - 0.5 * drive.target_opening;
  const double compression = x_cmd - q;
  JointServoCommand c;
  c.position = x_cmd;
  c.velocity = 0.0;
  c.max_effort = follower_share_ *
                 (compression > 0.0 ? std::min(drive.max_force, SeriesForce(config_.pad, surface_, compression)) : drive.max_force);
  world_->SetJointServo(gripper_body_, 0, c);
}

void SlipRig::ApplyContactTorsion() {
  // the torsional limit of the pads as Bullet's spinning friction (limit = s_obj mu_pad N per contact):
  // the rubber law at the patches' state of the last step (sticking or sliding at its spin rate),
  // the tighter of the two pads' limit-surface shares. Inside the solver's friction row the limit
  // can slow the slip down to sticking but never reverse it, so the explicit rate term is stable.
  double per_newton = std::numeric_limits<double>::infinity();  // [m]
  for (int p = 0; p < 2; ++p) {
    PadPatchLoad load;
    load.normal_force = truth_.normal_force[p];
    load.tangential_load = tangential_force_[p];
    load.spin_rate = truth_.angular_velocity;
    load.sticking = patch_sticking_;
    per_newton = std::min(per_newton, PadTorsionPerNewton(rubber_, pivot_.friction, pivot_.patch_mean_radius,
                                                          load, config_.limit_surface));
  }
  world_->SetSpinningFriction(object_body_, object_->root, per_newton / pad_friction_);
}

StepStatus SlipRig::Step() {
  DriveArm();
  DriveFingers();
  ApplyContactTorsion();
  const StepStatus status = world_->Step();
  UpdateTactileAndTruth();
  return status;
}

Eigen::Isometry3d SlipRig::GraspFrameInWorld() const { return world_->LinkPose(object_body_, object_grasp_link_); }

void SlipRig::UpdateTactileAndTruth() {
  const double t = world_->time();
  // normal force per pad from the solver
  std::array<double, 2> normal{};
  std::array<Eigen::Vector3d, 2> tangential{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  world_->ForEachContact(gripper_body_, object_body_, [&](const ContactPoint& c) {
    for (int p = 0; p < 2; ++p)
      if (c.link_a == finger_groups_[p]) {
        normal[p] += c.normal_force;
        tangential[p] += c.friction_force_W;
      }
  });
  for (int p = 0; p < 2; ++p) tangential_force_[p] = tangential[p].norm();

  const Eigen::Isometry3d X_WO = world_->LinkPose(object_body_, object_->root);
  const Eigen::Vector3d com = world_->LinkGroupCom(object_body_, object_->root);
  const Eigen::Vector3d v_obj = world_->LinkComLinearVelocity(object_body_, object_->root);
  const Eigen::Vector3d w_obj = world_->LinkAngularVelocity(object_body_, object_->root);
  const double finger_speed = world_->JointVelocity(gripper_body_, 0);
  const bool refresh = t + 1e-12 >= next_gap_time_;
  if (refresh) next_gap_time_ += 1.0 / config_.tactile.static_refresh_hz;
  for (int p = 0; p < 2; ++p) {
    const Eigen::Isometry3d X_WP = world_->LinkPose(gripper_body_, pad_links_[p]);
    const Eigen::Vector3d n = X_WP.linear().col(2);
    PadContactInput& in = pad_input_[p];
    in.normal_force = normal[p];
    if (refresh) {
      // contact geometry: the object's surface seen from each taxel along the pad normal
      std::array<Eigen::Vector3d, kTaxelsPerPad> from;
      for (int i = 0; i < kTaxelsPerPad; ++i) from[i] = X_WP * taxel_points_[p][i];
      world_->RayDistances(object_body_, from.data(), kTaxelsPerPad, n, kRayLength, in.gap.data());
      for (double& g : in.gap) g -= kRayBackoff;
    }
    // the object's surface velocity relative to the pad at the pad centre, in the pad plane
    const Eigen::Vector3d p_W = X_WP.translation();
    const Eigen::Vector3d v_o = v_obj + w_obj.cross(p_W - com);
    const Eigen::Vector3d v_p = base_velocity_ + base_omega_.cross(p_W - X_W_base_prev_.translation()) +
                                finger_speed * (p == 0 ? n : Eigen::Vector3d(-n));
    const Eigen::Vector3d rel = v_o - v_p;
    in.slip_velocity = Eigen::Vector2d(rel.dot(X_WP.linear().col(0)), rel.dot(X_WP.linear().col(1)));
    in.spin_velocity = (w_obj - base_omega_).dot(n);
  }
  tactile_->Step(t, pad_input_[0], pad_input_[1]);

  // ground truth
  const Eigen::Isometry3d X_WB = X_W_base_prev_;
  truth_.time = t;
  truth_.angle = angle_sensor_.Update(X_WB.inverse() * X_WO);
  truth_.label_angle = label_model_.Label(truth_.angle);
  const Eigen::Vector3d axis = world_->LinkPose(gripper_body_, pad_links_[1]).linear().col(2);
  truth_.angular_velocity = (w_obj - base_omega_).dot(axis);
  patch_sticking_ = std::abs(truth_.angular_velocity) * pivot_.patch_mean_radius < config_.stick_speed;
  truth_.normal_force = normal;
  truth_.tangential_force = tangential_force_;
  const Eigen::Isometry3d X_W_pads = X_WB * X_tool_pads_;
  truth_.slip_distance = (GraspFrameInWorld().translation() - X_W_pads.translation()).norm();
}

}  // namespace slip
