#include "engine/sim/urdf_loader.h"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <sstream>

#include "engine/core/config_error.h"
#include "engine/core/pivot_model.h"
#include "engine/sim/package_path.h"

namespace slip {
namespace {

// where each named element sits in the file, and the document order of joints
struct XmlIndex {
  std::map<std::string, int> link_line;
  std::map<std::string, int> joint_line;
};

// collects urdfdom's console_bridge messages instead of printing them
class CapturedConsole : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && last_error.empty()) last_error = text;
  }
  std::string last_error;
};

bool ParseDouble(const char* text, double& out) {
  if (text == nullptr) return false;
  std::istringstream ss(text);
  ss >> out;
  return !ss.fail() && (ss >> std::ws).eof();
}

// attributes that hold names or paths, never numbers
bool IsTextAttribute(const std::string& name) {
  static const std::vector<std::string> kText = {"name", "filename", "link", "joint", "type", "version", "xmlns"};
  return std::find(kText.begin(), kText.end(), name) != kText.end();
}

// a NaN or infinity in any numeric attribute, named with its element and the enclosing link or
// joint (urdfdom would read it and fail later with a misleading message, or not at all)
void CheckFiniteNumbers(const TiXmlElement* e, const std::string& owner_kind, const std::string& owner,
                        const std::string& file) {
  for (const TiXmlAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
    if (IsTextAttribute(a->Name())) continue;
    std::istringstream tokens(a->Value());
    for (std::string token; tokens >> token;) {
      char* end = nullptr;
      const double v = std::strtod(token.c_str(), &end);
      if (end == token.c_str() || *end != '\0' || std::isfinite(v)) continue;
      ThrowConfigError({file, e->Row(), owner_kind, owner},
                       std::string("attribute '") + a->Name() + "' of <" + e->ValueStr() + "> is '" + a->Value() +
                           "': not a finite number",
                       "every number in a URDF must be finite (SI units: m, rad, kg, kg m^2)");
    }
  }
  for (const TiXmlElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    const bool owns = c->ValueStr() == "link" || c->ValueStr() == "joint";
    const char* name = c->Attribute("name");
    CheckFiniteNumbers(c, owns ? c->ValueStr() : owner_kind, owns ? (name ? name : "") : owner, file);
  }
}

