#include "tests/benchmarks/mujoco_pinch_pivot.h"

#include <mujoco/mujoco.h>

#include <cmath>
#include <cstring>
#include <iomanip>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "engine/core/config_error.h"
#include "engine/core/pivot_model.h"
#include "engine/sim/object_defaults.h"
#include "engine/sim/urdf_loader.h"

namespace slip {
namespace {

constexpr const char* kPadFrames[2] = {"pad_0", "pad_1"};
constexpr const char* kModelFile = "pinch_pivot.xml";  // the MJCF's name in MuJoCo's virtual file system

[[noreturn]] void Missing(const std::string& file, const std::string& what) {
  ThrowConfigError({file, 0, "", ""}, what, "the MuJoCo peer needs it");
}

// vectors, rotations and inertias as MJCF writes them
std::string Vec(const Eigen::Vector3d& v) {
  std::ostringstream s;
  s << std::setprecision(17) << v.x() << ' ' << v.y() << ' ' << v.z();
  return s.str();
}
std::string Quat(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  std::ostringstream s;
  s << std::setprecision(17) << q.w() << ' ' << q.x() << ' ' << q.y() << ' ' << q.z();
  return s.str();
}
std::string FullInertia(const Eigen::Matrix3d& I) {
  std::ostringstream s;
  s << std::setprecision(17) << I(0, 0) << ' ' << I(1, 1) << ' ' << I(2, 2) << ' ' << I(0, 1) << ' ' << I(0, 2) << ' '
    << I(1, 2);
  return s.str();
}

// the pad frames in the world (= grasp frame at the start): pad 0 at +x, pad 1 at -x, z inward,
// y up (the pad's length), as slipsim's grasp frame puts them
Eigen::Isometry3d PadPose(int pad, double surface_radius) {
  const double side = pad == 0 ? 1.0 : -1.0;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d z(-side, 0.0, 0.0), y(0.0, 0.0, 1.0);
  X.linear().col(0) = y.cross(z);
  X.linear().col(1) = y;
  X.linear().col(2) = z;
  X.translation() = Eigen::Vector3d(side * surface_radius, 0.0, 0.0);
  return X;
}

Eigen::Matrix3d Rotated(const Eigen::Matrix3d& R, const Eigen::Matrix3d& I) { return R * I * R.transpose(); }

}  // namespace

PinchPeerSpec PinchPeerSpecFromUrdfs(const std::string& object_urdf, const std::string& gripper_urdf, double tilt,
                                     const Eigen::Vector3d& gravity, double dt) {
  PinchPeerSpec spec;
  spec.tilt = tilt;
  spec.gravity = gravity;
  spec.dt = dt;

  // the object: body link inertial, collision shapes, grasp frame, surface radius, patch
  const auto object = LoadObjectUrdf(object_urdf);
  const LinkModel& body = object->links[object->root];
  if (!body.inertial) Missing(object_urdf, "an inertial on the body link");
  spec.object_mass = body.inertial->mass;
  spec.object_com_B = body.inertial->X_LI.translation();
  spec.object_inertia_B = Rotated(body.inertial->X_LI.linear(), body.inertial->I_I);
  for (const Shape& shape : body.collisions) {
    PeerShape s;
    s.X_BS = shape.X_LS;
    const Geometry& g = shape.geometry;
    switch (g.type) {
      case GeometryType::kBox:
        s.type = PeerShape::Type::kBox;
        s.half_extents = 0.5 * g.box_size;
        break;
      case GeometryType::kCylinder:
        s.type = PeerShape::Type::kCylinder;
        s.radius = g.radius;
        s.half_length = 0.5 * g.length;
        break;
      case GeometryType::kSphere:
        s.type = PeerShape::Type::kSphere;
        s.radius = g.radius;
        break;
      case GeometryType::kMesh:
        if (!g.mesh) Missing(object_urdf, "the collision mesh loaded");
        s.type = PeerShape::Type::kHull;
        s.vertices = g.mesh->mesh.vertices;
        break;
    }
    spec.object_shapes.push_back(std::move(s));
  }
  if (spec.object_shapes.empty()) Missing(object_urdf, "collision geometry on the body link");
  const int grasp = object->FindLink(object->object->grasp_frame);
  spec.X_BG = object->LinkPoseInRoot(grasp);
  spec.surface_radius = object->object->surface_radius;
  if (!(body.material.patch_width > 0.0 && body.material.patch_length > 0.0))
    Missing(object_urdf, "a contact patch (patch_length_mm, patch_width_mm)");
  spec.patch_mean_radius = RectangleMeanRadius(body.material.patch_width, body.material.patch_length);

  // the pads: the link each pad frame hangs on carries the mass, the collision sphere and the material
  const auto gripper = LoadUrdf(gripper_urdf);
  const int frame = gripper->FindLink(kPadFrames[0]);
  if (frame < 0 || gripper->FindLink(kPadFrames[1]) < 0) Missing(gripper_urdf, "links pad_0 and pad_1");
  const int frame_joint = gripper->ParentJointOf(frame);
  const int pad_link = frame_joint < 0 ? frame : gripper->joints[frame_joint].parent;
  const LinkModel& pad = gripper->links[pad_link];
  if (!pad.inertial) Missing(gripper_urdf, "an inertial on link " + pad.name);
  const Shape* sphere = nullptr;
  for (const Shape& s : pad.collisions)
    if (s.geometry.type == GeometryType::kSphere) sphere = &s;
  if (!sphere) Missing(gripper_urdf, "a collision sphere on link " + pad.name);
  const Eigen::Isometry3d X_P_link = gripper->LinkPoseInRoot(frame).inverse() * gripper->LinkPoseInRoot(pad_link);
  spec.pad_mass = pad.inertial->mass;
  spec.pad_com_P = X_P_link * pad.inertial->X_LI.translation();
  spec.pad_inertia_P = Rotated((X_P_link * pad.inertial->X_LI).linear(), pad.inertial->I_I);
  spec.pad_sphere_radius = sphere->geometry.radius;
  spec.pad_sphere_centre_P = X_P_link * sphere->X_LS.translation();
  spec.friction = pad.material.lateral_friction * body.material.lateral_friction;
  return spec;
}

double PeerBreakawayForce(const PinchPeerSpec& s) {
  const Eigen::Vector3d r = s.object_com_B - s.X_BG.translation();
  const Eigen::Vector3d axis = s.X_BG.linear().col(0);
  const double d = (r - r.dot(axis) * axis).norm();  // COM from the grasp axis [m]
  const double weight = s.object_mass * s.gravity.norm();
  return std::hypot(weight / (2.0 * s.friction), weight * d * std::sin(s.tilt) / (2.0 * s.TorsionalFriction()));
}

std::string PinchPeerMjcf(const PinchPeerSpec& spec) {
  std::ostringstream x;
  x << std::setprecision(17);
  x << "<mujoco model=\"pinch_pivot\">\n"
    << "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
    << "  <option timestep=\"" << spec.dt << "\" gravity=\"" << Vec(spec.gravity)
    << "\" cone=\"elliptic\" integrator=\"Euler\" noslip_iterations=\"" << spec.noslip_iterations << "\"/>\n";
  x << "  <asset>\n";
  for (size_t i = 0; i < spec.object_shapes.size(); ++i) {
    const PeerShape& s = spec.object_shapes[i];
    if (s.type != PeerShape::Type::kHull) continue;
    x << "    <mesh name=\"object_hull_" << i << "\" vertex=\"";
    for (const Eigen::Vector3d& v : s.vertices) x << Vec(v) << ' ';
    x << "\"/>\n";
  }
  x << "  </asset>\n  <worldbody>\n";
  // the pads: a slide joint along the inward normal, pushed by a force actuator
  for (int p = 0; p < 2; ++p) {
    const Eigen::Isometry3d X = PadPose(p, spec.surface_radius);
    x << "    <body name=\"pad" << p << "\" pos=\"" << Vec(X.translation()) << "\" quat=\"" << Quat(X.linear())
      << "\">\n"
      << "      <joint name=\"pad" << p << "_slide\" type=\"slide\" axis=\"0 0 1\"/>\n"
      << "      <inertial pos=\"" << Vec(spec.pad_com_P) << "\" mass=\"" << spec.pad_mass << "\" fullinertia=\""
      << FullInertia(spec.pad_inertia_P) << "\"/>\n"
      << "      <geom name=\"pad" << p << "\" type=\"sphere\" size=\"" << spec.pad_sphere_radius << "\" pos=\""
      << Vec(spec.pad_sphere_centre_P) << "\" contype=\"0\" conaffinity=\"0\"/>\n"
      << "    </body>\n";
  }
  // the object: its grasp frame at the origin, turned by the tilt about the grasp axis
  const Eigen::Isometry3d X_WG(Eigen::AngleAxisd(spec.tilt, Eigen::Vector3d::UnitX()));
  const Eigen::Isometry3d X_WB = X_WG * spec.X_BG.inverse();
  x << "    <body name=\"object\" pos=\"" << Vec(X_WB.translation()) << "\" quat=\"" << Quat(X_WB.linear()) << "\">\n"
    << "      <freejoint name=\"object_free\"/>\n"
    << "      <inertial pos=\"" << Vec(spec.object_com_B) << "\" mass=\"" << spec.object_mass << "\" fullinertia=\""
    << FullInertia(spec.object_inertia_B) << "\"/>\n";
  for (size_t i = 0; i < spec.object_shapes.size(); ++i) {
    const PeerShape& s = spec.object_shapes[i];
    x << "      <geom name=\"object_" << i << "\" pos=\"" << Vec(s.X_BS.translation()) << "\" quat=\""
      << Quat(s.X_BS.linear()) << "\" contype=\"0\" conaffinity=\"0\" ";
    switch (s.type) {
      case PeerShape::Type::kBox: x << "type=\"box\" size=\"" << Vec(s.half_extents) << "\""; break;
      case PeerShape::Type::kCylinder: x << "type=\"cylinder\" size=\"" << s.radius << ' ' << s.half_length << "\""; break;
      case PeerShape::Type::kSphere: x << "type=\"sphere\" size=\"" << s.radius << "\""; break;
      case PeerShape::Type::kHull: x << "type=\"mesh\" mesh=\"object_hull_" << i << "\""; break;
    }
    x << "/>\n";
  }
  x << "    </body>\n  </worldbody>\n";
  // soft-finger contacts: Coulomb in both tangential directions, torsion of the patch, no rolling
  x << "  <contact>\n";
  for (int p = 0; p < 2; ++p)
    for (size_t i = 0; i < spec.object_shapes.size(); ++i)
      x << "    <pair geom1=\"pad" << p << "\" geom2=\"object_" << i << "\" condim=\"6\" friction=\"" << spec.friction
        << ' ' << spec.friction << ' ' << spec.TorsionalFriction() << " 0 0\"/>\n";
  x << "  </contact>\n  <actuator>\n";
  for (int p = 0; p < 2; ++p) x << "    <motor name=\"pad" << p << "_force\" joint=\"pad" << p << "_slide\"/>\n";
  x << "  </actuator>\n</mujoco>\n";
  return x.str();
}

MujocoPinchPivot::MujocoPinchPivot(const PinchPeerSpec& spec) : spec_(spec) {
  const std::string xml = PinchPeerMjcf(spec_);
  auto vfs = std::make_unique<mjVFS>();  // large (file names inline): not on the stack
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), kModelFile, static_cast<int>(xml.size())) != 0)
    throw std::runtime_error("MuJoCo peer: cannot make the in-memory MJCF file");
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), kModelFile)], xml.data(), xml.size());
  char error[1000] = "";
  model_ = mj_loadXML(kModelFile, vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (!model_) throw std::runtime_error(std::string("MuJoCo peer: the generated MJCF does not compile: ") + error);
  data_ = mj_makeData(model_);
  object_body_ = mj_name2id(model_, mjOBJ_BODY, "object");
  object_dof_ = model_->jnt_dofadr[mj_name2id(model_, mjOBJ_JOINT, "object_free")];
  for (int p = 0; p < 2; ++p) {
    const std::string name = "pad" + std::to_string(p);
    pad_geoms_[p] = mj_name2id(model_, mjOBJ_GEOM, name.c_str());
    actuators_[p] = mj_name2id(model_, mjOBJ_ACTUATOR, (name + "_force").c_str());
  }
  for (size_t i = 0; i < spec_.object_shapes.size(); ++i)
    object_geoms_.push_back(mj_name2id(model_, mjOBJ_GEOM, ("object_" + std::to_string(i)).c_str()));
  long_axis_B_ = spec_.X_BG.linear().col(2);
  mj_forward(model_, data_);
  angle_ = RawAngle();
}

