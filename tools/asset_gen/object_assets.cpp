#include "tools/asset_gen/object_assets.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/core/mesh_mass_properties.h"
#include "tools/asset_gen/sidecar_writer.h"
#include "tools/asset_gen/extrusion_mesh.h"
#include "tools/asset_gen/lathe_mesh.h"
#include "tools/asset_gen/number_format.h"
#include "tools/asset_gen/obj_writer.h"
#include "tools/asset_gen/stl_writer.h"
#include "tools/asset_gen/urdf_writer.h"

namespace slip::asset_gen {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kVisualSegments = 48;
constexpr int kCollisionSegments = 16;  // collision cost in Bullet grows with the hull vertex count
constexpr int kMassSegments = 360;

// contact-patch estimate for rigid objects: hertz line contact of the silicone pad on a cylinder
constexpr double kPatchLength = 0.020;  // contact length along the object [m]
constexpr double kPadModulus = 2.67e6;  // E* of the pad, E 2 MPa, nu 0.5 [Pa]
constexpr double kNominalForce = 10.0;  // [N]

struct ObjectSpec {
  std::string id;
  int paper_object = 0;         // the paper's Table I (README "The paper's numbers")
  double mass = 0.0;            // [kg]
  double surface_radius = 0.0;  // [m]
  bool deformable = false;
  std::string shape;                     // what the solid stands for
  std::vector<Eigen::Vector2d> corners;  // (r, z) [m], z = 0 at the end near the grasp
  std::vector<double> fillets;           // per corner [m]
  double grasp_z = 0.0;                  // grasp height on the profile [m]
  Eigen::Vector4d rgba = Eigen::Vector4d::Ones();
  double friction = 0.7;  // object's Coulomb coefficient [-]
  // a prism instead of a lathe (faces curved with surface_radius, narrower than 2 radii)
  double prism_half_width = 0.0;  // [m] along the grasp axis; 0 = lathe
  double prism_half_depth = 0.0;  // [m]
  double prism_length = 0.0;      // [m]
};

using P = Eigen::Vector2d;

ObjectSpec Spec(const std::string& id, int paper_object, double mass, double surface_radius,
                bool deformable, const std::string& shape) {
  ObjectSpec s;
  s.id = id;
  s.paper_object = paper_object;
  s.mass = mass;
  s.surface_radius = surface_radius;
  s.deformable = deformable;
  s.shape = shape;
  return s;
}

// surface radius = the profile's largest radius, so the convex hull Bullet uses touches the
// pads at exactly that radius; profiles run from the bottom centre to the top centre
std::vector<ObjectSpec> Specs() {
  std::vector<ObjectSpec> out;
  ObjectSpec s = Spec("train_a", 1, 0.519, 0.046, true,
                      "soft, partly filled flask in a foam sleeve: a 60 mm wide prism whose two "
                      "contact faces are nearly flat (curvature radius 46 mm), 60 mm deep");
  // a 92 mm wide cylinder would not fit the 85 mm stroke: the paper's 4.6 cm is the curvature
  s.prism_half_width = 0.030;
  s.prism_half_depth = 0.030;
  s.prism_length = 0.22;
  s.grasp_z = 0.025;
  s.rgba = Eigen::Vector4d(0.33, 0.45, 0.62, 1);
  s.friction = 0.8;
  out.push_back(s);

  s = Spec(
      "train_b", 2, 0.099, 0.016, false,
      "rigid PVC tube, 32 mm outer diameter, with flush end plugs (carries the accelerometer)");
  s.corners = {P(0, 0), P(0.016, 0), P(0.016, 0.16), P(0, 0.16)};
  s.fillets = {0, 0.002, 0.002, 0};
  s.grasp_z = 0.025;
  s.rgba = Eigen::Vector4d(0.82, 0.82, 0.8, 1);
  s.friction = 0.7;
  out.push_back(s);

  s = Spec("object_3", 3, 0.174, 0.032, false,
           "rigid HDPE vitamin bottle with a screw cap, partly filled");
  s.corners = {P(0, 0),         P(0.032, 0),      P(0.032, 0.1),   P(0.022, 0.11),
               P(0.022, 0.112), P(0.0235, 0.112), P(0.0235, 0.13), P(0, 0.13)};
  s.fillets = {0, 0.004, 0.006, 0.002, 0, 0, 0.002, 0};
  s.grasp_z = 0.022;
  s.rgba = Eigen::Vector4d(0.95, 0.95, 0.9, 1);
  s.friction = 0.75;  // HDPE on silicone: 0.6..0.8; 0.6 let it drop out before it turned
  out.push_back(s);

  s = Spec("object_4", 4, 0.119, 0.02, true,
           "toothpaste tube (lathe approximation): cap, round shoulder, tapering to the crimped "
           "end");
  s.corners = {P(0, 0),        P(0.009, 0),   P(0.009, 0.014), P(0.012, 0.014),
               P(0.02, 0.024), P(0.02, 0.06), P(0.005, 0.18),  P(0, 0.18)};
  s.fillets = {0, 0.0015, 0, 0, 0.004, 0.02, 0.001, 0};
  s.grasp_z = 0.034;
  s.rgba = Eigen::Vector4d(0.92, 0.92, 0.95, 1);
  s.friction = 0.7;
  out.push_back(s);

  s = Spec("object_5", 5, 0.124, 0.022, false,
           "aluminium aerosol can (deodorant, partly used) with a plastic cap");
  s.corners = {P(0, 0),          P(0.022, 0),      P(0.022, 0.118), P(0.0195, 0.121),
               P(0.0195, 0.123), P(0.0215, 0.123), P(0.0215, 0.15), P(0, 0.15)};
  s.fillets = {0, 0.003, 0.002, 0, 0, 0, 0.008, 0};
  s.grasp_z = 0.025;
  s.rgba = Eigen::Vector4d(0.2, 0.32, 0.7, 1);
  s.friction = 0.6;
  out.push_back(s);

  s = Spec("object_6", 6, 0.121, 0.038, true,
           "rolled-up cotton hand towel, tied into a soft cylinder");
  s.corners = {P(0, 0), P(0.038, 0), P(0.038, 0.15), P(0, 0.15)};
  s.fillets = {0, 0.01, 0.01, 0};
  s.grasp_z = 0.03;
  s.rgba = Eigen::Vector4d(0.9, 0.62, 0.3, 1);
  s.friction = 0.8;
  out.push_back(s);

  s = Spec("object_7", 7, 0.194, 0.021, false,
           "aluminium LED flashlight with batteries, plain cylindrical body");
  s.corners = {P(0, 0), P(0.021, 0), P(0.021, 0.163), P(0.019, 0.168), P(0, 0.168)};
  s.fillets = {0, 0.003, 0.001, 0.001, 0};
  s.grasp_z = 0.025;
  s.rgba = Eigen::Vector4d(0.15, 0.15, 0.16, 1);
  s.friction = 0.6;
  out.push_back(s);

  s = Spec("object_8", 8, 0.104, 0.025, false,
           "rigid plastic spice shaker with a domed shaker cap, half full");
  s.corners = {P(0, 0),        P(0.025, 0),     P(0.025, 0.0985), P(0.0235, 0.1),
               P(0.0245, 0.1), P(0.0245, 0.12), P(0, 0.12)};
  s.fillets = {0, 0.003, 0.0015, 0, 0, 0.007, 0};
  s.grasp_z = 0.022;
  s.rgba = Eigen::Vector4d(0.88, 0.82, 0.55, 1);
  s.friction = 0.65;
  out.push_back(s);
  return out;
}

// radius of a profile polyline at height z (largest if several segments cross z) [m]
double RadiusAt(const std::vector<Eigen::Vector2d>& profile, double z) {
  double r = 0.0;
  for (size_t i = 0; i + 1 < profile.size(); ++i) {
    const Eigen::Vector2d& a = profile[i];
    const Eigen::Vector2d& b = profile[i + 1];
    if (z < std::min(a.y(), b.y()) || z > std::max(a.y(), b.y())) continue;
    const double t = b.y() == a.y() ? 1.0 : (z - a.y()) / (b.y() - a.y());
    r = std::max(r, a.x() + t * (b.x() - a.x()));
  }
  return r;
}

void Shift(TriangleMesh& mesh, double dz) {
  for (Eigen::Vector3d& v : mesh.vertices) v.z() += dz;
}

SidecarMaterial MaterialOf(const ObjectSpec& spec) {
  SidecarMaterial m;
  m.lateral_friction = spec.friction;
  m.deformable = spec.deformable;
  if (spec.deformable) {
    // soft surface: compliant contact, a patch as wide as the flattening
    m.contact_stiffness_n_per_m = 1.0e4;
    m.contact_damping_n_s_per_m = 40.0;
    m.patch_length_mm = 22.0;
    m.patch_width_mm = spec.surface_radius > 0.03 ? 12.0 : 8.0;
  } else {
    // rigid: the pad gives the compliance; hertz half width b = sqrt(4 F R / (pi L E*))
    const double b =
        std::sqrt(4.0 * kNominalForce * spec.surface_radius / (kPi * kPatchLength * kPadModulus));
    m.patch_length_mm = 1000.0 * kPatchLength;
    m.patch_width_mm = std::round(2.0 * b * 1e4) / 10.0;
  }
  return m;
}

// inertia with round-off below 1e-12 of its largest entry set to zero
Eigen::Matrix3d Clean(const Eigen::Matrix3d& inertia) {
  const double tiny = 1e-12 * inertia.cwiseAbs().maxCoeff();
  Eigen::Matrix3d out = inertia;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      if (std::abs(out(i, j)) < tiny) out(i, j) = 0.0;
    }
  }
  return out;
}

