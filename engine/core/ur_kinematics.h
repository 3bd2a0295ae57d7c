#pragma once
// UR5 forward and closed-form inverse kinematics on the standard DH model (parameters below and in assets/README.md).
// The inverse follows the geometric derivation of Hawkins 2013, "Analytic Inverse Kinematics for the
// Universal Robots UR-5/UR-10 Arms": up to 8 solutions.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <vector>

namespace slip {

/// Joint angles in RTDE order: base, shoulder, elbow, wrist 1, wrist 2, wrist 3 [rad].
using JointVector = Eigen::Matrix<double, 6, 1>;

/// Standard (distal) DH parameters of a 6-joint arm, index i = joint i + 1. Link i's transform is
/// T_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i), theta_i being the joint angle (no offsets).
struct DhParameters {
  std::array<double, 6> d;      // offsets along z_{i-1} [m]
  std::array<double, 6> a;      // lengths along x_i [m]
  std::array<double, 6> alpha;  // twists about x_i [rad]
};

/// The UR5 (CB3) DH parameters: d = (0.089159, 0, 0, 0.10915, 0.09465, 0.0823) m,
/// a = (0, -0.425, -0.39225, 0, 0, 0) m, alpha = (pi/2, 0, 0, pi/2, -pi/2, 0) rad.
DhParameters Ur5DhParameters();

/// Forward and closed-form inverse kinematics of a UR arm.
///
/// Frames: DH frame 0 sits on the base joint axis at the mounting plate, z up; DH frame 6 is the flange.
/// The ROS/URDF frames are base_link = DH frame 0 rotated by pi about z (X_base_link_0 = Rz(pi)) and
/// tool0 = DH frame 6.
///
/// The inverse assumes the UR structure: alpha = (pi/2, 0, 0, pi/2, -pi/2, 0) and a1 = a4 = a5 = a6 = 0
/// (any d, nonzero a2 and a3; d2 and d3 may be nonzero). Forward works for any DH parameters.
///
/// All members are const and allocation-free except InverseDh and Inverse (they return a std::vector).
class UrKinematics {
 public:
  /// Number of closed-form solutions at most.
  static constexpr int kMaxSolutions = 8;

  explicit UrKinematics(const DhParameters& dh = Ur5DhParameters());

  const DhParameters& dh() const { return dh_; }

  /// X_06: pose of DH flange frame 6 in DH base frame 0 (translation in [m]) for joint angles q [rad].
  Eigen::Isometry3d ForwardDh(const JointVector& q) const noexcept;

  /// All DH joint frames: element i - 1 is X_0i, the pose of DH frame i in DH frame 0, i = 1..6 [m].
  std::array<Eigen::Isometry3d, 6> ForwardDhFrames(const JointVector& q) const noexcept;

  /// X_base_link_tool0: pose of tool0 in base_link (ROS/URDF convention) for joint angles q [rad];
  /// equals Rz(pi) * ForwardDh(q).
  Eigen::Isometry3d Forward(const JointVector& q) const noexcept;

  /// Every closed-form solution q [rad] with ForwardDh(q) = X_06, at most kMaxSolutions, each joint wrapped
  /// to (-pi, pi]. The order is fixed: shoulder branch (q1), then wrist branch (sign of sin q5), then elbow
  /// branch (sign of q3). Where wrist 2 is singular (|sin q5| below 1e-10: the axes of joints 2, 3, 4
  /// and 6 are parallel and the solutions form a one-parameter family) q6 = q6_hint [rad], or, where the
  /// elbow cannot reach that, the reachable q6 nearest to q6_hint (the elbow then is stretched or
  /// folded). Coinciding branches (a singular wrist, a stretched or folded elbow, the frame 5 origin on
  /// the shoulder cylinder of radius d2 + d3 + d4) are returned once. An unreachable pose gives an empty
  /// vector.
  std::vector<JointVector> InverseDh(const Eigen::Isometry3d& X_06, double q6_hint = 0.0) const;

  /// As InverseDh, for the pose of tool0 in base_link (ROS/URDF convention).
  std::vector<JointVector> Inverse(const Eigen::Isometry3d& X_base_link_tool0,
                                   double q6_hint = 0.0) const;

  /// The solution nearest to q_ref [rad] in joint space: each joint is compared modulo 2 pi, the
  /// Euclidean norm of the differences ranks the solutions, and the result is shifted joint by joint by
  /// multiples of 2 pi to lie within pi of q_ref, so it can be used as a servo target. A singular wrist
  /// takes q6 from q_ref. nullopt if the pose is unreachable. Allocation-free.
  std::optional<JointVector> InverseNearest(const Eigen::Isometry3d& X_base_link_tool0,
                                            const JointVector& q_ref) const noexcept;

 private:
  using Solutions = std::array<JointVector, kMaxSolutions>;

  // fills solutions with the closed-form solutions for X_06 and returns how many there are
  int SolveDh(const Eigen::Isometry3d& X_06, double q6_hint, Solutions* solutions) const noexcept;

  DhParameters dh_;
};

}  // namespace slip