// checks what urdfdom would reject (or silently accept) with a line number and a hint
XmlIndex CheckXml(const std::string& xml, const std::string& file) {
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error())
    ThrowConfigError({file, doc.ErrorRow(), "", ""}, std::string("malformed XML: ") + doc.ErrorDesc(),
                     "check that every tag is closed and every attribute is quoted");
  const TiXmlElement* robot = doc.RootElement();
  if (robot == nullptr || robot->ValueStr() != "robot")
    ThrowConfigError({file, robot ? robot->Row() : 0, "", ""}, "no <robot> root element",
                     "a URDF starts with <robot name=\"...\">");

  CheckFiniteNumbers(robot, "", "", file);
  XmlIndex index;
  for (const TiXmlElement* e = robot->FirstChildElement("link"); e; e = e->NextSiblingElement("link")) {
    const char* name = e->Attribute("name");
    if (name == nullptr || *name == '\0')
      ThrowConfigError({file, e->Row(), "link", ""}, "link without a name", "add name=\"...\"");
    if (index.link_line.count(name))
      ThrowConfigError({file, e->Row(), "link", name}, "duplicate link name", "link names must be unique");
    index.link_line[name] = e->Row();
    const TiXmlElement* inertial = e->FirstChildElement("inertial");
    if (inertial == nullptr) continue;
    const TiXmlElement* mass = inertial->FirstChildElement("mass");
    double m = 0.0;
    if (mass == nullptr || !ParseDouble(mass->Attribute("value"), m))
      ThrowConfigError({file, inertial->Row(), "link", name}, "<inertial> without a numeric <mass value>",
                       "give the mass in kg, e.g. <mass value=\"0.5\"/>");
    if (!std::isfinite(m) || m <= 0.0)
      ThrowConfigError({file, mass->Row(), "link", name},
                       "non-positive mass " + std::string(mass->Attribute("value")),
                       "mass must be a finite number > 0 kg; drop <inertial> for a massless frame");
  }

  static const std::vector<std::string> kSupported = {"fixed", "revolute", "continuous", "prismatic"};
  for (const TiXmlElement* e = robot->FirstChildElement("joint"); e; e = e->NextSiblingElement("joint")) {
    const char* name = e->Attribute("name");
    if (name == nullptr || *name == '\0')
      ThrowConfigError({file, e->Row(), "joint", ""}, "joint without a name", "add name=\"...\"");
    if (index.joint_line.count(name))
      ThrowConfigError({file, e->Row(), "joint", name}, "duplicate joint name", "joint names must be unique");
    index.joint_line[name] = e->Row();
    const char* type_attr = e->Attribute("type");
    const std::string type = type_attr ? type_attr : "";
    if (type == "floating" || type == "planar")
      ThrowConfigError({file, e->Row(), "joint", name}, "unsupported joint type '" + type + "'",
                       "slipsim supports fixed, revolute, continuous and prismatic; load a free object as its own URDF");
    if (std::find(kSupported.begin(), kSupported.end(), type) == kSupported.end())
      ThrowConfigError({file, e->Row(), "joint", name}, "unknown joint type '" + type + "'",
                       "use fixed, revolute, continuous or prismatic");
    for (const char* role : {"parent", "child"}) {
      const TiXmlElement* r = e->FirstChildElement(role);
      const char* link = r ? r->Attribute("link") : nullptr;
      if (link == nullptr)
        ThrowConfigError({file, e->Row(), "joint", name}, std::string("missing <") + role + " link=...>",
                         "every joint names its parent and child link");
      if (!index.link_line.count(link))
        ThrowConfigError({file, r->Row(), "joint", name},
                         std::string(role) + " link '" + link + "' does not exist", "check the link name");
    }
    if (type == "revolute" || type == "prismatic") {
      const TiXmlElement* limit = e->FirstChildElement("limit");
      double lo = 0.0, hi = 0.0;
      if (limit == nullptr || !ParseDouble(limit->Attribute("lower"), lo) ||
          !ParseDouble(limit->Attribute("upper"), hi))
        ThrowConfigError({file, e->Row(), "joint", name}, type + " joint without <limit lower upper>",
                         "add <limit lower=\"...\" upper=\"...\" effort=\"...\" velocity=\"...\"/>");
      if (!(lo <= hi))
        ThrowConfigError({file, limit->Row(), "joint", name}, "lower limit above upper limit",
                         "swap lower and upper");
    }
  }
  for (const TiXmlElement* e = robot->FirstChildElement("joint"); e; e = e->NextSiblingElement("joint")) {
    const TiXmlElement* mimic = e->FirstChildElement("mimic");
    if (mimic == nullptr) continue;
    const char* leader = mimic->Attribute("joint");
    if (leader == nullptr || !index.joint_line.count(leader))
      ThrowConfigError({file, mimic->Row(), "joint", e->Attribute("name")},
                       std::string("mimic joint '") + (leader ? leader : "") + "' does not exist",
                       "mimic names another joint of this robot");
  }
  return index;
}

Eigen::Isometry3d ToIsometry(const urdf::Pose& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  X.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return X;
}

