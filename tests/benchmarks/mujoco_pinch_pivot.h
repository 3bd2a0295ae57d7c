#pragma once
// A MuJoCo peer of slipsim's pinch pivot (tests/benchmarks/README.md "MuJoCo peer"): the object
// held between two pads, each on a slide joint along the grasp axis and pushed onto the object by
// a constant-force actuator, soft-finger contacts (elliptic cones, condim 6), gravity, 1 kHz. Every
// number comes from slipsim's assets through its URDF loader; the MJCF is generated as a string.

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

struct mjModel_;
struct mjData_;

namespace slip {

/// One collision shape of the object in its body frame.
struct PeerShape {
  enum class Type { kBox, kCylinder, kSphere, kHull } type = Type::kHull;
  Eigen::Isometry3d X_BS = Eigen::Isometry3d::Identity();  // shape in the object body [m]
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();  // box [m]
  double radius = 0.0;                                     // cylinder, sphere [m]
  double half_length = 0.0;                                // cylinder, along its z [m]
  std::vector<Eigen::Vector3d> vertices;                   // hull points in the shape frame [m]
};

/// What the peer model takes from the assets. Frames: B = object body link, G = its grasp frame,
/// P = a pad frame (origin at the pad's contact-surface centre, z = normal into the object).
struct PinchPeerSpec {
  double object_mass = 0.0;                                    // [kg]
  Eigen::Vector3d object_com_B = Eigen::Vector3d::Zero();      // [m]
  Eigen::Matrix3d object_inertia_B = Eigen::Matrix3d::Zero();  // about the COM, in B axes [kg m^2]
  std::vector<PeerShape> object_shapes;
  Eigen::Isometry3d X_BG = Eigen::Isometry3d::Identity();      // grasp frame (x = grasp axis, z = long axis) [m]
  double surface_radius = 0.0;                 // half the object's width across the grasp axis [m]
  double pad_mass = 0.0;                       // [kg]
  Eigen::Matrix3d pad_inertia_P = Eigen::Matrix3d::Zero();  // about the pad link's COM, in P axes [kg m^2]
  Eigen::Vector3d pad_com_P = Eigen::Vector3d::Zero();      // [m]
  double pad_sphere_radius = 0.0;              // the pad's collision sphere [m]
  Eigen::Vector3d pad_sphere_centre_P = Eigen::Vector3d::Zero();  // [m] (apex on the pad surface)
  double friction = 0.0;                       // pad x object Coulomb coefficient [-]
  double patch_mean_radius = 0.0;              // mean radius of the object's contact patch [m]
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};    // [m/s^2]
  double dt = 1e-3;                            // [s]
  double tilt = 0.0;                           // the object starts turned this far from upright [rad]
  // MuJoCo regularises each friction dimension with the normal's softness times (mu_slide / mu_i)^2:
  // with a torsional coefficient ~200x below the sliding one the torsion acts as a damper (Training B
  // turned alike from 0.9x to 1.03x its breakaway grip). The noslip pass solves the friction rows
  // without that softness: Coulomb stick and slip on the elliptic limit surface.
  int noslip_iterations = 10;                  // [-]

  /// MuJoCo's torsional friction coefficient, a length: the patch's Coulomb torsion per newton [m].
  double TorsionalFriction() const { return friction * patch_mean_radius; }
};

/// The spec from an object URDF (with its contact sidecar) and the gripper URDF: the object's mass,
/// COM, inertia and collision shapes, its grasp frame and surface radius; the pads' (links named by
/// the frames pad_0 / pad_1 hang on) mass, inertia and collision sphere; friction = pad x object
/// Coulomb coefficients, patch mean radius from the object's patch. Throws ConfigError (from the
/// loader) or std::runtime_error naming the file when something the peer needs is missing.
PinchPeerSpec PinchPeerSpecFromUrdfs(const std::string& object_urdf, const std::string& gripper_urdf, double tilt,
                                     const Eigen::Vector3d& gravity, double dt);

/// The grip per pad [N] at which the object starts to turn from spec.tilt, by hand: each pad carries
/// half the weight W tangentially and half the gravity torque tau_g on MuJoCo's elliptic cone
/// (f_t / (mu N))^2 + (tau / (mu_t N))^2 = 1, so N^2 = (W / (2 mu))^2 + (tau_g / (2 mu_t))^2.
double PeerBreakawayForce(const PinchPeerSpec& spec);

/// The MJCF text of the peer model. World frame = the grasp frame at the start: x = grasp axis
/// (pad 1 at -x pushes along +x, pad 0 at +x along -x), z = up.
std::string PinchPeerMjcf(const PinchPeerSpec& spec);

/// Force one pad exerts on the object, from MuJoCo's contact solution.
struct PeerPadForce {
  double normal = 0.0;                                // [N]
  Eigen::Vector3d tangential = Eigen::Vector3d::Zero();  // friction force on the object, world [N]
  int contacts = 0;                                   // contact points this step
};

class MujocoPinchPivot {
 public:
  /// Compiles PinchPeerMjcf(spec). Throws std::runtime_error with MuJoCo's message on failure.
  explicit MujocoPinchPivot(const PinchPeerSpec& spec);
  ~MujocoPinchPivot();
  MujocoPinchPivot(const MujocoPinchPivot&) = delete;
  MujocoPinchPivot& operator=(const MujocoPinchPivot&) = delete;

  void CommandForce(double newtons_per_pad) noexcept;
  /// While held, gravity is off (it acts on the object alone: the pads move only along the axis).
  void HoldObject(bool held) noexcept;
  void Step() noexcept;
  /// Keeps the whole simulation state (allocates a copy the first time) / goes back to it.
  void SaveState();
  void RestoreState() noexcept;

  double time() const noexcept;                      // [s]
  /// From upright, about +x, unwrapped (the convention of slipsim's pivot) [rad].
  double angle() const noexcept { return angle_; }
  double angular_velocity() const noexcept;          // about +x [rad/s]
  PeerPadForce PadForce(int pad) const noexcept;     // pad 0 or 1, after the latest Step
  const PinchPeerSpec& spec() const noexcept { return spec_; }

 private:
  double RawAngle() const noexcept;

  PinchPeerSpec spec_;
  mjModel_* model_ = nullptr;
  mjData_* data_ = nullptr;
  mjData_* saved_ = nullptr;                  // SaveState's copy
  double saved_angle_ = 0.0;
  int object_body_ = -1;
  int object_dof_ = -1;                       // first velocity index of the free joint
  std::array<int, 2> pad_geoms_{-1, -1};
  std::array<int, 2> actuators_{-1, -1};
  std::vector<int> object_geoms_;             // the object's collision geoms
  Eigen::Vector3d long_axis_B_ = Eigen::Vector3d::UnitZ();
  double angle_ = 0.0;
};

/// "MuJoCo x.y.z" of the library this build runs with.
std::string MujocoVersion();

}  // namespace slip
