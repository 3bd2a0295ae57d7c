#pragma once
// Analytic model of an object pivoting in a two-finger pinch grasp under gravity, for validating
// the Bullet simulation: a rigid body turning about the grasp axis against Coulomb (+ viscous)
// torsional friction at the pads, and the torsional friction limits of common pressure patches.
// The equations: engine/README.md "Physics notes". Std only, no Bullet.

#include <optional>
#include <vector>

#include "engine/core/rubber_pad_friction.h"

namespace slip {

/// The pads as the rig models them (rubber_pad_friction.h): each of the `contacts` pads presses with
/// `normal_force` and carries an equal share of the force that holds the object on its circle,
/// m (a_com - g), as its tangential load (the grasp point does not slide).
struct PivotPadContact {
  RubberPadFriction rubber;
  double static_friction = 0.0;    ///< mu_s, pad x object [-], > 0
  double normal_force = 0.0;       ///< N per pad [N], > 0
  double patch_mean_radius = 0.0;  ///< r_mean of the patch [m], > 0
  bool limit_surface = true;       ///< couple torsion to the tangential load
};

/// Physical parameters of the pivot. The gripper is fixed; the grasp axis is horizontal.
/// mass and inertia_about_axis have no meaningful default and must be set.
struct PivotParameters {
  double mass = 0.0;                         ///< [kg] object mass m, > 0 (0 = unset: rejected)
  double com_distance = 0.0;                 ///< [m] d, distance of the COM from the grasp axis, >= 0
  double inertia_about_axis = 0.0;           ///< [kg m^2] I_p = I_com + m d^2, > 0 and >= m d^2 (0 = unset)
  double torsional_limit_per_contact = 0.0;  ///< [N m] tau_max of one pad (Coulomb), >= 0
  double viscous = 0.0;                      ///< [N m s/rad] b, viscous torque b * omega while slipping, >= 0
  int contacts = 2;                          ///< number of pads carrying torsional friction, >= 0
  double gravity = 9.81;                     ///< [m/s^2] g, >= 0
  /// When set, the pads' rubber law replaces torsional_limit_per_contact and the viscous term
  /// (which must then be 0): static limit at rest, mu(v) while sliding, the limit-surface coupling.
  std::optional<PivotPadContact> pad;
};

/// State of the pivot. theta is measured from upright, increasing in the direction gravity turns it:
/// 0 = COM straight above the axis (the paper's 0 deg, twelve o'clock), pi = hanging straight down.
/// theta is continuous (not wrapped): a full turn adds 2 pi.
struct PivotState {
  double theta = 0.0;  ///< [rad]
  double omega = 0.0;  ///< [rad/s] d theta / dt
};

/// A sampled trajectory on a uniform time grid (the last interval may be shorter so that the last
/// sample lies exactly at the requested duration).
struct PivotTrajectory {
  std::vector<double> times;   ///< [s] sample times, times[0] = 0
  std::vector<double> theta;   ///< [rad] angle at each sample (convention of PivotState)
  std::vector<double> omega;   ///< [rad/s] angular velocity at each sample
  std::vector<bool> sticking;  ///< true where the pads stick (omega == 0 exactly)
  std::vector<double> stop_times;  ///< [s] times at which a slip ended with omega == 0 (stick or reversal)

  /// First time [s] at which theta reaches `angle` [rad] (from either side), interpolated between
  /// samples with a cubic Hermite polynomial in (theta, omega); times[0] if theta starts there;
  /// NaN if it never does within the trajectory.
  double TimeToReach(double angle) const;
  /// Final state (last sample).
  PivotState Final() const;
};

/// Gravity torque [N m] about the axis at angle theta [rad]: + m g d sin(theta), turning theta away
/// from 0 (upright).
double PivotGravityTorque(const PivotParameters& p, double theta);

/// The per-contact torsional limit [N m] that exactly balances gravity at theta [rad]:
/// m g d |sin(theta)| / contacts (infinity when contacts == 0 and the torque is non-zero).
double CriticalTorsionalLimit(const PivotParameters& p, double theta);

/// Integrates I_p theta'' = m g d sin(theta) - tau_f from (theta0 [rad], omega0 [rad/s]) for
/// `duration` [s], sampled every `dt` [s] (also the RK4 step).
///
/// Friction, with T = contacts * tau_max:
/// - stick: omega == 0 and |m g d sin(theta)| <= T; the object stays where it is (tau_f = gravity torque);
/// - slip: tau_f = sign(omega) T + viscous * omega.
/// With `pad` set, T at rest is the static limit under the object's weight and while slipping
/// tau_f = sign(omega) contacts N PadTorsionPerNewton(sliding at |omega|, f = m |a_com - g| / contacts),
/// with a_com from theta'' itself (solved by fixed-point iteration inside each evaluation).
/// Within a slip the equation is smooth and is integrated with classic RK4; the instant omega crosses
/// zero is located inside the step (bisection on the step length), omega is set to exactly 0 there and
/// the stick condition decides between sticking and slipping back, so there is no chattering. Starting
/// from omega0 == 0 the same test decides whether the object starts to move.
/// Throws std::invalid_argument on non-physical parameters (see PivotParameters), dt <= 0 or
/// duration < 0.
PivotTrajectory SimulatePivot(const PivotParameters& p, double theta0, double omega0, double duration,
                              double dt);

/// Torsional friction limit [N m] of a circular patch with uniform pressure:
/// (2/3) mu N a, with mu the friction coefficient [-], N the normal force [N], a the patch radius [m].
double TorsionalLimitUniformDisc(double mu, double normal_force, double radius);

/// Torsional friction limit [N m] of a Hertzian (elliptic pressure) circular patch:
/// (3 pi / 16) mu N a, with mu [-], N [N], a the contact radius [m].
double TorsionalLimitHertz(double mu, double normal_force, double radius);

/// Mean distance [m] from the centre over a width x length rectangle [m] (closed form).
/// 22 x 20 mm -> 8.04 mm; 22 x 37.5 mm -> 11.6 mm; 20 x 20 mm -> 7.65 mm.
double RectangleMeanRadius(double width, double length);

/// Torsional friction limit [N m] of a rectangular patch with uniform pressure:
/// mu N r_mean, with mu [-], N [N], width and length [m] (r_mean from RectangleMeanRadius).
double TorsionalLimitUniformRectangle(double mu, double normal_force, double width, double length);

}  // namespace slip
