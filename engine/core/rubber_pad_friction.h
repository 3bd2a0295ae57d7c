#pragma once
// The friction law of the gripper's silicone pads on an object, per pad, shared by the simulated rig
// (engine/sim/slip_rig) and the analytic pivot model (pivot_model) so both solve the same physics.
//
// - Sticking: Coulomb's static limit mu_s N over the patch; the torsional limit is mu_s N r_mean.
// - Sliding (breakaway): the coefficient drops to kappa mu_s at vanishing slip speed and rises with the
//   patch's slip speed v = |omega| r_mean, without a cap over the range a slipping grasp reaches:
//     mu(v) = mu_s (kappa + c ln(1 + v / v0)).
//   Below v0 the rise is linear (slope c mu_s / v0): an elastomer's loss modulus grows in proportion to
//   the excitation frequency in its rubbery region; above v0 it is logarithmic, as rubber friction rises
//   over the decades below its viscoelastic peak (at cm/s..m/s, beyond what a turning grasp reaches).
// - Limit surface: torsion and shear share one patch (an ellipse in (f / mu N, tau / mu N r_mean)): a pad
//   carrying the tangential load f has the torsional capacity mu N r_mean sqrt(1 - (f / mu N)^2).

namespace slip {

struct RubberPadFriction {
  double kinetic_ratio = 0.3;       ///< kappa = mu_k / mu_s at vanishing slip speed [-]
  double rate_strengthening = 7.0;  ///< c: rise of mu / mu_s per e-fold of slip speed above v0 [-]
  double reference_speed = 0.03;    ///< v0: slip speed where the linear rise turns logarithmic [m/s]
};

/// mu / mu_s while sliding at patch slip speed `slip_speed` [m/s] (its magnitude is used).
double SlidingFrictionRatio(const RubberPadFriction& law, double slip_speed);

/// What one pad's patch carries at this instant.
struct PadPatchLoad {
  double normal_force = 0.0;     ///< N [N]
  double tangential_load = 0.0;  ///< f, the shear force the pad carries in its plane [N]
  double spin_rate = 0.0;        ///< omega, the object's rotation relative to the pad about its normal [rad/s]
  bool sticking = true;          ///< the patch is at rest relative to the pad (the static limit applies)
};

/// Torsional friction capacity of one pad per newton of normal force [m] (so the limit is this times N):
/// mu r_mean sqrt(1 - (f / mu N)^2) with mu = mu_s while sticking, mu(v) while sliding; without the
/// limit-surface coupling the square root is 1. `static_friction` mu_s [-], `patch_mean_radius` r_mean [m].
double PadTorsionPerNewton(const RubberPadFriction& law, double static_friction, double patch_mean_radius,
                           const PadPatchLoad& load, bool limit_surface);

/// Throws std::invalid_argument naming the field when a parameter is not physical
/// (kappa in (0, 1], c >= 0, v0 > 0, all finite).
void CheckRubberPadFriction(const RubberPadFriction& law);

}  // namespace slip
