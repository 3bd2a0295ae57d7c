#include "engine/sim/object_defaults.h"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <mutex>

#include "engine/core/config_error.h"
#include "engine/core/pivot_model.h"
#include "engine/sim/palm_clearance.h"
#include "engine/sim/rigid_body_groups.h"
#include "engine/sim/robot_model.h"
#include "engine/sim/urdf_loader.h"
#include "engine/sim/world.h"

namespace slip {
namespace {

constexpr double kDegToRad = M_PI / 180.0;
constexpr double kPadEffectiveModulus = 2.67e6;  // E* of the silicone pad on a rigid object [Pa]
constexpr double kHertzForce = 10.0;             // normal force the Hertz patch is sized at [N]
constexpr double kPadWidth = 0.022;              // the pad across the object's long axis [m]
constexpr double kRayReach = 2.0;                // rays start this far out [m] (objects are smaller)
constexpr double kTie = 1e-9;                    // relative: equal principal moments
constexpr double kProfileStep = 0.25;            // directions of the palm-clearance reach [deg]

std::mutex& DefaultsMutex() {
  static std::mutex m;
  return m;
}
ObjectDefaults& Defaults() {
  static ObjectDefaults d;
  return d;
}

// sidecar precision: positions to 1 um, angles to 1e-6 deg, patch to 0.01 mm, so a value
// written by `object-template` (shortest round-trip digits) reads back as the very same double
double RoundTo(double v, double per_unit) { return std::round(v * per_unit) / per_unit; }

Eigen::Isometry3d PoseOf(const std::array<double, 3>& xyz, const std::array<double, 3>& rpy) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  X.translation() = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
  return X;
}

// URDF roll, pitch, yaw of R = Rz(yaw) Ry(pitch) Rx(roll) [rad]
std::array<double, 3> RpyOf(const Eigen::Matrix3d& R) {
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  if (std::abs(R(2, 0)) > 1.0 - 1e-12) return {0.0, pitch, std::atan2(-R(0, 1), R(1, 1))};
  return {std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0))};
}

// a unit vector with its largest component positive
Eigen::Vector3d Canonical(const Eigen::Vector3d& v) {
  Eigen::Index k = 0;
  v.cwiseAbs().maxCoeff(&k);
  return v(k) < 0.0 ? Eigen::Vector3d(-v) : v;
}

// the body's collision geometry along lines, as the simulator's contacts see it
class Caster {
 public:
  explicit Caster(const RobotModel& model) { body_ = world_.AddModel(std::make_shared<RobotModel>(model), Eigen::Isometry3d::Identity()); }
  // the interval [lo, hi] (distances along u from p, lo <= hi) where the line p + t u is inside
  bool Chord(const Eigen::Vector3d& p, const Eigen::Vector3d& u, double& lo, double& hi) const {
    const Eigen::Vector3d a = p - kRayReach * u, b = p + kRayReach * u;
    double da = 0.0, db = 0.0;
    world_.RayDistances(body_, &a, 1, u, 2.0 * kRayReach, &da);
    world_.RayDistances(body_, &b, 1, -u, 2.0 * kRayReach, &db);
    if (!std::isfinite(da) || !std::isfinite(db)) return false;
    lo = da - kRayReach;
    hi = kRayReach - db;
    return lo <= hi;
  }

 private:
  World world_;
  int body_ = -1;
};

std::string Mm(double metres) { return fmt::format("{:.1f} mm", metres * 1e3); }

// a grasp axis at a point: across the narrower transverse principal direction, centred between
// the surfaces
struct Across {
  int k = -1;                                                            // the principal axis it runs along
  Eigen::Vector3d x = Eigen::Vector3d::Zero();                           // unit
  double width = std::numeric_limits<double>::infinity(), centre = 0.0;  // [m]; width inf: no chord
};