MujocoPinchPivot::~MujocoPinchPivot() {
  if (saved_) mj_deleteData(saved_);
  mj_deleteData(data_);
  mj_deleteModel(model_);
}

void MujocoPinchPivot::CommandForce(double newtons_per_pad) noexcept {
  for (int a : actuators_) data_->ctrl[a] = newtons_per_pad;
}

void MujocoPinchPivot::HoldObject(bool held) noexcept {
  if (held)
    model_->opt.disableflags |= mjDSBL_GRAVITY;
  else
    model_->opt.disableflags &= ~mjDSBL_GRAVITY;
}

void MujocoPinchPivot::Step() noexcept {
  mj_step(model_, data_);
  // unwrap: the turn since the last step is well under half a turn at 1 kHz
  angle_ += std::remainder(RawAngle() - angle_, 2.0 * M_PI);
}

void MujocoPinchPivot::SaveState() {
  if (!saved_) saved_ = mj_makeData(model_);
  mj_copyData(saved_, model_, data_);
  saved_angle_ = angle_;
}

void MujocoPinchPivot::RestoreState() noexcept {
  if (!saved_) return;
  mj_copyData(data_, model_, saved_);
  angle_ = saved_angle_;
}

double MujocoPinchPivot::time() const noexcept { return data_->time; }

