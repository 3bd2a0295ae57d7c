#include "engine/config/yaml_document.h"

#include "engine/core/config_error.h"

namespace slip {

YAML::Node LoadYamlMap(const std::string& file, const std::string& what, const std::string& schema_hint) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::BadFile&) {
    ThrowConfigError({file, 0, "", ""}, what + " not found", "check the path");
  } catch (const YAML::Exception& e) {
    ThrowConfigError({file, e.mark.line + 1, "", ""}, "malformed YAML: " + e.msg, "check indentation and syntax");
  }
  if (!root.IsMap()) ThrowConfigError({file, 0, "", ""}, "a " + what + " is a YAML map", schema_hint);
  return root;
}

}  // namespace slip
