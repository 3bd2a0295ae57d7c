#pragma once
// Text of a contact sidecar (<stem>.contact.yaml, format slipsim-contact-1, see assets/README.md).

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace slip::asset_gen {

struct SidecarMaterial {
  double lateral_friction = 0.5;           // [-]
  double spinning_friction_m = 0.0;        // [m]
  double rolling_friction_m = 0.0;         // [m]
  double restitution = 0.0;                // [-]
  double contact_stiffness_n_per_m = 0.0;  // 0 = rigid
  double contact_damping_n_s_per_m = 0.0;
  double patch_length_mm = 0.0;  // along the object's long axis / the pad's length
  double patch_width_mm = 0.0;
  bool deformable = false;
  // the sliding law of the pair (pads): breakaway ratio, strengthening per e-fold, v0
  std::optional<double> rubber_kinetic_ratio;              // [-]
  double rubber_rate_strengthening = 0.0;                  // [-]
  double rubber_reference_slip_speed_mm_s = 0.0;           // [mm/s]
};

struct SidecarObject {
  std::string id;
  std::string description;
  int paper_object = 0;  // 1..8, the paper's Table I
  double mass_kg = 0.0;
  double surface_radius_mm = 0.0;
  bool deformable = false;
  std::string grasp_frame = "grasp";
  double com_distance_mm = 0.0;
  std::string material;  // material preset name (plastic, metal, ...); written only when set
};

struct Sidecar {
  std::vector<std::string> header_comment;                     // "# " lines at the top
  std::vector<std::pair<std::string, SidecarMaterial>> links;  // in file order
  std::optional<SidecarObject> object;
};

/// The YAML text; numbers with fixed decimals so the bytes are deterministic.
std::string WriteSidecar(const Sidecar& sidecar);

}  // namespace slip::asset_gen