// the URDF, meshes and sidecar of one object; meshes in the body frame (origin = COM)
ObjectSummary WriteObjectFiles(AssetFiles& files, const ObjectSpec& spec, const ShadedMesh& visual,
                               const TriangleMesh& collision, const MeshMassProperties& props, double d,
                               double length) {
  const std::string dir = "objects/" + spec.id + "/";
  AddFile(files, dir + "meshes/" + spec.id + "_visual.obj",
          WriteObj(visual, spec.id + "_visual"));
  AddFile(files, dir + "meshes/" + spec.id + "_collision.stl",
          WriteBinaryStl(collision, spec.id + "_collision"));

  // urdf: body with its COM at the origin, long axis +z; grasp frame d below the COM
  UrdfInertial in;
  in.mass = spec.mass;
  in.inertia = Clean(props.inertia_per_density * (spec.mass / props.volume));
  UrdfRobot robot = MeshObjectUrdf(spec.id, in, spec.rgba, d);
  robot.header_comment = {
      spec.id + " (paper object " + std::to_string(spec.paper_object) + "), generated by " +
          "slip_asset_gen (tools/asset_gen/object_assets.cpp): do not edit.",
      spec.shape + ".",
      "body origin = COM, +z = long axis; grasp: on the axis, x = grasp axis, +z toward the far "
      "end."};
  AddFile(files, dir + spec.id + ".urdf", WriteUrdf(robot));

  // contact sidecar
  Sidecar sidecar;
  sidecar.header_comment = {
      "contact material of " + spec.id + ".urdf, generated by slip_asset_gen: do not edit.",
      "format: assets/README.md. friction, stiffness and patch are first estimates, to be "
      "calibrated.",
      "length " + Trimmed(1000.0 * length, 1) + " mm, density " +
          Trimmed(spec.mass / props.volume, 0) + " kg/m^3 (uniform solid)."};
  sidecar.links = {{"body", MaterialOf(spec)}};
  SidecarObject object;
  object.id = spec.id;
  object.description = spec.shape;
  object.paper_object = spec.paper_object;
  object.mass_kg = spec.mass;
  object.surface_radius_mm = 1000.0 * spec.surface_radius;
  object.deformable = spec.deformable;
  object.com_distance_mm = 1000.0 * d;
  sidecar.object = object;
  AddFile(files, dir + spec.id + ".contact.yaml", WriteSidecar(sidecar));

  return {spec.id, spec.shape, spec.mass, spec.surface_radius, length, d, props.volume,
          spec.mass / props.volume};
}

