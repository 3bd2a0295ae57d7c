#pragma once
// A controller's parameters as key=value text (from a scene file or --param), read with types and
// checked: a value that does not parse or is out of range, or a key nobody read, is a ConfigError.

#include <map>
#include <set>
#include <string>

namespace slip {

class ControllerParams {
 public:
  ControllerParams() = default;
  /// `source` names where the values came from, for error messages (a scene file, "--param").
  explicit ControllerParams(std::map<std::string, std::string> values, std::string source = "parameters");

  /// Adds or replaces one value (later sources override earlier ones).
  void Set(const std::string& key, const std::string& value);
  /// Offers a task value (the scene's target, opening, slope) that a controller may read or ignore:
  /// never replaces a value already set, and is exempt from RejectUnread.
  void Offer(const std::string& key, const std::string& value);
  /// Parses "key=value"; throws ConfigError on a missing '='.
  void SetFromAssignment(const std::string& assignment);

  bool Has(const std::string& key) const;
  double Number(const std::string& key, double fallback, double min, double max) const;
  int Integer(const std::string& key, int fallback, int min, int max) const;
  bool Flag(const std::string& key, bool fallback) const;
  std::string Text(const std::string& key, const std::string& fallback) const;

  /// Throws ConfigError naming the first key no getter asked for (a typo in a scene or --param).
  void RejectUnread(const std::string& controller) const;

  const std::map<std::string, std::string>& values() const { return values_; }
  const std::string& source() const { return source_; }

 private:
  const std::string* Find(const std::string& key) const;
  std::map<std::string, std::string> values_;
  std::string source_ = "parameters";
  std::set<std::string> offered_;
  mutable std::set<std::string> read_;
};

}  // namespace slip
