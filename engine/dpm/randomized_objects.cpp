#include "engine/dpm/randomized_objects.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/core/config_error.h"
#include "engine/core/mesh_mass_properties.h"
#include "engine/dpm/draw_stream.h"
#include "engine/sim/object_defaults.h"
#include "tools/asset_gen/asset_files.h"
#include "tools/asset_gen/extrusion_mesh.h"
#include "tools/asset_gen/lathe_mesh.h"
#include "tools/asset_gen/number_format.h"
#include "tools/asset_gen/obj_writer.h"
#include "tools/asset_gen/sidecar_writer.h"
#include "tools/asset_gen/stl_writer.h"
#include "tools/asset_gen/urdf_writer.h"

namespace slip {
namespace {

using asset_gen::ShadedMesh;
using P = Eigen::Vector2d;

constexpr uint64_t kPoolSalt = 0x6f626a6563747321ULL;  // object seeds differ from demo seeds of the same number
constexpr double kGraspHeight = 0.025;     // grasp frame above the bottom end, as the bundled objects [m]
constexpr double kMinComDistance = 0.020;  // COM at least this far above the grasp axis (it pivots) [m]
constexpr double kPadHalfLength = 0.01875;  // the pad along the object's axis [m]
constexpr double kMaxPatchLength = 0.0375;  // the pad's length [m]
constexpr double kMaxPatchWidth = 0.022;    // the pad's width [m]
constexpr int kTries = 64;
constexpr int kVisualSegments = 48;
constexpr int kCollisionSegments = 16;
constexpr int kMassSegments = 360;

uint64_t ObjectSeed(uint64_t seed, int index) {
  uint64_t s = seed ^ kPoolSalt;
  DrawStream a(s);
  DrawStream b(a.Next() ^ static_cast<uint64_t>(index));
  return b.Next();
}

double RoundTo(double v, double step) { return std::round(v / step) * step; }

// a name drawn by weight (names in map order)
std::string Pick(DrawStream& rng, const std::map<std::string, double>& weights) {
  double total = 0.0;
  for (const auto& [name, w] : weights) total += w;
  double u = rng.Unit() * total;
  std::string last;
  for (const auto& [name, w] : weights) {
    if (w <= 0.0) continue;
    last = name;
    if (u < w) return name;
    u -= w;
  }
  return last;
}

// fillets no longer than a third of either neighbouring segment
std::vector<double> Fillets(const std::vector<P>& corners, double wanted) {
  std::vector<double> f(corners.size(), 0.0);
  for (size_t i = 1; i + 1 < corners.size(); ++i) {
    const double shortest = std::min((corners[i] - corners[i - 1]).norm(), (corners[i + 1] - corners[i]).norm());
    f[i] = std::min(wanted, shortest / 3.0);
  }
  return f;
}

// (r, z) profile of a lathe shape, z = 0 at the bottom end
std::vector<P> Profile(const GeneratedObject& o) {
  if (o.shape == "bottle") {
    const double body_top = o.length - o.neck_length;
    const double shoulder = 0.4 * o.neck_length;
    return {P(0, 0), P(o.radius, 0), P(o.radius, body_top), P(o.neck_radius, body_top + shoulder),
            P(o.neck_radius, o.length), P(0, o.length)};
  }
  return {P(0, 0), P(o.radius, 0), P(o.radius, o.length), P(0, o.length)};
}

// the regular n-gon with apothem r, a face centred on +x (and, n even, on -x)
std::vector<P> PrismSection(int sides, double apothem) {
  std::vector<P> out;
  const double circum = apothem / std::cos(M_PI / sides);
  for (int k = 0; k < sides; ++k) {
    const double a = (k - 0.5) * 2.0 * M_PI / sides;
    out.emplace_back(circum * std::cos(a), circum * std::sin(a));
  }
  return out;
}

void Shift(TriangleMesh& mesh, double dz) {
  for (Eigen::Vector3d& v : mesh.vertices) v.z() += dz;
}

struct Geometry {
  ShadedMesh visual;
  TriangleMesh collision;
  double centroid_z = 0.0;                              // [m]
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();    // about the centroid, for the drawn mass [kg m^2]
};

Eigen::Matrix3d Clean(const Eigen::Matrix3d& inertia) {
  const double tiny = 1e-12 * inertia.cwiseAbs().maxCoeff();
  Eigen::Matrix3d out = inertia;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (std::abs(out(i, j)) < tiny) out(i, j) = 0.0;
  return out;
}

Geometry MakeGeometry(const GeneratedObject& o) {
  Geometry g;
  if (o.shape == "prism") {
    const std::vector<P> section = PrismSection(o.sides, o.radius);
    g.visual = asset_gen::MakeExtrusion(section, 0.0, o.length);
    g.collision = g.visual.mesh;
    const MeshMassProperties props = ComputeMassProperties(g.collision);
    g.centroid_z = props.com.z();
    g.inertia = props.inertia_per_density * (o.mass / props.volume);
    return g;
  }
  const std::vector<P> corners = Profile(o);
  const std::vector<double> fillets = Fillets(corners, std::min(0.003, 0.2 * o.radius));
  const std::vector<P> fine = asset_gen::RoundCorners(corners, fillets, 4);
  const std::vector<P> coarse = asset_gen::RoundCorners(corners, fillets, 1);
  asset_gen::LatheOptions visual;
  visual.segments = kVisualSegments;
  g.visual = asset_gen::MakeLathe(fine, visual);
  // collision: circumscribed, a flat face centred on the grasp axis at exactly the surface radius
  asset_gen::LatheOptions collision;
  collision.segments = kCollisionSegments;
  collision.phase = M_PI / kCollisionSegments;
  collision.radius_scale = 1.0 / std::cos(M_PI / kCollisionSegments);
  g.collision = asset_gen::MakeLathe(coarse, collision).mesh;
  if (o.shape == "tube") {
    // a thick-walled tube (its end plugs' mass left out): centroid mid-length
    const double ri = o.radius - o.wall, s = o.radius * o.radius + ri * ri;
    g.centroid_z = 0.5 * o.length;
    const double ixx = o.mass * (3.0 * s + o.length * o.length) / 12.0;
    g.inertia = Eigen::Vector3d(ixx, ixx, 0.5 * o.mass * s).asDiagonal();
    return g;
  }
  asset_gen::LatheOptions mass;
  mass.segments = kMassSegments;
  const MeshMassProperties props = ComputeMassProperties(asset_gen::MakeLathe(fine, mass).mesh);
  g.centroid_z = props.com.z();
  g.inertia = props.inertia_per_density * (o.mass / props.volume);
  return g;
}

Eigen::Vector4d Colour(const std::string& material) {
  if (material == "metal") return {0.7, 0.72, 0.75, 1};
  if (material == "cardboard") return {0.65, 0.5, 0.33, 1};
  if (material == "foam") return {0.9, 0.6, 0.3, 1};
  return {0.85, 0.87, 0.9, 1};
}

// one draw of the object's parameters; false when they give no valid object
bool Draw(const DomainRandomization& spec, DrawStream& rng, GeneratedObject& o) {
  o.shape = Pick(rng, spec.shapes);
  o.material = Pick(rng, spec.materials);
  const bool known_shape = o.shape == "cylinder" || o.shape == "prism" || o.shape == "bottle" || o.shape == "tube";
  if (!known_shape || !FindMaterialPreset(o.material))
    throw ConfigError(fmt::format("{}: shapes and materials need a known name with a weight > 0 ({}; {})",
                                  spec.source.empty() ? "randomization spec" : spec.source, DomainShapeNames(),
                                  MaterialPresetNames()));
  o.radius = RoundTo(rng.In(spec.radius), 1e-4);
  o.length = RoundTo(rng.In(spec.length), 1e-4);
  o.mass = RoundTo(rng.In(spec.mass), 1e-3);
  o.com_offset = rng.In(spec.com_offset);
  const double friction_scale = rng.In(spec.friction_scale);
  o.patch_scale = rng.In(spec.patch_scale);
  o.sides = 0;
  o.neck_radius = o.neck_length = o.wall = 0.0;
  if (o.shape == "prism") {
    const DrawIntRange& n = spec.prism_sides;
    const int lo = n.min + (n.min % 2), evens = (n.max - lo) / 2 + 1;
    o.sides = lo + 2 * rng.In(DrawIntRange{0, evens - 1});
  } else if (o.shape == "bottle") {
    o.neck_radius = RoundTo(o.radius * rng.In(spec.neck_radius_ratio), 1e-4);
    o.neck_length = RoundTo(o.length * rng.In(spec.neck_length_ratio), 1e-4);
    if (o.length - o.neck_length < kGraspHeight + kPadHalfLength + 0.005) return false;
  } else if (o.shape == "tube") {
    o.wall = RoundTo(rng.In(spec.wall_thickness), 1e-4);
    if (o.wall <= 0.0 || o.wall >= o.radius) return false;
  }
  const MaterialPreset& preset = *FindMaterialPreset(o.material);
  o.deformable = preset.deformable;
  o.lateral_friction = RoundTo(preset.lateral_friction * friction_scale, 0.01);
  o.patch_length = RoundTo(std::min(kMaxPatchLength, preset.patch_length * o.patch_scale), 1e-4);
  o.patch_width = RoundTo(std::min(kMaxPatchWidth, PresetPatchWidth(preset, o.radius) * o.patch_scale), 1e-4);
  return o.lateral_friction > 0.0 && o.patch_length > 0.0 && o.patch_width > 0.0;
}

asset_gen::AssetFiles ObjectFiles(const GeneratedObject& o, const Geometry& g, double com_z) {
  using namespace asset_gen;
  AssetFiles files;
  const std::string& n = o.name;
  ShadedMesh visual = g.visual;
  Shift(visual.mesh, -com_z);
  TriangleMesh collision = g.collision;
  Shift(collision, -com_z);
  AddFile(files, n + "/meshes/" + n + "_visual.obj", WriteObj(visual, n + "_visual"));
  AddFile(files, n + "/meshes/" + n + "_collision.stl", WriteBinaryStl(collision, n + "_collision"));

  const std::string what =
      o.shape == "prism"    ? fmt::format("{}-sided prism, {} mm across the flats", o.sides, Trimmed(2e3 * o.radius, 1))
      : o.shape == "bottle" ? fmt::format("bottle, body {} mm, neck {} mm across", Trimmed(2e3 * o.radius, 1),
                                          Trimmed(2e3 * o.neck_radius, 1))
      : o.shape == "tube"   ? fmt::format("tube, {} mm across, wall {} mm", Trimmed(2e3 * o.radius, 1), Trimmed(1e3 * o.wall, 1))
                            : fmt::format("cylinder, {} mm across", Trimmed(2e3 * o.radius, 1));
  const std::string description = fmt::format("generated {} ({}), {} mm long, {} g", what, o.material,
                                              Trimmed(1e3 * o.length, 1), Trimmed(1e3 * o.mass, 0));
  UrdfInertial in;
  in.mass = o.mass;
  in.inertia = Clean(g.inertia);
  UrdfRobot robot = MeshObjectUrdf(n, in, Colour(o.material), o.com_distance);
  robot.header_comment = {n + ", generated by slipsim's domain randomization (engine/dpm/randomized_objects.cpp).",
                          description + ".",
                          "body origin = COM, +z = long axis; grasp: on the axis, x = grasp axis, +z toward the far end."};
  AddFile(files, n + "/" + n + ".urdf", WriteUrdf(robot));

  const MaterialPreset& preset = *FindMaterialPreset(o.material);
  Sidecar sidecar;
  sidecar.header_comment = {"contact material of " + n + ".urdf, generated by slipsim's domain randomization.",
                            fmt::format("preset {}: friction x {:.4f}, patch x {:.4f}; format: assets/README.md.",
                                        o.material, o.lateral_friction / preset.lateral_friction, o.patch_scale)};
  SidecarMaterial m;
  m.lateral_friction = o.lateral_friction;
  m.deformable = o.deformable;
  m.contact_stiffness_n_per_m = preset.contact_stiffness;
  m.contact_damping_n_s_per_m = preset.contact_damping;
  m.patch_length_mm = 1e3 * o.patch_length;
  m.patch_width_mm = 1e3 * o.patch_width;
  sidecar.links = {{"body", m}};
  SidecarObject so;
  so.id = n;
  so.description = description;
  so.mass_kg = o.mass;
  so.surface_radius_mm = 1e3 * o.radius;
  so.deformable = o.deformable;
  so.com_distance_mm = 1e3 * o.com_distance;
  so.material = o.material;
  sidecar.object = so;
  AddFile(files, n + "/" + n + ".contact.yaml", WriteSidecar(sidecar));
  return files;
}

}  // namespace

std::map<std::string, double> GeneratedObject::Draws() const {
  std::map<std::string, double> d = {
      {"object_index", 1.0 * index},
      {"object_radius_m", radius},
      {"object_length_m", length},
      {"object_mass_kg", mass},
      {"object_com_offset_m", com_offset},
      {"object_com_distance_m", com_distance},
      {"object_lateral_friction", lateral_friction},
      {"object_patch_scale", patch_scale},
      {"object_patch_length_m", patch_length},
      {"object_patch_width_m", patch_width},
      {"object_deformable", deformable ? 1.0 : 0.0},
  };
  if (shape == "prism") d["object_prism_sides"] = sides;
  if (shape == "bottle") {
    d["object_neck_radius_m"] = neck_radius;
    d["object_neck_length_m"] = neck_length;
  }
  if (shape == "tube") d["object_wall_m"] = wall;
  return d;
}

GeneratedObject GenerateObject(const DomainRandomization& spec, uint64_t seed, int index, const std::string& dir) {
  DrawStream rng(ObjectSeed(seed, index));
  GeneratedObject o;
  o.index = index;
  for (int attempt = 0; attempt < kTries; ++attempt) {
    if (!Draw(spec, rng, o)) continue;
    const Geometry g = MakeGeometry(o);
    const double com_z = g.centroid_z + o.com_offset;
    o.com_distance = RoundTo(com_z - kGraspHeight, 1e-6);
    if (o.com_distance < kMinComDistance || com_z > o.length - 0.005) continue;
    o.name = fmt::format("rand_{:04d}_{}", index, o.shape);
    o.urdf = dir + "/" + o.name + "/" + o.name + ".urdf";
    const asset_gen::AssetFiles files = ObjectFiles(o, g, com_z);
    try {
      asset_gen::WriteAssetFiles(files, dir);
    } catch (const std::runtime_error& e) {
      throw ConfigError(dir + ": cannot write generated object " + o.name + ": " + e.what());
    }
    return o;
  }
  throw ConfigError(fmt::format("{}: object {}: no valid object in {} draws (a COM within {} mm of the grasp or "
                                "outside the body, or a bottle body too short): widen length_m or narrow com_offset_m",
                                spec.source.empty() ? "randomization spec" : spec.source, index, kTries,
                                1e3 * kMinComDistance));
}

std::vector<GeneratedObject> GenerateObjectPool(const DomainRandomization& spec, uint64_t seed, const std::string& dir) {
  std::vector<GeneratedObject> pool;
  for (int k = 0; k < spec.pool_size; ++k) pool.push_back(GenerateObject(spec, seed, k, dir));
  return pool;
}

}  // namespace slip