double MujocoPinchPivot::RawAngle() const noexcept {
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(data_->xmat + 9 * object_body_);
  const Eigen::Vector3d a = R * long_axis_B_;
  return std::atan2(-a.y(), a.z());
}

double MujocoPinchPivot::angular_velocity() const noexcept {
  // a free joint's angular velocity is in the body frame
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(data_->xmat + 9 * object_body_);
  const Eigen::Map<const Eigen::Vector3d> w(data_->qvel + object_dof_ + 3);
  return (R * w).x();
}

PeerPadForce MujocoPinchPivot::PadForce(int pad) const noexcept {
  PeerPadForce out;
  for (int i = 0; i < data_->ncon; ++i) {
    const mjContact& c = data_->contact[i];
    const bool first = c.geom1 == pad_geoms_[pad], second = c.geom2 == pad_geoms_[pad];
    if (!first && !second) continue;
    mjtNum f[6];
    mj_contactForce(model_, data_, i, f);
    // the contact frame's rows: normal (from geom1 to geom2), then the two tangents; the force
    // acts on geom2 along +normal
    const Eigen::Map<const Eigen::Vector3d> t1(c.frame + 3), t2(c.frame + 6);
    const double sign = second ? -1.0 : 1.0;  // onto the object, not the pad
    out.normal += f[0];
    out.tangential += sign * (f[1] * t1 + f[2] * t2);
    ++out.contacts;
  }
  return out;
}

std::string MujocoVersion() { return std::string("MuJoCo ") + mj_versionString(); }

}  // namespace slip
