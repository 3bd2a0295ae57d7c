#include "tools/asset_gen/number_format.h"

#include <cstdio>

namespace slip::asset_gen {

std::string Fixed(double value, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, value);
  std::string s(buf);
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

std::string Trimmed(double value, int decimals) {
  std::string s = Fixed(value, decimals);
  if (s.find('.') != std::string::npos) {
    s.erase(s.find_last_not_of('0') + 1);
    if (s.back() == '.') s.pop_back();
  }
  return s;
}

std::string Scientific(double value) {
  if (value == 0.0) return "0";
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.6e", value);
  return buf;
}

std::string Triple(const Eigen::Vector3d& v, int decimals) {
  return Trimmed(v.x(), decimals) + " " + Trimmed(v.y(), decimals) + " " + Trimmed(v.z(), decimals);
}

}  // namespace slip::asset_gen
