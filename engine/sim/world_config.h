#pragma once
// Settings of the physics world. Defaults follow the pybullet-style grasping set-up of
// engine/README.md "Physics notes": 1 ms step, many PGS iterations, millimetre margins, tiny slop.

#include <Eigen/Core>

namespace slip {

struct WorldConfig {
  double dt = 1e-3;                                  // fixed physics step [s]
  int solver_iterations = 100;                       // PGS iterations per step [-]
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};          // [m/s^2]
  double collision_margin = 0.001;                   // convex shape margin [m] (Bullet's 0.04 is larger than a pad)
  double linear_slop = 1e-5;                         // allowed penetration [m]
  double contact_erp = 0.2;                          // contact error reduction (rigid contacts) [-]
  double friction_erp = 0.2;                         // friction anchor error reduction [-]
  // PGS early exit: a sweep changed no multibody row's impulse by more than its square root (rigid-only
  // rows: the sum of their squared changes) [N^2 s^2]
  double residual_threshold = 1e-12;
  double warmstarting_factor = 0.85;                 // rigid-rigid contacts start from this share of their last impulse [-]
  // multibody rows (pad contacts with their friction and torsion, joint servos, mimic gears) start from this
  // share of their impulse at the end of the last step (0: from zero, Bullet's multibody default) [-]
  double multibody_warm_start = 1.0;
  // Always true: btMultiBodyDynamicsWorld forces two friction directions per contact, which a
  // pinch grasp needs to resist torsion. Kept as a field so the summary states it.
  bool two_friction_directions = true;
  // skip the narrowphase of convex pairs while a distance bound proves them apart (the same contacts,
  // bit for bit; false: Bullet's default narrowphase on every overlapping pair)
  bool skip_separated_pairs = true;
  // a sphere (the pads' domes) against a polyhedral hull: the exact nearest point of the hull instead of
  // GJK's iterative one, which meets it only to a relative tolerance (false: Bullet's GJK)
  bool exact_sphere_contacts = true;
  double max_linear_speed = 20.0;                    // any body faster: runaway, episode failed [m/s]
  double max_angular_speed = 200.0;                  // [rad/s]
};

/// Checks a configuration; throws ConfigError naming `source` on a bad value.
void ValidateWorldConfig(const WorldConfig& config, const char* source);

}  // namespace slip