// a prism object (two curved contact faces), grasp near its bottom end
ObjectSummary AddPrismObject(AssetFiles& files, const ObjectSpec& spec) {
  const double r = spec.surface_radius, w = spec.prism_half_width, h = spec.prism_half_depth;
  const double length = spec.prism_length;
  const MeshMassProperties props =
      ComputeMassProperties(MakeExtrusion(TwoArcSection(r, w, h, 181), 0.0, length).mesh);
  const double com_z = props.com.z();
  const double d = com_z - spec.grasp_z;
  ShadedMesh visual = MakeExtrusion(TwoArcSection(r, w, h, 25), -com_z, length - com_z);
  const TriangleMesh collision = MakeExtrusion(TwoArcSection(r, w, h, 7), -com_z, length - com_z).mesh;
  return WriteObjectFiles(files, spec, visual, collision, props, d, length);
}

}  // namespace

std::vector<ObjectSummary> AddObjectAssets(AssetFiles& files) {
  std::vector<ObjectSummary> summaries;
  for (const ObjectSpec& spec : Specs()) {
    if (spec.prism_half_width > 0.0) {
      summaries.push_back(AddPrismObject(files, spec));
      continue;
    }
    const std::vector<Eigen::Vector2d> fine = RoundCorners(spec.corners, spec.fillets, 4);
    const std::vector<Eigen::Vector2d> coarse = RoundCorners(spec.corners, spec.fillets, 1);

    // the grasp must sit on the widest radius, and that radius must be the paper's
    double max_r = 0.0;
    for (const Eigen::Vector2d& p : fine) max_r = std::max(max_r, p.x());
    if (std::abs(RadiusAt(fine, spec.grasp_z) - spec.surface_radius) > 1e-9 ||
        std::abs(max_r - spec.surface_radius) > 1e-9) {
      throw std::logic_error(spec.id + ": profile radius at the grasp is not the surface radius");
    }

    // mass properties of the (nearly exact) solid of revolution
    LatheOptions mass_options;
    mass_options.segments = kMassSegments;
    const MeshMassProperties props = ComputeMassProperties(MakeLathe(fine, mass_options).mesh);
    const double com_z = props.com.z();
    const double d = com_z - spec.grasp_z;
    if (d < 0.03 || d > 0.10) {
      throw std::logic_error(spec.id + ": COM distance " + Trimmed(d, 4) +
                             " m outside 0.03..0.10 m");
    }
    const double length = spec.corners.back().y() - spec.corners.front().y();

    // visual: fine lathe; collision: coarse, circumscribed, faces centred on the grasp axis (x)
    LatheOptions visual_options;
    visual_options.segments = kVisualSegments;
    ShadedMesh visual = MakeLathe(fine, visual_options);
    Shift(visual.mesh, -com_z);
    LatheOptions collision_options;
    collision_options.segments = kCollisionSegments;
    collision_options.phase = kPi / kCollisionSegments;
    collision_options.radius_scale = 1.0 / std::cos(kPi / kCollisionSegments);
    TriangleMesh collision = MakeLathe(coarse, collision_options).mesh;
    Shift(collision, -com_z);
    summaries.push_back(WriteObjectFiles(files, spec, visual, collision, props, d, length));
  }
  return summaries;
}

}  // namespace slip::asset_gen
