#include "engine/core/controller_params.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "engine/core/config_error.h"

namespace slip {
namespace {

std::string Describe(const std::string& source, const std::string& key) {
  return source + ": controller parameter '" + key + "'";
}

}  // namespace

ControllerParams::ControllerParams(std::map<std::string, std::string> values, std::string source)
    : values_(std::move(values)), source_(std::move(source)) {}

void ControllerParams::Set(const std::string& key, const std::string& value) {
  values_[key] = value;
  offered_.erase(key);
}

void ControllerParams::Offer(const std::string& key, const std::string& value) {
  if (values_.emplace(key, value).second) offered_.insert(key);
}

void ControllerParams::SetFromAssignment(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError(source_ + ": '" + assignment + "': expected key=value");
  Set(assignment.substr(0, eq), assignment.substr(eq + 1));
}

bool ControllerParams::Has(const std::string& key) const { return values_.count(key) > 0; }

const std::string* ControllerParams::Find(const std::string& key) const {
  read_.insert(key);
  const auto it = values_.find(key);
  return it == values_.end() ? nullptr : &it->second;
}

double ControllerParams::Number(const std::string& key, double fallback, double min, double max) const {
  const std::string* text = Find(key);
  if (!text) return fallback;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text->c_str(), &end);
  if (text->empty() || *end != '\0' || errno != 0 || !std::isfinite(v))
    throw ConfigError(Describe(source_, key) + ": '" + *text + "' is not a number");
  if (v < min || v > max)
    throw ConfigError(Describe(source_, key) + ": " + *text + " is outside [" + std::to_string(min) + ", " +
                      std::to_string(max) + "]");
  return v;
}

int ControllerParams::Integer(const std::string& key, int fallback, int min, int max) const {
  const std::string* text = Find(key);
  if (!text) return fallback;
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text->c_str(), &end, 10);
  if (text->empty() || *end != '\0' || errno != 0)
    throw ConfigError(Describe(source_, key) + ": '" + *text + "' is not an integer");
  if (v < min || v > max)
    throw ConfigError(Describe(source_, key) + ": " + *text + " is outside [" + std::to_string(min) + ", " +
                      std::to_string(max) + "]");
  return static_cast<int>(v);
}

bool ControllerParams::Flag(const std::string& key, bool fallback) const {
  const std::string* text = Find(key);
  if (!text) return fallback;
  if (*text == "true" || *text == "1" || *text == "on") return true;
  if (*text == "false" || *text == "0" || *text == "off") return false;
  throw ConfigError(Describe(source_, key) + ": '" + *text + "' is not true/false");
}

std::string ControllerParams::Text(const std::string& key, const std::string& fallback) const {
  const std::string* text = Find(key);
  return text ? *text : fallback;
}

void ControllerParams::RejectUnread(const std::string& controller) const {
  for (const auto& [key, value] : values_)
    if (!read_.count(key) && !offered_.count(key))
      throw ConfigError(source_ + ": unknown parameter '" + key + "' for controller '" + controller + "'");
}

}  // namespace slip