Geometry ConvertGeometry(const urdf::GeometrySharedPtr& g, const std::string& file, int line,
                         const std::string& link_name, const UrdfLoadOptions& options) {
  Geometry out;
  const ErrorSite site{file, line, "link", link_name};
  if (!g) ThrowConfigError(site, "shape without <geometry>", "add box, cylinder, sphere or mesh");
  switch (g->type) {
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(*g);
      out.type = GeometryType::kBox;
      out.box_size = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
      if (!(out.box_size.minCoeff() > 0.0))
        ThrowConfigError(site, "box with a non-positive size", "give size=\"x y z\" in metres");
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(*g);
      out.type = GeometryType::kCylinder;
      out.radius = c.radius;
      out.length = c.length;
      if (!(c.radius > 0.0 && c.length > 0.0))
        ThrowConfigError(site, "cylinder with a non-positive radius or length", "give metres > 0");
      break;
    }
    case urdf::Geometry::SPHERE: {
      const auto& s = static_cast<const urdf::Sphere&>(*g);
      out.type = GeometryType::kSphere;
      out.radius = s.radius;
      if (!(s.radius > 0.0)) ThrowConfigError(site, "sphere with a non-positive radius", "give metres > 0");
      break;
    }
    case urdf::Geometry::MESH: {
      const auto& m = static_cast<const urdf::Mesh&>(*g);
      out.type = GeometryType::kMesh;
      out.mesh_scale = Eigen::Vector3d(m.scale.x, m.scale.y, m.scale.z);
      const auto resolved = ResolveResourcePath(m.filename, file);
      if (!resolved)
        ThrowConfigError(site, "mesh path '" + m.filename + "' does not resolve",
                         m.filename.rfind("package://", 0) == 0
                             ? "package:// is searched upward from the URDF's folder and in $SLIPSIM_PACKAGE_PATH"
                             : "relative paths are relative to the URDF's folder");
      out.mesh_file = *resolved;
      if (options.load_meshes) {
        try {
          out.mesh = std::make_shared<const MeshData>(LoadMesh(out.mesh_file, out.mesh_scale));
        } catch (const ConfigError& e) {
          throw ConfigError(FormatConfigError(site, "", "") + e.what());
        }
      }
      break;
    }
  }
  return out;
}

Shape ConvertShape(const std::string& name, const urdf::Pose& origin, const urdf::GeometrySharedPtr& g,
                   const std::string& file, int line, const std::string& link_name,
                   const UrdfLoadOptions& options) {
  Shape s;
  s.name = name;
  s.X_LS = ToIsometry(origin);
  s.geometry = ConvertGeometry(g, file, line, link_name, options);
  return s;
}

void CheckInertia(const Inertial& in, const ErrorSite& site) {
  const Eigen::Matrix3d& I = in.I_I;
  if (!I.allFinite()) ThrowConfigError(site, "inertia is not finite", "give ixx..izz in kg m^2");
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I);
  const Eigen::Vector3d p = eig.eigenvalues();
  const double tol = 1e-9 * std::max(1e-12, p.cwiseAbs().maxCoeff());
  if (p.minCoeff() <= 0.0)
    ThrowConfigError(site, "inertia is not positive definite",
                     "a moving body needs positive principal moments (kg m^2)");
  if (p(0) + p(1) < p(2) - tol || p(0) + p(2) < p(1) - tol || p(1) + p(2) < p(0) - tol)
    ThrowConfigError(site, "inertia violates the triangle inequality",
                     "no real body has these principal moments; check ixx, iyy, izz");
}

