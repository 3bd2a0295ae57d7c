#include "tools/slipsim/label_stream.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "engine/core/config_error.h"

namespace slip::cli {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

bool ParseNumber(const std::string& text, double& out) {
  const char* begin = text.c_str();
  char* end = nullptr;
  out = std::strtod(begin, &end);
  while (end && (*end == ' ' || *end == '\t' || *end == '\r')) ++end;
  return end != begin && end && *end == '\0';
}

}  // namespace

CsvLabelStream::CsvLabelStream(const std::string& file) {
  std::ifstream in(file);
  if (!in) ThrowConfigError({file, 0, "", ""}, "cannot read the label stream", "a CSV of t_s,angle_deg rows");
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.empty() || line == "\r") continue;
    const auto comma = line.find(',');
    double t = 0.0, angle = 0.0;
    const bool parsed = comma != std::string::npos && ParseNumber(line.substr(0, comma), t) &&
                        ParseNumber(line.substr(comma + 1), angle);
    if (!parsed) {
      if (number == 1 && t_.empty()) continue;  // a header
      ThrowConfigError({file, number, "", ""}, "'" + line.substr(0, 60) + "' is not t_s,angle_deg",
                       "two numbers per row, seconds and degrees");
    }
    if (!std::isfinite(t) || !std::isfinite(angle))
      ThrowConfigError({file, number, "", ""}, "a time or angle that is not finite", "");
    if (!t_.empty() && !(t > t_.back()))
      ThrowConfigError({file, number, "", ""}, "the time does not increase", "rows in time order, no repeats");
    t_.push_back(t);
    angle_.push_back(angle * kDegToRad);
  }
  if (t_.empty()) ThrowConfigError({file, 0, "", ""}, "no t_s,angle_deg rows", "");
}

DpmLabel CsvLabelStream::Read(const Observation& obs) {
  DpmLabel out;
  const double t = obs.time;
  if (t <= t_.front()) {
    out.label = angle_.front();
    return out;
  }
  if (t >= t_.back()) {
    out.label = angle_.back();
    return out;
  }
  if (next_ >= t_.size() - 1 || t_[next_] > t) next_ = 0;
  while (t_[next_ + 1] < t) ++next_;
  const double f = (t - t_[next_]) / (t_[next_ + 1] - t_[next_]);
  out.label = angle_[next_] + f * (angle_[next_ + 1] - angle_[next_]);
  return out;
}

std::string LabelFileForDemo(const std::string& pattern, int index) {
  const auto at = pattern.find("%d");
  if (at == std::string::npos) return pattern;
  return pattern.substr(0, at) + std::to_string(index) + pattern.substr(at + 2);
}

}  // namespace slip::cli
