#include "engine/tactile/tactile_settings_loader.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <sstream>
#include <vector>

#include "engine/config/yaml_document.h"
#include "engine/config/yaml_reader.h"
#include "engine/core/config_error.h"

namespace slip {
namespace {

constexpr const char* kFormat = "slipsim-tactile-1";
constexpr const char* kSchemaHint = "see assets/sensors/robotiq_tactile_4x7.yaml";

class TactileFileReader : public YamlReader {
 public:
  explicit TactileFileReader(std::string file) : YamlReader(std::move(file), kSchemaHint) {}
};

TaxelLayout ReadLayout(const TactileFileReader& r, const YAML::Node& n) {
  r.CheckMap(n, "layout", {"rows", "cols", "pitch_mm", "centres_mm"});
  const int rows = r.Integer(r.Required(n, "layout", "rows"), "rows", 1, kTaxelsPerPad);
  const int cols = r.Integer(r.Required(n, "layout", "cols"), "cols", 1, kTaxelsPerPad);
  if (rows * cols != kTaxelsPerPad)
    r.Fail(n["rows"], "rows", "rows x cols = " + std::to_string(rows * cols) + " taxels",
           "the frame format has 28 per pad (7 rows x 4 cols)");
  const YAML::Node pitch = n["pitch_mm"];
  const YAML::Node centres = n["centres_mm"];
  if (pitch && centres) r.Fail(centres, "centres_mm", "given together with pitch_mm", "give one of the two");
  if (!centres) {
    const auto p = r.Numbers(r.Required(n, "layout", "pitch_mm"), "pitch_mm", 2, kPositive, "[5.5, 5.357]");
    return MakeGridLayout(rows, cols, p[0] * 1e-3, p[1] * 1e-3);
  }
  // explicit centres, one [x, y] pair per taxel
  if (!centres.IsSequence() || centres.size() != kTaxelsPerPad)
    r.Fail(centres, "centres_mm", "expected a list of 28 [x, y] pairs", "index = row * cols + col");
  TaxelLayout layout;
  layout.rows = rows;
  layout.cols = cols;
  for (int i = 0; i < kTaxelsPerPad; ++i) {
    const auto xy = r.Numbers(centres[i], "centres_mm", 2, Range{}, "[-8.25, -16.07]");
    layout.centre[i] = {xy[0] * 1e-3, xy[1] * 1e-3};
  }
  return layout;
}

ElastomerSettings ReadElastomer(const TactileFileReader& r, const YAML::Node& n) {
  r.CheckMap(n, "elastomer", {"model", "stiffness", "contact_reach_mm", "spread_kernel"});
  ElastomerSettings e;
  if (const YAML::Node m = n["model"]) {
    const std::string name = m.IsScalar() ? m.Scalar() : std::string();
    if (name == "hertz") {
      e.model = IndentationModel::kHertz;
    } else if (name == "linear") {
      e.model = IndentationModel::kLinear;
    } else {
      r.Fail(m, "model", "unknown model '" + name + "'", "use hertz or linear");
    }
  }
  e.stiffness = r.Number(n, "stiffness", e.stiffness, kPositive);
  e.contact_reach = r.Number(n, "contact_reach_mm", e.contact_reach * 1e3, kNonNegative) * 1e-3;
  if (const YAML::Node k = n["spread_kernel"]) {
    const auto w = r.Numbers(k, "spread_kernel", 9, kNonNegative, "[0.03, 0.1, 0.03, 0.1, 1, 0.1, 0.03, 0.1, 0.03]");
    if (!(w[4] > 0.0)) r.Fail(k, "spread_kernel", "centre weight is 0", "the taxel itself needs a weight > 0");
    for (int i = 0; i < 9; ++i) e.spread_kernel[i] = w[i];
  }
  return e;
}

StaticCountSettings ReadStatic(const TactileFileReader& r, const YAML::Node& n) {
  r.CheckMap(n, "static", {"baseline_counts", "baseline_spread_counts", "gain_counts_per_n", "noise_sigma_counts"});
  StaticCountSettings c;
  c.baseline = r.Number(n, "baseline_counts", c.baseline, Range{0.0, 65535.0});
  c.baseline_spread = r.Number(n, "baseline_spread_counts", c.baseline_spread, kNonNegative);
  c.gain = r.Number(n, "gain_counts_per_n", c.gain, kPositive);
  c.noise_sigma = r.Number(n, "noise_sigma_counts", c.noise_sigma, kNonNegative);
  return c;
}

DynamicSettings ReadDynamic(const TactileFileReader& r, const YAML::Node& n) {
  r.CheckMap(n, "dynamic", {"force_highpass_hz", "force_gain_counts_per_n", "slip_gain_counts_per_m_per_s",
                            "patch_radius_mm", "texture_band_hz", "noise_sigma_counts"});
  DynamicSettings d;
  d.force_highpass_hz = r.Number(n, "force_highpass_hz", d.force_highpass_hz, kPositive);
  d.force_gain = r.Number(n, "force_gain_counts_per_n", d.force_gain, kNonNegative);
  d.slip_gain = r.Number(n, "slip_gain_counts_per_m_per_s", d.slip_gain, kNonNegative);
  d.patch_radius = r.Number(n, "patch_radius_mm", d.patch_radius * 1e3, kNonNegative) * 1e-3;
  if (const YAML::Node band = n["texture_band_hz"]) {
    const auto b = r.Numbers(band, "texture_band_hz", 2, kPositive, "[50, 400]");
    if (!(b[0] < b[1])) r.Fail(band, "texture_band_hz", "low edge not below high edge", "give [low, high]");
    d.texture_low_hz = b[0];
    d.texture_high_hz = b[1];
  }
  d.noise_sigma = r.Number(n, "noise_sigma_counts", d.noise_sigma, kNonNegative);
  return d;
}

void ReadTiming(const TactileFileReader& r, const YAML::Node& n, TactileSettings& s) {
  r.CheckMap(n, "timing", {"frame_rate_hz", "static_refresh_hz", "input_rate_hz"});
  s.input_rate_hz = r.Number(n, "input_rate_hz", s.input_rate_hz, Range{1.0, 1e6});
  // output rates cannot exceed the rate the sensor is stepped at
  const Range output{0.0, s.input_rate_hz, true};
  s.frame_rate_hz = r.Number(n, "frame_rate_hz", s.frame_rate_hz, output);
  s.static_refresh_hz = r.Number(n, "static_refresh_hz", s.static_refresh_hz, output);
}

}  // namespace

TactileSettings LoadTactileSettings(const std::string& file) {
  const YAML::Node root = LoadYamlMap(file, "sensor file", kSchemaHint);
  const TactileFileReader r(file);
  r.CheckMap(root, "sensor", {"format", "name", "description", "layout", "elastomer", "static", "dynamic", "timing"});
  const YAML::Node format = r.Required(root, "sensor", "format");
  if (!format.IsScalar() || format.Scalar() != kFormat)
    r.Fail(format, "format", "unsupported format '" + (format.IsScalar() ? format.Scalar() : std::string()) + "'",
           std::string("expected ") + kFormat);
  for (const char* text : {"name", "description"})
    if (const YAML::Node n = root[text]; n && !n.IsScalar()) r.Fail(n, text, "expected text", "give a plain string");

  TactileSettings s;
  s.layout = ReadLayout(r, r.Required(root, "sensor", "layout"));
  if (const YAML::Node n = root["elastomer"]) s.elastomer = ReadElastomer(r, n);
  if (const YAML::Node n = root["static"]) s.counts = ReadStatic(r, n);
  if (const YAML::Node n = root["dynamic"]) s.dynamic = ReadDynamic(r, n);
  if (const YAML::Node n = root["timing"]) ReadTiming(r, n, s);
  CheckTactileSettings(s);  // every range is checked above; this only guards the two against drifting apart
  return s;
}

}  // namespace slip
