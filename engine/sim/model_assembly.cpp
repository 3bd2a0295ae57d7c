#include "engine/sim/model_assembly.h"

#include "engine/core/config_error.h"

namespace slip {

std::shared_ptr<const RobotModel> AttachModel(const RobotModel& parent, const std::string& parent_link,
                                              const RobotModel& child, const Eigen::Isometry3d& X_PC) {
  const int mount = parent.FindLink(parent_link);
  if (mount < 0)
    ThrowConfigError({parent.source_file, 0, "link", parent_link}, "mount link not found in '" + parent.name + "'",
                     "name a link of the arm, e.g. tool0");
  for (const LinkModel& l : child.links)
    if (parent.FindLink(l.name) >= 0)
      ThrowConfigError({child.source_file, 0, "link", l.name}, "name clashes with a link of '" + parent.name + "'",
                       "rename it in one of the URDFs");
  for (const JointModel& j : child.joints)
    if (parent.FindJoint(j.name) >= 0)
      ThrowConfigError({child.source_file, 0, "joint", j.name}, "name clashes with a joint of '" + parent.name + "'",
                       "rename it in one of the URDFs");

  auto out = std::make_shared<RobotModel>(parent);
  out->name = parent.name + "+" + child.name;
  const int link_offset = static_cast<int>(out->links.size());
  for (const LinkModel& l : child.links) out->links.push_back(l);

  JointModel weld;
  weld.name = parent_link + "_to_" + child.links[child.root].name;
  weld.type = JointType::kFixed;
  weld.parent = mount;
  weld.child = link_offset + child.root;
  weld.X_PJ = X_PC;
  out->joints.push_back(weld);
  for (JointModel j : child.joints) {
    j.parent += link_offset;
    j.child += link_offset;
    out->joints.push_back(j);
  }
  return out;
}

}  // namespace slip
