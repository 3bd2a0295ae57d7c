#include "engine/core/ur_kinematics.h"

#include <cmath>
#include <limits>

namespace slip {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;

// how far past +-1 a cosine or sine may land from round-off and still count as reachable
constexpr double kReachTolerance = 1e-9;

// |sin q5| below this: the axes of joints 2, 3, 4 and 6 are parallel, q6 is free
constexpr double kWristSingularTolerance = 1e-10;

// X_base_link_0 = Rz(pi), written exactly
Eigen::Isometry3d BaseLinkFromDh() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Vector3d(-1.0, -1.0, 1.0).asDiagonal();
  return X;
}

// T_i = Rz(theta) Tz(d) Tx(a) Rx(alpha), multiplied out
Eigen::Isometry3d DhTransform(double theta, double d, double a, double alpha) {
  const double ct = std::cos(theta);
  const double st = std::sin(theta);
  const double ca = std::cos(alpha);
  const double sa = std::sin(alpha);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() << ct, -st * ca, st * sa,
                st, ct * ca, -ct * sa,
                0.0, sa, ca;
  T.translation() << a * ct, a * st, d;
  return T;
}

// angle wrapped to (-pi, pi] [rad]
double WrapAngle(double angle) {
  double wrapped = std::remainder(angle, kTwoPi);
  if (wrapped <= -kPi) wrapped += kTwoPi;
  return wrapped;
}

// x clamped to [-1, 1]; false when it lies further out than round-off explains (or is nan)
bool ClampUnit(double* x) {
  if (!(std::abs(*x) <= 1.0 + kReachTolerance)) return false;
  *x = std::fmax(-1.0, std::fmin(1.0, *x));
  return true;
}

// singular wrist: as q6 turns, the frame 4 origin runs on a circle in the arm plane of frame 1,
// p(q6) = c + u cos q6 + v sin q6 [m], given here at q6 = 0, pi/2, pi. keeps q6_hint where the planar
// 2R chain a2, a3 [m] reaches p, else takes the nearest q6 [rad] it reaches; false if it reaches none
bool SingularWristQ6(const Eigen::Vector2d& p_0, const Eigen::Vector2d& p_90,
                     const Eigen::Vector2d& p_180, double a2, double a3, double q6_hint, double* q6) {
  const Eigen::Vector2d c = 0.5 * (p_0 + p_180);
  const Eigen::Vector2d u = 0.5 * (p_0 - p_180);
  const Eigen::Vector2d v = p_90 - c;

  // |p|^2 = mean + amplitude cos(q6 - mu) [m^2], as u and v are orthogonal and equally long
  const double mean = c.squaredNorm() + u.squaredNorm();
  const double amplitude = 2.0 * std::hypot(c.dot(u), c.dot(v));
  const double mu = std::atan2(c.dot(v), c.dot(u));

  // the elbow reaches (|a2| - |a3|)^2 <= |p|^2 <= (|a2| + |a3|)^2, with the round-off slack of cos q3
  const double r_min_sq = (std::abs(a2) - std::abs(a3)) * (std::abs(a2) - std::abs(a3));
  const double r_max_sq = (std::abs(a2) + std::abs(a3)) * (std::abs(a2) + std::abs(a3));
  const double slack = 2.0 * std::abs(a2 * a3) * kReachTolerance;
  if (mean + amplitude < r_min_sq - slack || mean - amplitude > r_max_sq + slack) return false;
  *q6 = q6_hint;
  if (!(amplitude > 0.0)) return true;

  // reachable offsets from mu: delta_min <= |q6 - mu| <= delta_max; clamp the hint's offset into it
  const double delta_min = std::acos(std::fmax(-1.0, std::fmin(1.0, (r_max_sq - mean) / amplitude)));
  const double delta_max = std::acos(std::fmax(-1.0, std::fmin(1.0, (r_min_sq - mean) / amplitude)));
  const double delta = WrapAngle(q6_hint - mu);
  const double magnitude = std::fmax(delta_min, std::fmin(delta_max, std::abs(delta)));
  if (magnitude != std::abs(delta)) *q6 = mu + std::copysign(magnitude, delta);
  return true;
}

}  // namespace

