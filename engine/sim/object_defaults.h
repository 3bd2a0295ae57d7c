#pragma once
// Objects users bring: what a single-body URDF without (or with a partial) contact sidecar is
// simulated with. The values the sidecar gives win, key by key; the rest come from a material
// preset and from the geometry: the grasp frame sits on the body's longest principal axis at
// a given distance below the centre of mass (by default moved farther from it until the part
// beyond the grasp axis clears the gripper's palm as it turns), its x axis (the grasp axis, through both pads)
// across the narrower of the two other principal directions, centred between the surfaces;
// the surface radius is half the width across the grasp axis there, measured on the collision
// geometry as the simulator sees it.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/sim/contact_sidecar.h"

namespace slip {

struct RobotModel;

/// The grasp's default distance below the centre of mass along the longest principal axis [m];
/// also the shortest lever the palm-clearance rule leaves the COM above the grasp axis.
constexpr double kDefaultGraspOffset = 0.030;
/// Steps the palm-clearance rule moves the inferred grasp by [m].
constexpr double kGraspOffsetStep = 0.001;
/// The widest object the gripper closes on (the 2F-85's stroke) [m].
constexpr double kGripperStroke = 0.085;

/// A contact material for objects without one: friction, softness and the patch model.
struct MaterialPreset {
  std::string name;
  std::string description;
  double lateral_friction = 0.0;   // Coulomb coefficient against the pads' silicone [-]
  bool deformable = false;         // soft surface: a skin in series with the pads
  double contact_stiffness = 0.0;  // [N/m]; 0 = rigid
  double contact_damping = 0.0;    // [N s/m]
  double patch_length = 0.0;       // contact patch along the object's long axis [m]
  double patch_width = 0.0;        // across it [m]; 0 = a Hertz line contact of the pad on the
                                   // surface radius (PresetPatchWidth)
};

/// plastic, metal, cardboard, foam.
const std::vector<MaterialPreset>& MaterialPresets();
const MaterialPreset* FindMaterialPreset(const std::string& name);
std::string MaterialPresetNames();  ///< "plastic, metal, cardboard, foam"
/// Patch width of a preset on a surface of radius `surface_radius` [m]: its fixed width, or the
/// Hertz line contact 2 sqrt(4 F R / (pi L E*)) of the silicone pad (E* 2.67 MPa) at F = 10 N
/// over the patch length L, at most the pad's 22 mm [m].
double PresetPatchWidth(const MaterialPreset& preset, double surface_radius);

struct ObjectDefaults {
  std::string material = "plastic";          // preset name
  // grasp below the COM along the longest principal axis [m]: given (--grasp-offset-mm), used as
  // is; unset, kDefaultGraspOffset, moved farther from the COM in kGraspOffsetStep steps to the
  // first grasp where the body's farthest point beyond the grasp axis (from that axis, on the
  // collision geometry) is at most palm_distance - kPalmMargin, the pads' patch (the preset's
  // patch length along the long axis) lies on the body and the width fits max_width; kept at
  // the default when no grasp does (ObjectInfo::grasp_note says which)
  std::optional<double> grasp_offset;
  std::optional<double> palm_distance;  // pads' centre to the gripper base's face [m]; unset: the
                                        // bundled 2F-85's (BundledGripperPalmDistance, 55 mm)
  double max_width = kGripperStroke;          // widest graspable width at the grasp [m]
};

/// The defaults LoadObjectUrdf uses when none are passed: set once by the command line
/// (--material, --grasp-offset-mm) before anything loads. Thread-safe.
void SetProcessObjectDefaults(const ObjectDefaults& defaults);
ObjectDefaults ProcessObjectDefaults();

/// True for a model CompleteObject accepts: no moving joints and some collision geometry.
bool IsGraspableBody(const RobotModel& model);

/// Makes `model` a graspable object: the body link's material (each key the sidecar does not
/// give from the preset), the ObjectInfo (each missing key inferred, listed in `inferred`) and,
/// unless the sidecar names a URDF link, a massless grasp link fixed to the body. Throws
/// ConfigError naming the file and the problem: moving joints, no collision geometry, an
/// unknown preset, a grasp frame outside the body, a body wider than defaults.max_width, a
/// sidecar that sets the contact patch to nothing.
/// `sidecar` is null when there is none.
void CompleteObject(RobotModel& model, const ContactSidecar* sidecar, const ObjectDefaults& defaults);

/// LoadUrdf of an object to grasp, completed by CompleteObject with `defaults` (the process
/// defaults when absent).
std::shared_ptr<const RobotModel> LoadObjectUrdf(const std::string& file,
                                                 const std::optional<ObjectDefaults>& defaults = std::nullopt);

/// The sidecar keys whose values were inferred for `model`'s object, each with its value and
/// unit ("surface_radius_mm 25", "lateral_friction 0.65 (plastic)"); empty for a complete sidecar.
std::vector<std::string> InferredValues(const RobotModel& model);

}  // namespace slip
