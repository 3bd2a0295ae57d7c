#include "engine/config/yaml_reader.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "engine/core/config_error.h"

namespace slip {
namespace {

std::string Num(double v) {
  std::ostringstream out;
  out.precision(12);
  out << v;
  return out.str();
}

}  // namespace

std::string Range::Text() const {
  if (hi == std::numeric_limits<double>::infinity()) return std::string(open_lo ? "must be > " : "must be >= ") + Num(lo);
  return std::string("must lie in ") + (open_lo ? "(" : "[") + Num(lo) + ", " + Num(hi) + "]";
}

YamlReader::YamlReader(std::string file, std::string schema_hint)
    : file_(std::move(file)), schema_hint_(std::move(schema_hint)) {}

void YamlReader::Fail(const YAML::Node& at, const std::string& key, const std::string& problem,
                      const std::string& hint) const {
  ThrowConfigError({file_, at.IsDefined() ? at.Mark().line + 1 : 0, "key", key}, problem, hint);
}

void YamlReader::CheckMap(const YAML::Node& map, const std::string& section,
                          std::initializer_list<const char*> keys) const {
  if (!map.IsMap()) Fail(map, section, "expected a map", schema_hint_);
  std::vector<std::string> seen;  // yaml-cpp keeps a repeated key and reads the first: refuse it instead
  for (const auto& kv : map) {
    const std::string key = kv.first.Scalar();
    if (std::find(seen.begin(), seen.end(), key) != seen.end())
      Fail(kv.first, key, "given twice in '" + section + "'", "keep one");
    seen.push_back(key);
    bool known = false;
    for (const char* k : keys) known = known || key == k;
    if (known) continue;
    std::vector<std::string> sorted(keys.begin(), keys.end());
    std::sort(sorted.begin(), sorted.end());
    std::string list;
    for (const auto& k : sorted) list += (list.empty() ? "" : ", ") + k;
    Fail(kv.first, key, "unknown key in '" + section + "'", "expected one of " + list);
  }
}

YAML::Node YamlReader::Required(const YAML::Node& map, const std::string& section, const std::string& key) const {
  const YAML::Node n = map[key];
  if (!n) Fail(map, key, "missing in '" + section + "'", schema_hint_);
  return n;
}

double YamlReader::Number(const YAML::Node& n, const std::string& key, Range range) const {
  double v = 0.0;
  if (!n.IsScalar()) Fail(n, key, "not a number", "give a plain decimal number");
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    Fail(n, key, "not a number", "give a plain decimal number");
  }
  if (!std::isfinite(v) || !range.Contains(v)) Fail(n, key, "value " + n.Scalar() + " out of range", range.Text());
  return v;
}

double YamlReader::Number(const YAML::Node& map, const std::string& key, double fallback, Range range) const {
  const YAML::Node n = map[key];
  return n ? Number(n, key, range) : fallback;
}

int YamlReader::Integer(const YAML::Node& n, const std::string& key, int lo, int hi) const {
  int v = 0;
  if (!n.IsScalar()) Fail(n, key, "not an integer", "give a whole number");
  try {
    v = n.as<int>();
  } catch (const YAML::Exception&) {
    Fail(n, key, "not an integer", "give a whole number");
  }
  if (v < lo || v > hi) Fail(n, key, "value " + n.Scalar() + " out of range", Range{1.0 * lo, 1.0 * hi}.Text());
  return v;
}

std::vector<double> YamlReader::Numbers(const YAML::Node& n, const std::string& key, size_t count, Range range,
                                        const std::string& example) const {
  if (!n.IsSequence() || n.size() != count)
    Fail(n, key, "expected a list of " + std::to_string(count) + " numbers", "e.g. " + example);
  std::vector<double> out;
  for (const auto& item : n) out.push_back(Number(item, key, range));
  return out;
}

bool YamlReader::Bool(const YAML::Node& map, const std::string& key, bool fallback) const {
  const YAML::Node n = map[key];
  if (!n) return fallback;
  try {
    return n.as<bool>();
  } catch (const YAML::Exception&) {
    Fail(n, key, "not a boolean", "use true or false");
  }
}

std::string YamlReader::Text(const YAML::Node& map, const std::string& key, const std::string& fallback) const {
  const YAML::Node n = map[key];
  if (!n) return fallback;
  if (!n.IsScalar()) Fail(n, key, "expected text", "give a plain string");
  return n.Scalar();
}

}  // namespace slip