DhParameters Ur5DhParameters() {
  DhParameters dh;
  dh.d = {0.089159, 0.0, 0.0, 0.10915, 0.09465, 0.0823};
  dh.a = {0.0, -0.42500, -0.39225, 0.0, 0.0, 0.0};
  dh.alpha = {kPi / 2.0, 0.0, 0.0, kPi / 2.0, -kPi / 2.0, 0.0};
  return dh;
}

UrKinematics::UrKinematics(const DhParameters& dh) : dh_(dh) {}

std::array<Eigen::Isometry3d, 6> UrKinematics::ForwardDhFrames(const JointVector& q) const noexcept {
  std::array<Eigen::Isometry3d, 6> frames;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 6; ++i) {
    X = X * DhTransform(q(i), dh_.d[i], dh_.a[i], dh_.alpha[i]);
    frames[i] = X;
  }
  return frames;
}

Eigen::Isometry3d UrKinematics::ForwardDh(const JointVector& q) const noexcept {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 6; ++i) X = X * DhTransform(q(i), dh_.d[i], dh_.a[i], dh_.alpha[i]);
  return X;
}

Eigen::Isometry3d UrKinematics::Forward(const JointVector& q) const noexcept {
  return BaseLinkFromDh() * ForwardDh(q);
}

int UrKinematics::SolveDh(const Eigen::Isometry3d& X_06, double q6_hint,
                          Solutions* solutions) const noexcept {
  const std::array<double, 6>& d = dh_.d;
  const std::array<double, 6>& a = dh_.a;
  const Eigen::Matrix3d& R_06 = X_06.linear();
  const Eigen::Vector3d p_06 = X_06.translation();
  int count = 0;

  // frame 5 origin: back off the flange along z6 by d6 [m]
  const Eigen::Vector3d p_05 = p_06 - d[5] * R_06.col(2);

  // q1: joints 2..4 move the wrist in planes normal to z1 = (sin q1, -cos q1, 0), so the
  // frame 5 origin keeps the offset p05 . z1 = d2 + d3 + d4, i.e. r sin(q1 - phi) = d2 + d3 + d4
  const double offset = d[1] + d[2] + d[3];  // [m]
  const double r = std::hypot(p_05.x(), p_05.y());
  double sin_shoulder = offset / r;
  if (!ClampUnit(&sin_shoulder)) return 0;  // frame 5 origin inside the shoulder cylinder
  const double phi = std::atan2(p_05.y(), p_05.x());
  const double shoulder = std::asin(sin_shoulder);
  const double q1_branches[2] = {phi + shoulder, phi + kPi - shoulder};
  const int num_q1 = std::abs(sin_shoulder) < 1.0 ? 2 : 1;

  for (int i1 = 0; i1 < num_q1; ++i1) {
    const double q1 = q1_branches[i1];
    const double s1 = std::sin(q1);
    const double c1 = std::cos(q1);

    // q5: z1 seen from the flange is (sin q5 cos q6, -sin q5 sin q6, cos q5). cos q5 = z6 . z1 is the
    // same as (p06 . z1 - d4) / d6 once q1 holds; |sin q5| from x6, y6 keeps atan2 exact near q5 = 0
    const double x6_z1 = R_06(0, 0) * s1 - R_06(1, 0) * c1;
    const double y6_z1 = R_06(0, 1) * s1 - R_06(1, 1) * c1;
    const double cos_q5 = R_06(0, 2) * s1 - R_06(1, 2) * c1;
    const double sin_q5_abs = std::hypot(x6_z1, y6_z1);
    const bool singular = sin_q5_abs < kWristSingularTolerance;
    const int num_q5 = singular ? 1 : 2;

    for (int i5 = 0; i5 < num_q5; ++i5) {
      const double sign = i5 == 0 ? 1.0 : -1.0;
      const double q5 = std::atan2(sign * sin_q5_abs, cos_q5);

      // frame 4 in frame 1 for a given q6: X_14 = X_01^-1 X_06 X_56^-1 X_45^-1
      const Eigen::Isometry3d X_16 = DhTransform(q1, d[0], a[0], dh_.alpha[0]).inverse() * X_06;
      const Eigen::Isometry3d X_54 = DhTransform(q5, d[4], a[4], dh_.alpha[4]).inverse();
      const auto frame_4 = [&](double q6) {
        return Eigen::Isometry3d(X_16 * DhTransform(q6, d[5], a[5], dh_.alpha[5]).inverse() * X_54);
      };

      // q6: cos q6 = (x6 . z1) / sin q5, sin q6 = -(y6 . z1) / sin q5; free when singular
      double q6 = 0.0;
      if (!singular) {
        q6 = std::atan2(-sign * y6_z1, sign * x6_z1);
      } else if (!SingularWristQ6(frame_4(0.0).translation().head<2>(),
                                  frame_4(kPi / 2.0).translation().head<2>(),
                                  frame_4(kPi).translation().head<2>(), a[1], a[2], q6_hint, &q6)) {
        continue;  // the elbow reaches no point of the frame 4 circle
      }
      const Eigen::Isometry3d X_14 = frame_4(q6);

      // q3: law of cosines on the planar 2R chain, (x, y) = a2 (c2, s2) + a3 (c23, s23) [m]
      const double x = X_14.translation().x();
      const double y = X_14.translation().y();
      double cos_q3 = (x * x + y * y - a[1] * a[1] - a[2] * a[2]) / (2.0 * a[1] * a[2]);
      if (!ClampUnit(&cos_q3)) continue;  // out of the elbow's reach on this branch
      const double elbow = std::acos(cos_q3);
      const int num_q3 = std::abs(cos_q3) < 1.0 ? 2 : 1;

      // x4 in frame 1 is (cos q234, sin q234, 0)
      const double q234 = std::atan2(X_14(1, 0), X_14(0, 0));

      for (int i3 = 0; i3 < num_q3; ++i3) {
        const double q3 = i3 == 0 ? elbow : -elbow;

        // q2: direction to the wrist minus the angle the forearm adds
        const double q2 =
            std::atan2(y, x) - std::atan2(a[2] * std::sin(q3), a[1] + a[2] * std::cos(q3));
        const double q4 = q234 - q2 - q3;

        JointVector& q = (*solutions)[count++];
        q << q1, q2, q3, q4, q5, q6;
        for (int j = 0; j < 6; ++j) q(j) = WrapAngle(q(j));
      }
    }
  }
  return count;
}