std::shared_ptr<RobotModel> Convert(const urdf::ModelInterface& urdf_model, const XmlIndex& index,
                                    const std::string& file, const UrdfLoadOptions& options) {
  auto model = std::make_shared<RobotModel>();
  model->name = urdf_model.getName();
  model->source_file = file;
  auto line_of_link = [&](const std::string& n) {
    auto it = index.link_line.find(n);
    return it == index.link_line.end() ? 0 : it->second;
  };
  auto line_of_joint = [&](const std::string& n) {
    auto it = index.joint_line.find(n);
    return it == index.joint_line.end() ? 0 : it->second;
  };

  // depth-first from the root, children in file order: parents come before children
  std::function<void(const urdf::LinkConstSharedPtr&, int)> visit = [&](const urdf::LinkConstSharedPtr& link,
                                                                        int parent_joint_index) {
    (void)parent_joint_index;
    LinkModel out;
    out.name = link->name;
    const int line = line_of_link(link->name);
    if (link->inertial) {
      Inertial in;
      in.mass = link->inertial->mass;
      in.X_LI = ToIsometry(link->inertial->origin);
      const auto& u = *link->inertial;
      in.I_I << u.ixx, u.ixy, u.ixz, u.ixy, u.iyy, u.iyz, u.ixz, u.iyz, u.izz;
      out.inertial = in;
    }
    int k = 0;
    for (const auto& v : link->visual_array) {
      Shape s = ConvertShape(v->name.empty() ? link->name + "_visual_" + std::to_string(k) : v->name,
                             v->origin, v->geometry, file, line, link->name, options);
      if (v->material) s.rgba = Eigen::Vector4d(v->material->color.r, v->material->color.g,
                                                v->material->color.b, v->material->color.a);
      out.visuals.push_back(std::move(s));
      ++k;
    }
    k = 0;
    for (const auto& c : link->collision_array) {
      out.collisions.push_back(
          ConvertShape(c->name.empty() ? link->name + "_collision_" + std::to_string(k) : c->name,
                       c->origin, c->geometry, file, line, link->name, options));
      ++k;
    }
    const int link_index = static_cast<int>(model->links.size());
    model->links.push_back(std::move(out));

    std::vector<urdf::JointSharedPtr> children(link->child_joints.begin(), link->child_joints.end());
    std::sort(children.begin(), children.end(), [&](const auto& a, const auto& b) {
      return line_of_joint(a->name) < line_of_joint(b->name);
    });
    for (const auto& j : children) {
      JointModel joint;
      joint.name = j->name;
      joint.parent = link_index;
      joint.X_PJ = ToIsometry(j->parent_to_joint_origin_transform);
      Eigen::Vector3d axis(j->axis.x, j->axis.y, j->axis.z);
      switch (j->type) {
        case urdf::Joint::REVOLUTE: joint.type = JointType::kRevolute; break;
        case urdf::Joint::CONTINUOUS: joint.type = JointType::kContinuous; break;
        case urdf::Joint::PRISMATIC: joint.type = JointType::kPrismatic; break;
        default: joint.type = JointType::kFixed; break;
      }
      if (joint.movable()) {
        if (!(axis.norm() > 1e-9))
          ThrowConfigError({file, line_of_joint(j->name), "joint", j->name}, "zero-length axis",
                           "give <axis xyz=\"...\"/> with a non-zero vector");
        joint.axis = axis.normalized();
      }
      if (joint.type == JointType::kContinuous) {
        joint.lower = -std::numeric_limits<double>::infinity();
        joint.upper = std::numeric_limits<double>::infinity();
      }
      if (j->limits) {
        if (joint.type != JointType::kContinuous) {
          joint.lower = j->limits->lower;
          joint.upper = j->limits->upper;
        }
        joint.velocity_limit = j->limits->velocity;
        joint.effort_limit = j->limits->effort;
      }
      if (j->dynamics) {
        joint.damping = j->dynamics->damping;
        joint.friction = j->dynamics->friction;
      }
      if (j->mimic) joint.mimic = Mimic{j->mimic->joint_name, j->mimic->multiplier, j->mimic->offset};
      const int joint_index = static_cast<int>(model->joints.size());
      model->joints.push_back(joint);
      model->joints[joint_index].child = static_cast<int>(model->links.size());
      visit(urdf_model.getLink(j->child_link_name), joint_index);
    }
  };
  visit(urdf_model.getRoot(), -1);
  model->root = 0;
  return model;
}

// mass of a link plus everything fixed to it [kg]
double FixedGroupMass(const RobotModel& m, int link) {
  double mass = m.links[link].inertial ? m.links[link].inertial->mass : 0.0;
  for (const JointModel& j : m.joints)
    if (j.parent == link && !j.movable()) mass += FixedGroupMass(m, j.child);
  return mass;
}

void CheckPhysics(const RobotModel& m, const XmlIndex& index, const std::string& file) {
  for (const LinkModel& l : m.links) {
    if (!l.inertial) continue;
    CheckInertia(*l.inertial, {file, index.link_line.at(l.name), "link", l.name});
  }
  for (const JointModel& j : m.joints) {
    if (!j.movable()) continue;
    const LinkModel& child = m.links[j.child];
    if (FixedGroupMass(m, j.child) <= 0.0)
      ThrowConfigError({file, index.link_line.at(child.name), "link", child.name},
                       "moving link without <inertial>",
                       "links after a " + std::string(j.type == JointType::kPrismatic ? "prismatic" : "revolute") +
                           " joint need mass and inertia; only links fixed to a parent may be massless frames");
    if (j.mimic) {
      const int leader = m.FindJoint(j.mimic->joint);
      if (leader < 0 || !m.joints[leader].movable())
        ThrowConfigError({file, index.joint_line.at(j.name), "joint", j.name},
                         "mimics '" + j.mimic->joint + "', which is not a moving joint",
                         "mimic a revolute, continuous or prismatic joint");
    }
  }
  if (m.MovableJoints().empty() && m.TotalMass() <= 0.0)
    ThrowConfigError({file, index.link_line.at(m.links[m.root].name), "link", m.links[m.root].name},
                     "free body without mass", "a single-body object needs an <inertial> with mass > 0");
}