// The body beyond the grasp axis, for a grasp axis along x: its collision geometry's support h(u)
// (CollisionSupport) along the directions u = cos(a) y + sin(a) z, y = z x x, a over 180..360 deg
// in kProfileStep steps: the half-plane of the turn beyond the axis.
struct Beyond {
  std::vector<Eigen::Vector3d> u;
  std::vector<double> h;  // [m]
};
Beyond BeyondProfile(const RobotModel& m, const Eigen::Vector3d& z, const Eigen::Vector3d& x) {
  const Eigen::Vector3d y = z.cross(x);
  Beyond b;
  for (double a = 180.0; a <= 360.0 + 1e-9; a += kProfileStep) {
    b.u.push_back(std::cos(a * kDegToRad) * y + std::sin(a * kDegToRad) * z);
    b.h.push_back(CollisionSupport(m, b.u.back()));
  }
  return b;
}

// How far the body reaches beyond the grasp axis through p, from that axis [m]: max over u of
// h(u) - p . u, the farthest point of a convex body from p in that half-plane (for several
// shapes, of their convex hull; where the body is wider above the axis than below, that width
// counts too: the measure errs on the side of clearance).
double Reach(const Beyond& b, const Eigen::Vector3d& p) {
  double r = 0.0;
  for (std::size_t i = 0; i < b.u.size(); ++i) r = std::max(r, b.h[i] - p.dot(b.u[i]));
  return r;
}

// The palm-clearance rule (ObjectDefaults::grasp_offset): as the object turns in the hand, the part
// beyond the grasp axis swings toward the gripper's base; if it reaches (Reach) farther from the
// axis than the base's face less kPalmMargin, the grasp moves away from the COM, step by step, to the first
// offset where it clears, the pads' patch (patch_length along z) still on the body and the width
// within the stroke. Moving away from the COM only lengthens the COM's lever above the axis, so it
// never drops below the default offset. `offset` and `a` become the moved grasp; `note` says why,
// or why it stayed.
void MoveGraspClearOfPalm(const Caster& caster, const RobotModel& m, const Eigen::Vector3d& com, const Eigen::Vector3d& z,
                          double patch_length, const ObjectDefaults& defaults,
                          const std::function<Across(const Eigen::Vector3d&)>& across, double& offset, Across& a,
                          std::string& note) {
  const double palm = defaults.palm_distance ? *defaults.palm_distance : BundledGripperPalmDistance();
  const double limit = palm - kPalmMargin;
  std::map<int, Beyond> profiles;
  auto reach = [&](const Across& c, double d) {
    auto it = profiles.find(c.k);
    if (it == profiles.end()) it = profiles.emplace(c.k, BeyondProfile(m, z, c.x)).first;
    return Reach(it->second, com - d * z);
  };
  const double reach0 = reach(a, offset);
  if (reach0 <= limit) return;
  const std::string why = fmt::format("its far end reached {} from the grasp axis, more than the gripper's palm ({} behind the pads) less {}",
                                      Mm(reach0), Mm(palm), Mm(kPalmMargin));
  for (int i = 1;; ++i) {
    const double d = offset + i * kGraspOffsetStep;
    const Across c = across(com - d * z);
    if (!std::isfinite(c.width)) break;  // past the far end
    double lo = 0.0, hi = 0.0;
    if (!caster.Chord(com - d * z + c.centre * c.x, z, lo, hi) || -lo < 0.5 * patch_length) break;  // pads over the end
    if (c.width > defaults.max_width) continue;
    const double r = reach(c, d);
    if (r <= limit) {
      note = fmt::format("moved to {:g} mm below the COM (default {:g} mm): {}; now {}", RoundTo(d * 1e3, 1e3),
                         offset * 1e3, why, Mm(r));
      offset = d;
      a = c;
      return;
    }
  }
  note = fmt::format("kept {:g} mm below the COM: {}, and no grasp farther from the COM clears it with the pads on the body, "
                     "so it may rest on the palm as it turns (--grasp-offset-mm or a sidecar grasp pose choose another)",
                     offset * 1e3, why);
}

