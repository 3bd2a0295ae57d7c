#include "engine/scenario/scene_run.h"

#include <chrono>
#include <cmath>
#include <cstring>

#include "engine/core/config_error.h"
#include "engine/sim/model_assembly.h"
#include "engine/sim/object_defaults.h"
#include "engine/sim/urdf_loader.h"

namespace slip {
namespace {

Eigen::Isometry3d YawPose(const Eigen::Vector3d& xyz, double yaw) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X.translation() = xyz;
  return X;
}

// rotation angle of R about the unit axis a (signed, via the swing-twist split) [rad]
double TwistAngle(const Eigen::Matrix3d& R, const Eigen::Vector3d& a) {
  const Eigen::Quaterniond q(R);
  const double along = q.vec().dot(a);
  return 2.0 * std::atan2(along, q.w());
}

}  // namespace

SceneRun::SceneRun(const SceneConfig& config) : config_(config) {
  world_ = std::make_unique<World>(config_.world);
  if (config_.ground) world_->AddGroundPlane(0.0);

  if (config_.arm) {
    const ArmConfig& arm = *config_.arm;
    std::shared_ptr<const RobotModel> robot = LoadUrdf(arm.urdf);
    const size_t n_arm = robot->MovableJoints().size();
    if (config_.gripper) robot = AttachModel(*robot, config_.gripper->mount_link, *LoadUrdf(config_.gripper->urdf));
    robot_body_ = world_->AddModel(robot, YawPose(arm.base_xyz, arm.base_yaw));

    const std::vector<int> movable = robot->MovableJoints();
    ArmServoConfig servo;
    servo.control_period = 1.0 / arm.control_rate_hz;
    servo.acceleration_limit = arm.acceleration_limit;
    for (size_t k = 0; k < n_arm; ++k) {
      arm_joints_.push_back(static_cast<int>(k));
      servo.velocity_limits.push_back(robot->joints[movable[k]].velocity_limit);
      servo.effort_limits.push_back(robot->joints[movable[k]].effort_limit);
    }
    if (!arm.initial_joints.empty() && arm.initial_joints.size() != n_arm)
      ThrowConfigError({config_.file, 0, "key", "initial_joints_deg"},
                       "expected " + std::to_string(n_arm) + " values", "one per arm joint, RTDE order");
    std::vector<double> q(movable.size(), 0.0);
    for (size_t k = 0; k < arm.initial_joints.size(); ++k) q[k] = arm.initial_joints[k];
    // the finger servo pushes its own finger and, through the mimic gears, the others: it needs
    // (1 + sum of |multipliers|) times the per-finger grip force
    for (size_t k = n_arm; k < movable.size(); ++k) {
      const JointModel& j = robot->joints[movable[k]];
      if (!j.mimic && finger_joint_ < 0) finger_joint_ = static_cast<int>(k);
      if (j.mimic) finger_force_share_ += std::abs(j.mimic->multiplier);
    }
    servo_ = std::make_unique<ArmServo>(servo);
    servo_->Reset(std::vector<double>(q.begin(), q.begin() + static_cast<long>(n_arm)));
    if (!arm.target_joints.empty()) {
      if (arm.target_joints.size() != n_arm)
        ThrowConfigError({config_.file, 0, "key", "target_joints_deg"},
                         "expected " + std::to_string(n_arm) + " values", "one per arm joint, RTDE order");
      servo_->CommandPosition(arm.target_joints);
    }
    pad_links_[0] = robot->FindLink("pad_0");
    pad_links_[1] = robot->FindLink("pad_1");

    // open the fingers just enough for the objects that start in the grasp
    double opening_per_finger = 0.0;  // finger joint value at first contact [m]
    for (const ObjectConfig& o : config_.objects) {
      if (!o.in_grasp) continue;
      const auto model = LoadObjectUrdf(o.urdf);
      if (!model->object || !(model->object->surface_radius > 0.0))
        ThrowConfigError({o.urdf, 0, "", ""}, "in_grasp needs object.surface_radius_mm in the contact sidecar",
                         "see assets/README.md");
      if (finger_joint_ < 0 || pad_links_[0] < 0 || pad_links_[1] < 0)
        ThrowConfigError({config_.gripper ? config_.gripper->urdf : config_.file, 0, "", ""},
                         "the gripper has no pad_0/pad_1 frames or actuated finger joint",
                         "see assets/robots/robotiq_2f85_tactile");
      const JointModel& finger = robot->joints[movable[finger_joint_]];
      opening_per_finger = std::max(0.0, finger.upper - model->object->surface_radius);
    }
    for (size_t k = n_arm; k < movable.size(); ++k) {
      const JointModel& j = robot->joints[movable[k]];
      q[k] = j.mimic ? j.mimic->multiplier * opening_per_finger + j.mimic->offset : opening_per_finger;
    }
    world_->ResetJointState(robot_body_, q);
  }

  for (const ObjectConfig& o : config_.objects) {
    const auto model = o.in_grasp ? LoadObjectUrdf(o.urdf) : LoadUrdf(o.urdf);
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = o.xyz;
    const int body = world_->AddModel(model, X);
    object_bodies_.push_back(body);
    if (o.in_grasp) PlaceInGrasp(body, o);
    X_pads_object0_.push_back(Eigen::Isometry3d::Identity());
  }
  // reference poses of the objects relative to the pads
  for (size_t i = 0; i < object_bodies_.size(); ++i) {
    if (pad_links_[0] < 0) continue;
    const RobotModel& m = world_->model(object_bodies_[i]);
    const int grasp = m.object ? m.FindLink(m.object->grasp_frame) : m.root;
    X_pads_object0_[i] = PadMidFrame().inverse() * world_->LinkPose(object_bodies_[i], grasp < 0 ? m.root : grasp);
  }
}

