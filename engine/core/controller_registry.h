#pragma once
// Controllers by name: a scene file or --controller NAME picks one, --param key=value configures it.

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/controller.h"
#include "engine/core/controller_params.h"

namespace slip {

class ControllerRegistry {
 public:
  /// Builds a controller from its parameters; reads every key it understands (see ControllerParams).
  using Factory = std::function<std::unique_ptr<Controller>(const ControllerParams&)>;

  /// Throws std::logic_error when the name is taken (a programming error, not user input).
  void Register(const std::string& name, const std::string& description, Factory factory);

  /// Throws ConfigError for an unknown name (listing the known ones) or a parameter the controller
  /// did not read.
  std::unique_ptr<Controller> Create(const std::string& name, const ControllerParams& params) const;

  bool Has(const std::string& name) const;
  std::vector<std::string> Names() const;             // sorted
  const std::string& Description(const std::string& name) const;

 private:
  struct Entry {
    std::string description;
    Factory factory;
  };
  std::map<std::string, Entry> entries_;
};

}  // namespace slip
