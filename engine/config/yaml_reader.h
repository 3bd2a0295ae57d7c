#pragma once
// Reading keys of a YAML settings file with the project's one-line errors
// (`file:line: key 'name': problem: hint`): unknown keys, types and ranges.

#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <limits>
#include <string>
#include <vector>

namespace slip {

/// The allowed interval of a number; open_lo means "> lo" instead of ">= lo".
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool open_lo = false;

  bool Contains(double v) const { return (open_lo ? v > lo : v >= lo) && v <= hi; }
  std::string Text() const;  // "must be >= 0", "must lie in [0.01, 10]"
};

constexpr Range kPositive{0.0, std::numeric_limits<double>::infinity(), true};
constexpr Range kNonNegative{0.0, std::numeric_limits<double>::infinity(), false};

/// Reads typed values out of one file's YAML nodes; every failure throws ConfigError naming the
/// file, line and key. `schema_hint` says where the file's format is documented.
class YamlReader {
 public:
  YamlReader(std::string file, std::string schema_hint);

  [[noreturn]] void Fail(const YAML::Node& at, const std::string& key, const std::string& problem,
                         const std::string& hint) const;
  /// A section: must be a map whose keys are all in `keys`, none given twice.
  void CheckMap(const YAML::Node& map, const std::string& section, std::initializer_list<const char*> keys) const;
  /// The node of a key that must be present; a missing key points at its section.
  YAML::Node Required(const YAML::Node& map, const std::string& section, const std::string& key) const;
  double Number(const YAML::Node& n, const std::string& key, Range range) const;
  /// An optional number: the fallback when the key is absent.
  double Number(const YAML::Node& map, const std::string& key, double fallback, Range range) const;
  int Integer(const YAML::Node& n, const std::string& key, int lo, int hi) const;
  std::vector<double> Numbers(const YAML::Node& n, const std::string& key, size_t count, Range range,
                              const std::string& example) const;
  /// An optional boolean / text: the fallback when the key is absent.
  bool Bool(const YAML::Node& map, const std::string& key, bool fallback) const;
  std::string Text(const YAML::Node& map, const std::string& key, const std::string& fallback) const;

  const std::string& file() const { return file_; }
  const std::string& schema_hint() const { return schema_hint_; }

 private:
  std::string file_;
  std::string schema_hint_;
};

}  // namespace slip
