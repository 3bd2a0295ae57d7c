#include "engine/core/config_error.h"

namespace slip {

std::string FormatConfigError(const ErrorSite& site, const std::string& problem,
                              const std::string& hint) {
  std::string out = site.file.empty() ? std::string("<input>") : site.file;
  if (site.line > 0) out += ":" + std::to_string(site.line);
  out += ": ";
  if (!site.element.empty()) {
    out += site.element;
    if (!site.name.empty()) out += " '" + site.name + "'";
    out += ": ";
  }
  out += problem;
  if (!hint.empty()) out += ": " + hint;
  return out;
}

void ThrowConfigError(const ErrorSite& site, const std::string& problem, const std::string& hint) {
  throw ConfigError(FormatConfigError(site, problem, hint));
}

}  // namespace slip