SceneRun::~SceneRun() = default;

Eigen::Isometry3d SceneRun::PadMidFrame() const {
  // origin between the pad surfaces, x from pad 0 toward pad 1, z = pad 0's +y (along the pad)
  const Eigen::Isometry3d X0 = world_->LinkPose(robot_body_, pad_links_[0]);
  const Eigen::Isometry3d X1 = world_->LinkPose(robot_body_, pad_links_[1]);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d x = X0.linear().col(2);
  const Eigen::Vector3d z = (X0.linear().col(1) - X0.linear().col(1).dot(x) * x).normalized();
  X.linear().col(0) = x;
  X.linear().col(1) = z.cross(x);
  X.linear().col(2) = z;
  X.translation() = 0.5 * (X0.translation() + X1.translation());
  return X;
}

void SceneRun::PlaceInGrasp(int body, const ObjectConfig& object) {
  const RobotModel& m = world_->model(body);
  const int grasp = m.FindLink(m.object->grasp_frame);
  const Eigen::Isometry3d pads = PadMidFrame();
  // grasp x along the grasp axis, grasp z upright (against gravity, projected off the axis)
  const Eigen::Vector3d x = pads.linear().col(0);
  Eigen::Vector3d up = -config_.world.gravity.normalized();
  up = up - up.dot(x) * x;
  if (up.norm() < 1e-6)
    ThrowConfigError({config_.file, 0, "key", "in_grasp"}, "the grasp axis is vertical: '" + object.urdf +
                     "' cannot stand upright in it", "turn the wrist so the fingers close horizontally");
  Eigen::Isometry3d X_WG = Eigen::Isometry3d::Identity();
  X_WG.linear().col(0) = x;
  X_WG.linear().col(2) = up.normalized();
  X_WG.linear().col(1) = X_WG.linear().col(2).cross(x);
  X_WG.translation() = pads.translation();
  world_->ResetBodyPose(body, X_WG * m.LinkPoseInRoot(grasp).inverse());
}