void SetMaterialKey(ContactMaterial& m, const std::string& key, const ContactMaterial& from) {
  if (key == "lateral_friction") m.lateral_friction = from.lateral_friction;
  else if (key == "spinning_friction_m") m.spinning_friction = from.spinning_friction;
  else if (key == "rolling_friction_m") m.rolling_friction = from.rolling_friction;
  else if (key == "restitution") m.restitution = from.restitution;
  else if (key == "contact_stiffness_n_per_m") m.contact_stiffness = from.contact_stiffness;
  else if (key == "contact_damping_n_s_per_m") m.contact_damping = from.contact_damping;
  else if (key == "patch_length_mm") m.patch_length = from.patch_length;
  else if (key == "patch_width_mm") m.patch_width = from.patch_width;
  else if (key == "deformable") m.deformable = from.deformable;
}

std::string MaterialValue(const ContactMaterial& m, const std::string& key) {
  if (key == "lateral_friction") return fmt::format("{}", m.lateral_friction);
  if (key == "spinning_friction_m") return fmt::format("{:.6f}", m.spinning_friction);
  if (key == "rolling_friction_m") return fmt::format("{}", m.rolling_friction);
  if (key == "restitution") return fmt::format("{}", m.restitution);
  if (key == "contact_stiffness_n_per_m") return fmt::format("{}", m.contact_stiffness);
  if (key == "contact_damping_n_s_per_m") return fmt::format("{}", m.contact_damping);
  if (key == "patch_length_mm") return fmt::format("{}", RoundTo(m.patch_length * 1e3, 100.0));
  if (key == "patch_width_mm") return fmt::format("{}", RoundTo(m.patch_width * 1e3, 100.0));
  return m.deformable ? "true" : "false";
}

}  // namespace

const std::vector<MaterialPreset>& MaterialPresets() {
  // rigid surfaces: patch 20 mm along the object (the pad is 22 mm wide) and as wide as the pad's
  // Hertz line contact; soft ones: the pad sinks in, a 22 x 12 mm patch and a compliant skin
  static const std::vector<MaterialPreset> kPresets = {
      {"plastic", "rigid plastic (PVC, PP, HDPE) on silicone", 0.65, false, 0.0, 0.0, 0.020, 0.0},
      {"metal", "aluminium or steel, smooth, on silicone", 0.6, false, 0.0, 0.0, 0.020, 0.0},
      {"cardboard", "cardboard or paper tube on silicone", 0.7, false, 0.0, 0.0, 0.020, 0.0},
      {"foam", "foam, cloth or a squeezable tube on silicone", 0.8, true, 1e4, 40.0, 0.022, 0.012},
  };
  return kPresets;
}

const MaterialPreset* FindMaterialPreset(const std::string& name) {
  for (const MaterialPreset& p : MaterialPresets())
    if (p.name == name) return &p;
  return nullptr;
}

std::string MaterialPresetNames() {
  std::string out;
  for (const MaterialPreset& p : MaterialPresets()) out += (out.empty() ? "" : ", ") + p.name;
  return out;
}

double PresetPatchWidth(const MaterialPreset& preset, double surface_radius) {
  if (preset.patch_width > 0.0) return preset.patch_width;
  const double w = 2.0 * std::sqrt(4.0 * kHertzForce * surface_radius / (M_PI * preset.patch_length * kPadEffectiveModulus));
  return std::min(w, kPadWidth);
}

void SetProcessObjectDefaults(const ObjectDefaults& defaults) {
  const std::lock_guard<std::mutex> lock(DefaultsMutex());
  Defaults() = defaults;
}

ObjectDefaults ProcessObjectDefaults() {
  const std::lock_guard<std::mutex> lock(DefaultsMutex());
  return Defaults();
}

bool IsGraspableBody(const RobotModel& model) {
  if (!model.MovableJoints().empty()) return false;
  return std::any_of(model.links.begin(), model.links.end(), [](const LinkModel& l) { return !l.collisions.empty(); });
}

