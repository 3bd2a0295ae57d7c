#pragma once
// Generated objects for domain randomization: each drawn from a spec (domain_randomization.h) and
// written as the bundled objects are (tools/asset_gen's URDF, mesh and sidecar writers): a URDF with
// its body origin at the COM and +z along the long axis, a `grasp` frame 25 mm up from the bottom
// end, a visual OBJ, a collision STL whose flat faces sit on the grasp axis at exactly the surface
// radius, and a complete contact sidecar from a material preset. Object k of a pool draws from its
// own seed (splitmix of the pool seed and k), so a pool does not depend on the order or the number
// of objects generated, and the same (spec, seed) writes the same bytes.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "engine/dpm/domain_randomization.h"

namespace slip {

struct GeneratedObject {
  int index = 0;                 // k in the pool
  std::string name;              // rand_KKKK_<shape>: the URDF stem and the object id in its sidecar
  std::string urdf;              // <dir>/<name>/<name>.urdf
  std::string shape;             // cylinder, prism, bottle, tube
  std::string material;          // the material preset (plastic, metal, cardboard, foam)
  int sides = 0;                 // prism: n of its regular n-gon section (0 otherwise) [-]
  double radius = 0.0;           // half the width across the grasp axis (a prism's apothem), to 0.1 mm [m]
  double length = 0.0;           // [m]
  double mass = 0.0;             // to 1 g [kg]
  double com_offset = 0.0;       // COM from the uniform solid's centroid along +z [m]
  double com_distance = 0.0;     // COM from the grasp axis [m]
  double neck_radius = 0.0;      // bottle [m]
  double neck_length = 0.0;      // bottle: neck and shoulder [m]
  double wall = 0.0;             // tube wall [m]
  double lateral_friction = 0.0;  // the sidecar's Coulomb coefficient (preset x friction_scale, to 0.01) [-]
  double patch_scale = 1.0;      // x the preset's patch [-]
  double patch_length = 0.0;     // [m], to 0.1 mm
  double patch_width = 0.0;      // [m], to 0.1 mm
  bool deformable = false;

  /// The drawn values as named numbers, SI units in the names (object_radius_m, object_mass_kg, ...).
  std::map<std::string, double> Draws() const;
};

/// Object `index` of the pool (spec, seed), its files written under dir/<name>/.
/// Throws ConfigError when the files cannot be written, or when the spec's ranges give no valid
/// object in 64 tries (a COM within 20 mm of the grasp or outside the body, a bottle body too short
/// for the pads).
GeneratedObject GenerateObject(const DomainRandomization& spec, uint64_t seed, int index, const std::string& dir);

/// Objects 0..spec.pool_size-1.
std::vector<GeneratedObject> GenerateObjectPool(const DomainRandomization& spec, uint64_t seed, const std::string& dir);

}  // namespace slip
