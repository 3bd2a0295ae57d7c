#include "engine/core/controller_registry.h"

#include <stdexcept>

#include "engine/core/config_error.h"

namespace slip {

void ControllerRegistry::Register(const std::string& name, const std::string& description, Factory factory) {
  if (!entries_.emplace(name, Entry{description, std::move(factory)}).second)
    throw std::logic_error("controller '" + name + "' registered twice");
}

std::unique_ptr<Controller> ControllerRegistry::Create(const std::string& name,
                                                       const ControllerParams& params) const {
  const auto it = entries_.find(name);
  if (it == entries_.end()) {
    std::string known;
    for (const auto& [n, e] : entries_) known += (known.empty() ? "" : ", ") + n;
    throw ConfigError(params.source() + ": unknown controller '" + name + "' (known: " + known + ")");
  }
  std::unique_ptr<Controller> controller = it->second.factory(params);
  params.RejectUnread(name);
  return controller;
}

bool ControllerRegistry::Has(const std::string& name) const { return entries_.count(name) > 0; }

std::vector<std::string> ControllerRegistry::Names() const {
  std::vector<std::string> names;
  for (const auto& [n, e] : entries_) names.push_back(n);
  return names;
}

const std::string& ControllerRegistry::Description(const std::string& name) const {
  return entries_.at(name).description;
}

}  // namespace slip