void CompleteObject(RobotModel& m, const ContactSidecar* sidecar, const ObjectDefaults& defaults) {
  const std::string& file = m.source_file;
  const std::string sidecar_file = ContactSidecarPath(file);
  const std::string body_name = m.links[m.root].name;
  const ErrorSite at_body{file, 0, "link", body_name};
  if (!m.MovableJoints().empty())
    ThrowConfigError({file, 0, "", ""}, fmt::format("not a single rigid body ({} moving joints)", m.MovableJoints().size()),
                     "an object to grasp is one body: links joined by fixed joints only");
  if (!IsGraspableBody(m))
    ThrowConfigError(at_body, "no <collision> geometry to grasp", "add a collision box, cylinder, sphere or mesh");

  const bool has_object = sidecar && sidecar->object;
  ObjectInfo o = has_object ? *sidecar->object : ObjectInfo{};
  const std::set<std::string> given = has_object ? sidecar->object_keys : std::set<std::string>{};
  auto infer = [&](const std::string& key) {
    if (!given.count(key)) o.inferred.push_back(key);
    return !given.count(key);
  };

  const std::string preset_name = given.count("material") ? o.material : defaults.material;
  const MaterialPreset* preset = FindMaterialPreset(preset_name);
  if (!preset)
    ThrowConfigError(given.count("material") ? ErrorSite{sidecar_file, 0, "key", "material"} : ErrorSite{file, 0, "", ""},
                     "unknown material preset '" + preset_name + "'", "use one of " + MaterialPresetNames());
  infer("material");
  o.material = preset->name;
  if (infer("id")) o.id = std::filesystem::path(file).stem().string();
  if (infer("mass_kg")) o.mass = m.TotalMass();

  // the grasp frame: a URDF link named by the sidecar (or the conventional `grasp` link when
  // there is no object block), else a pose in the body link, given or inferred
  const BodyGroup g = GroupRigidBodies(m)[0];
  const Caster caster(m);
  Eigen::Isometry3d X_BG = Eigen::Isometry3d::Identity();
  int grasp_link = -1;
  if (given.count("grasp_frame")) {
    grasp_link = m.FindLink(o.grasp_frame);
  } else if (!has_object && m.FindLink("grasp") >= 0 && m.ParentJointOf(m.FindLink("grasp")) >= 0) {
    grasp_link = m.FindLink("grasp");
    o.grasp_frame = "grasp";
  }
  if (grasp_link >= 0) {
    X_BG = m.LinkPoseInRoot(grasp_link);
  } else {
    // principal axes by moment, ties resolved toward the link's z, then x, then y
    const Eigen::Matrix3d axes = g.X_RC.linear();
    const Eigen::Vector3d& moments = g.principal_inertia;
    std::vector<int> order = {2, 0, 1};
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      return moments(a) < moments(b) - kTie * moments.cwiseAbs().maxCoeff();
    });
    const Eigen::Vector3d z = Canonical(axes.col(order[0]));
    const Eigen::Vector3d com = g.X_RC.translation();
    // the grasp axis at p across the narrower transverse direction, centred between the surfaces
    auto across = [&](const Eigen::Vector3d& at) {
      Across a;
      for (int k : {order[1], order[2]}) {
        const Eigen::Vector3d u = Canonical(axes.col(k));
        double lo = 0.0, hi = 0.0;
        if (caster.Chord(at, u, lo, hi) && lo <= 0.0 && hi >= 0.0 && hi - lo < a.width - 1e-9) a = {k, u, hi - lo, 0.5 * (lo + hi)};
      }
      return a;
    };
    double offset = defaults.grasp_offset.value_or(kDefaultGraspOffset);
    Eigen::Vector3d p = o.grasp_xyz ? Eigen::Vector3d((*o.grasp_xyz)[0], (*o.grasp_xyz)[1], (*o.grasp_xyz)[2])
                                    : Eigen::Vector3d(com - offset * z);
    Across a = across(p);
    if (!o.grasp_xyz && !defaults.grasp_offset && std::isfinite(a.width)) {
      MoveGraspClearOfPalm(caster, m, com, z, preset->patch_length, defaults, across, offset, a, o.grasp_note);
      p = com - offset * z;
    }
    const Eigen::Vector3d x = a.x;
    const double best = a.width, centre = a.centre;
    if (!std::isfinite(best)) {
      double lo = 0.0, hi = 0.0;
      const bool along = caster.Chord(com, z, lo, hi);
      ThrowConfigError(given.count("grasp_xyz_mm") ? ErrorSite{sidecar_file, 0, "key", "grasp_xyz_mm"} : at_body,
                       fmt::format("the grasp frame at ({:.1f}, {:.1f}, {:.1f}) mm in the body link lies outside the body{}",
                                   p.x() * 1e3, p.y() * 1e3, p.z() * 1e3,
                                   along ? fmt::format(" (it reaches {:.1f} mm below the COM along its long axis)", -lo * 1e3) : ""),
                       given.count("grasp_xyz_mm") ? "move grasp_xyz_mm inside the collision geometry"
                                                   : "use a smaller --grasp-offset-mm");
    }
    if (!o.grasp_xyz) p += centre * x;
    Eigen::Matrix3d R;
    R.col(0) = x;
    R.col(1) = z.cross(x);
    R.col(2) = z;
    if (infer("grasp_xyz_mm"))
      o.grasp_xyz = std::array<double, 3>{RoundTo(p.x() * 1e3, 1e3) * 1e-3, RoundTo(p.y() * 1e3, 1e3) * 1e-3,
                                          RoundTo(p.z() * 1e3, 1e3) * 1e-3};
    if (infer("grasp_rpy_deg")) {
      const std::array<double, 3> rpy = RpyOf(R);
      o.grasp_rpy = std::array<double, 3>{RoundTo(rpy[0] / kDegToRad, 1e6) * kDegToRad,
                                          RoundTo(rpy[1] / kDegToRad, 1e6) * kDegToRad,
                                          RoundTo(rpy[2] / kDegToRad, 1e6) * kDegToRad};
    }
    X_BG = PoseOf(*o.grasp_xyz, *o.grasp_rpy);
    o.grasp_frame = m.FindLink("grasp") < 0 ? "grasp" : "grasp_inferred";
    LinkModel link;
    link.name = o.grasp_frame;
    JointModel joint;
    joint.name = o.grasp_frame + "_joint";
    joint.type = JointType::kFixed;
    joint.parent = m.root;
    joint.child = static_cast<int>(m.links.size());
    joint.X_PJ = X_BG;
    m.links.push_back(link);
    m.joints.push_back(joint);
  }

  // the width across the grasp axis at the grasp, measured on the collision geometry
  const Eigen::Vector3d p = X_BG.translation(), x = X_BG.linear().col(0);
  double lo = 0.0, hi = 0.0;
  const ErrorSite at_grasp = grasp_link >= 0 ? ErrorSite{file, 0, "link", o.grasp_frame} : at_body;
  if (!caster.Chord(p, x, lo, hi) || lo > 1e-6 || hi < -1e-6)
    ThrowConfigError(at_grasp,
                     fmt::format("the grasp frame '{}' at ({:.1f}, {:.1f}, {:.1f}) mm lies outside the body's collision geometry",
                                 o.grasp_frame, p.x() * 1e3, p.y() * 1e3, p.z() * 1e3),
                     "its origin must sit inside the body, its x axis across it");
  o.width = hi - lo;
  if (o.width > defaults.max_width)
    ThrowConfigError(at_grasp,
                     fmt::format("{} wide across the grasp axis at the grasp frame, more than the gripper's {} stroke",
                                 Mm(o.width), Mm(defaults.max_width)),
                     "grasp it where it is narrower (--grasp-offset-mm or the grasp pose in the sidecar) or scale the model");
  if (infer("surface_radius_mm")) o.surface_radius = RoundTo(0.5 * o.width * 1e3, 1e3) * 1e-3;
  if (infer("com_distance_mm")) {
    const Eigen::Vector3d r = g.X_RC.translation() - p;
    o.com_distance = (r - r.dot(x) * x).norm();
  }

  // the body's material: each key its sidecar entry does not give from the preset
  // (after the grasp link was added: links may have moved)
  LinkModel& body = m.links[m.root];
  const auto keys_it = sidecar ? sidecar->link_keys.find(body_name) : std::map<std::string, std::set<std::string>>::const_iterator{};
  const std::set<std::string> material_given =
      sidecar && keys_it != sidecar->link_keys.end() ? keys_it->second : std::set<std::string>{};
  ContactMaterial from_preset;
  from_preset.lateral_friction = preset->lateral_friction;
  from_preset.deformable = preset->deformable;
  from_preset.contact_stiffness = preset->contact_stiffness;
  from_preset.contact_damping = preset->contact_damping;
  from_preset.patch_length = RoundTo(preset->patch_length * 1e3, 100.0) * 1e-3;
  from_preset.patch_width = RoundTo(PresetPatchWidth(*preset, o.surface_radius) * 1e3, 100.0) * 1e-3;
  if (material_given.empty()) body.material = ContactMaterial{};
  for (const std::string& key : SidecarMaterialKeys()) {
    if (material_given.count(key)) continue;
    SetMaterialKey(body.material, key, from_preset);
    o.material_inferred.push_back(key);
  }
  // torsional friction from the patch (as for a sidecar): tau_max = mu_pad mu_obj N r_mean
  ContactMaterial& mat = body.material;
  if (!(mat.patch_length > 0.0 && mat.patch_width > 0.0))
    ThrowConfigError({sidecar_file, 0, "link", body_name}, "no contact patch",
                     "give patch_length_mm and patch_width_mm > 0, or leave them out to have them inferred");
  if (mat.spinning_friction <= 0.0)
    mat.spinning_friction = mat.lateral_friction * RectangleMeanRadius(mat.patch_width, mat.patch_length);
  if (infer("deformable")) o.deformable = mat.deformable;
  infer("description");
  infer("paper_object");
  m.object = o;
}