std::optional<ContactSidecar> ApplySidecar(RobotModel& m, const std::string& urdf_file) {
  const std::string sidecar_file = ContactSidecarPath(urdf_file);
  std::error_code ec;
  if (!std::filesystem::exists(sidecar_file, ec)) return std::nullopt;
  ContactSidecar sidecar = LoadContactSidecar(sidecar_file);
  for (const auto& [link_name, material] : sidecar.links) {
    const int l = m.FindLink(link_name);
    if (l < 0)
      ThrowConfigError({sidecar_file, 0, "link", link_name}, "not a link of " + urdf_file,
                       "sidecar link names must match the URDF");
    m.links[l].material = material;
  }
  if (sidecar.object) {
    if (sidecar.object_keys.count("grasp_frame") && m.FindLink(sidecar.object->grasp_frame) < 0)
      ThrowConfigError({sidecar_file, 0, "key", "grasp_frame"},
                       "grasp frame '" + sidecar.object->grasp_frame + "' is not a link of " + urdf_file,
                       "add a massless link fixed to the body, or give grasp_xyz_mm / grasp_rpy_deg instead");
    m.object = sidecar.object;
    // a graspable object's torsional friction comes from its contact patch (uniform pressure over
    // the rectangle): Bullet combines spinning friction as s_obj * mu_pad + s_pad * mu_obj, and
    // pads carry none, so s_obj = mu_obj * r_mean gives tau_max = mu_pad mu_obj N r_mean
    for (LinkModel& link : m.links) {
      ContactMaterial& mat = link.material;
      if (mat.from_sidecar && mat.spinning_friction <= 0.0 && mat.patch_length > 0.0 && mat.patch_width > 0.0)
        mat.spinning_friction = mat.lateral_friction * RectangleMeanRadius(mat.patch_width, mat.patch_length);
    }
  }
  return sidecar;
}

std::mutex& ConsoleMutex() {
  static std::mutex mutex;
  return mutex;
}

}  // namespace

std::shared_ptr<const RobotModel> LoadUrdfString(const std::string& xml, const std::string& file,
                                                 const UrdfLoadOptions& options) {
  const XmlIndex index = CheckXml(xml, file);
  urdf::ModelInterfaceSharedPtr parsed;
  std::string urdfdom_error;
  {
    std::lock_guard<std::mutex> lock(ConsoleMutex());
    CapturedConsole console;
    console_bridge::useOutputHandler(&console);
    parsed = urdf::parseURDF(xml);
    console_bridge::restorePreviousOutputHandler();
    urdfdom_error = console.last_error;
  }
  if (!parsed)
    ThrowConfigError({file, 0, "", ""}, "urdfdom rejected the file: " + urdfdom_error,
                     "fix the element it names");
  auto model = Convert(*parsed, index, file, options);
  CheckPhysics(*model, index, file);
  std::optional<ContactSidecar> sidecar;
  if (options.load_contact_sidecar) sidecar = ApplySidecar(*model, file);
  if (options.complete_object) CompleteObject(*model, sidecar ? &*sidecar : nullptr, *options.complete_object);
  return model;
}

std::shared_ptr<const RobotModel> LoadUrdf(const std::string& file, const UrdfLoadOptions& options) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    ThrowConfigError({file, 0, "", ""}, "file not found", "check the path");
  std::ifstream in(file, std::ios::binary);
  if (!in) ThrowConfigError({file, 0, "", ""}, "cannot read the file", "check its permissions");
  std::stringstream ss;
  ss << in.rdbuf();
  return LoadUrdfString(ss.str(), file, options);
}

}  // namespace slip
