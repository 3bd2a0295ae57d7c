#pragma once
// Contact material of a link, read from the URDF's contact sidecar (see assets/README.md).

#include <optional>
#include <string>

#include "engine/core/rubber_pad_friction.h"

namespace slip {

struct ContactMaterial {
  double lateral_friction = 0.5;     // Coulomb coefficient, combined by product in Bullet [-]
  double spinning_friction = 0.0;    // torsional friction length: tau_max = s * N [m]
  double rolling_friction = 0.0;     // rolling friction length [m]
  double restitution = 0.0;          // [-]
  double contact_stiffness = 0.0;    // [N/m]; 0 = rigid (solver ERP/CFM)
  double contact_damping = 0.0;      // [N s/m]; used with contact_stiffness
  double patch_length = 0.0;         // contact patch extent along the object's long axis [m]; 0 = point
  double patch_width = 0.0;          // contact patch extent across it [m]
  bool deformable = false;           // soft object: softer contact, larger patch
  bool from_sidecar = false;         // set by the contact sidecar (else Bullet-like defaults)
  /// The sliding law of this surface against its partner (breakaway and rate strengthening, see
  /// rubber_pad_friction.h): given on the gripper's pads; an object's own block overrides the pads'.
  std::optional<RubberPadFriction> rubber;
};

}  // namespace slip
