#pragma once
// What the simulator hands the tactile model per pad and physics step: contact geometry and forces only.

#include <Eigen/Core>
#include <array>

#include "engine/tactile/taxel_layout.h"

namespace slip {

/// One pad's contact, sampled at the physics rate (1 kHz). Pad frame: origin at the centre of the pad's
/// contact surface, +z = pad normal into the object, +x along the 22 mm width (columns), +y along the
/// 37.5 mm length (rows). The model never sees object poses or angles.
struct PadContactInput {
  /// [m] distance along +z from each taxel centre (on the pad surface) to the object's surface;
  /// +inf where the ray misses, negative where the surface is inside the pad (penetration).
  /// Index = row * cols + col (see TaxelLayout).
  std::array<double, kTaxelsPerPad> gap;
  double normal_force = 0.0;                                 ///< [N] total normal force on the pad, >= 0
  Eigen::Vector2d slip_velocity = Eigen::Vector2d::Zero();   ///< [m/s] object surface rel. pad, pad (x, y)
  double spin_velocity = 0.0;                                ///< [rad/s] object rel. pad about the pad normal

  /// A pad that touches nothing: every gap +inf, no force, no slip.
  static PadContactInput NoContact();
};

}  // namespace slip