std::vector<JointVector> UrKinematics::InverseDh(const Eigen::Isometry3d& X_06, double q6_hint) const {
  Solutions solutions;
  const int count = SolveDh(X_06, q6_hint, &solutions);
  return std::vector<JointVector>(solutions.begin(), solutions.begin() + count);
}

std::vector<JointVector> UrKinematics::Inverse(const Eigen::Isometry3d& X_base_link_tool0,
                                               double q6_hint) const {
  // Rz(pi) is its own inverse
  return InverseDh(BaseLinkFromDh() * X_base_link_tool0, q6_hint);
}

std::optional<JointVector> UrKinematics::InverseNearest(const Eigen::Isometry3d& X_base_link_tool0,
                                                        const JointVector& q_ref) const noexcept {
  Solutions solutions;
  const int count = SolveDh(BaseLinkFromDh() * X_base_link_tool0, q_ref(5), &solutions);

  // shift every joint to within pi of q_ref, keep the closest solution
  std::optional<JointVector> best;
  double best_distance = std::numeric_limits<double>::infinity();
  for (int k = 0; k < count; ++k) {
    JointVector q = solutions[k];
    for (int j = 0; j < 6; ++j) q(j) += kTwoPi * std::round((q_ref(j) - q(j)) / kTwoPi);
    const double distance = (q - q_ref).norm();  // [rad]
    if (distance < best_distance) {
      best_distance = distance;
      best = q;
    }
  }
  return best;
}

}  // namespace slip