std::shared_ptr<const RobotModel> LoadObjectUrdf(const std::string& file, const std::optional<ObjectDefaults>& defaults) {
  UrdfLoadOptions options;
  options.complete_object = defaults ? *defaults : ProcessObjectDefaults();
  return LoadUrdf(file, options);
}

std::vector<std::string> InferredValues(const RobotModel& m) {
  std::vector<std::string> out;
  if (!m.object) return out;
  const ObjectInfo& o = *m.object;
  auto has = [&](const std::string& key) { return std::find(o.inferred.begin(), o.inferred.end(), key) != o.inferred.end(); };
  if (!o.material_inferred.empty()) {
    std::string values;
    for (const std::string& key : o.material_inferred) {
      if (key == "spinning_friction_m" || key == "rolling_friction_m" || key == "restitution") continue;
      if (!o.deformable && (key == "contact_stiffness_n_per_m" || key == "contact_damping_n_s_per_m")) continue;
      values += (values.empty() ? "" : ", ") + key + " " + MaterialValue(m.links[m.root].material, key);
    }
    out.push_back("material " + o.material + (values.empty() ? "" : " (" + values + ")"));
  }
  if (has("grasp_xyz_mm") || has("grasp_rpy_deg")) {
    const int grasp = m.FindLink(o.grasp_frame);
    const Eigen::Isometry3d X = m.LinkPoseInRoot(grasp);
    const Eigen::Vector3d p = X.translation() * 1e3, x = X.linear().col(0), z = X.linear().col(2);
    out.push_back(fmt::format("grasp frame at ({:g}, {:g}, {:g}) mm in link '{}' (grasp axis x = ({:.3g}, {:.3g}, {:.3g}), "
                              "long axis z = ({:.3g}, {:.3g}, {:.3g}))",
                              RoundTo(p.x(), 1e3), RoundTo(p.y(), 1e3), RoundTo(p.z(), 1e3), m.links[m.root].name,
                              x.x() + 0.0, x.y() + 0.0, x.z() + 0.0, z.x() + 0.0, z.y() + 0.0, z.z() + 0.0) +
                   (o.grasp_note.empty() ? "" : ", " + o.grasp_note));
  }
  if (has("surface_radius_mm"))
    out.push_back(fmt::format("surface_radius_mm {:g} (width {} across the grasp axis)", RoundTo(o.surface_radius * 1e3, 1e3),
                              Mm(o.width)));
  if (has("com_distance_mm") && (has("grasp_xyz_mm") || has("surface_radius_mm")))
    out.push_back(fmt::format("com_distance_mm {:.1f}", o.com_distance * 1e3));
  return out;
}

}  // namespace slip