void SceneRun::HashState() {
  // FNV-1a over the raw bytes of every body's root pose
  auto mix = [this](double v) {
    unsigned char bytes[sizeof(double)];
    std::memcpy(bytes, &v, sizeof(double));
    for (unsigned char b : bytes) {
      hash_ ^= b;
      hash_ *= 1099511628211ull;
    }
  };
  for (int b = 0; b < world_->num_bodies(); ++b) {
    const RobotModel& m = world_->model(b);
    for (size_t l = 0; l < m.links.size(); ++l) {
      const Eigen::Isometry3d X = world_->LinkPose(b, static_cast<int>(l));
      for (int i = 0; i < 3; ++i) mix(X.translation()(i));
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) mix(X.linear()(r, c));
    }
  }
}

StepStatus SceneRun::Step() {
  const double dt = config_.world.dt;
  if (servo_) {
    servo_->Advance(dt);
    const auto& q_ref = servo_->reference_position();
    const auto& qd_ref = servo_->reference_velocity();
    for (size_t k = 0; k < arm_joints_.size(); ++k) {
      JointServoCommand c;
      c.position = q_ref[k];
      c.velocity = qd_ref[k];
      c.max_effort = servo_->config().effort_limits[k];
      world_->SetJointServo(robot_body_, arm_joints_[k], c);
    }
    if (finger_joint_ >= 0 && config_.gripper) {
      // squeeze: drive toward closed, bounded by the grip force
      JointServoCommand c;
      c.position = world_->model(robot_body_).joints[world_->model(robot_body_).MovableJoints()[finger_joint_]].upper;
      c.velocity = 0.0;
      c.position_gain = 0.05;
      c.max_effort = config_.gripper->grip_force * finger_force_share_;
      world_->SetJointServo(robot_body_, finger_joint_, c);
    }
  }
  const StepStatus status = world_->Step();
  if (servo_) {
    const auto q = world_->JointPositions(robot_body_);
    for (size_t k = 0; k < arm_joints_.size(); ++k)
      max_tracking_error_ =
          std::max(max_tracking_error_, std::abs(q[arm_joints_[k]] - servo_->reference_position()[k]));
  }
  HashState();
  return status;
}

RunSummary SceneRun::Run() {
  RunSummary s;
  s.scene = config_.name;
  s.seed = config_.seed;
  const auto start = std::chrono::steady_clock::now();
  const auto steps = static_cast<int64_t>(std::llround(config_.duration / config_.world.dt));
  for (int64_t i = 0; i < steps; ++i)
    if (Step() == StepStatus::kFailed) break;
  s.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  s.sim_time = world_->time();
  s.steps = world_->step_count();
  s.real_time_factor = s.wall_time > 0.0 ? s.sim_time / s.wall_time : 0.0;
  s.failed = world_->failed();
  s.failure = world_->failure();
  s.max_tracking_error = max_tracking_error_;
  s.trajectory_hash = hash_;
  if (robot_body_ >= 0) {
    const auto q = world_->JointPositions(robot_body_);
    for (int k : arm_joints_) s.final_joints.push_back(q[k]);
  }
  for (size_t i = 0; i < object_bodies_.size(); ++i) {
    const int b = object_bodies_[i];
    const RobotModel& m = world_->model(b);
    ObjectReport r;
    r.name = m.name;
    r.final_position_W = world_->LinkGroupCom(b, m.root);
    if (pad_links_[0] >= 0) {
      const int grasp = m.object ? m.FindLink(m.object->grasp_frame) : m.root;
      const Eigen::Isometry3d rel = PadMidFrame().inverse() * world_->LinkPose(b, grasp < 0 ? m.root : grasp);
      const Eigen::Isometry3d change = X_pads_object0_[i].inverse() * rel;
      r.slip_distance = (rel.translation() - X_pads_object0_[i].translation()).norm();
      r.rotation_in_grasp = TwistAngle(change.linear(), X_pads_object0_[i].linear().transpose() * Eigen::Vector3d::UnitX());
      // contacts name the top link of each rigid group: the finger carrying the pad
      for (int p = 0; p < 2; ++p) {
        const int finger = world_->LinkGroupRoot(robot_body_, pad_links_[p]);
        for (const ContactPoint& c : world_->Contacts(robot_body_, b))
          if (c.link_a == finger) r.pad_normal_force[p] += c.normal_force;
      }
    }
    s.objects.push_back(r);
  }
  return s;
}

}  // namespace slip
