#pragma once
// Reading a YAML settings file (scene, contact sidecar, sensor file) with the project's one-line
// errors: `file[:line]: problem: hint`.

#include <yaml-cpp/yaml.h>

#include <string>

namespace slip {

/// Parses `file` and checks its root is a map. `what` names the kind of file in messages
/// ("scene file", "contact sidecar", ...), `schema_hint` says where its format is documented.
/// Throws ConfigError for a missing file, malformed YAML or a root that is not a map.
YAML::Node LoadYamlMap(const std::string& file, const std::string& what, const std::string& schema_hint);

}  // namespace slip
