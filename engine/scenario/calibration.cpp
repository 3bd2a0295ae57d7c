#include "engine/scenario/calibration.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "engine/config/yaml_document.h"
#include "engine/config/yaml_reader.h"
#include "slip_build_info.h"

namespace slip {
namespace {

constexpr const char* kFormat = "slipsim-calibration-1";
constexpr const char* kSchemaHint = "see 'Calibration file' in assets/README.md";
constexpr int kMaxLookahead = 19;        // the DPM predicts 20 steps, v[0..19]
constexpr int kMaxGridUnits = 15;        // the grid search tries 0..15 units
constexpr double kGridSeconds = 7.0;     // [s] and looks 7 s past the slope

// a time from the slope [s], or -1 for null (not reached within the grid search's 7 s)
double TimeOrNever(const YamlReader& r, const YAML::Node& map, const std::string& key) {
  const YAML::Node n = r.Required(map, "openings", key);
  if (n.IsNull()) return -1.0;
  return r.Number(n, key, Range{0.0, kGridSeconds});
}

CalibrationProvenance ReadProvenance(const YamlReader& r, const YAML::Node& section, const std::string& name) {
  const YAML::Node n = r.Required(section, name, "provenance");
  r.CheckMap(n, "provenance", {"source", "seed", "commit", "date"});
  CalibrationProvenance p;
  for (const char* key : {"source", "commit", "date"}) {
    const YAML::Node v = r.Required(n, "provenance", key);
    if (!v.IsScalar() || v.Scalar().empty()) r.Fail(v, key, "expected text", kSchemaHint);
  }
  p.source = n["source"].Scalar();
  p.commit = n["commit"].Scalar();
  p.date = n["date"].Scalar();
  p.seed = static_cast<std::uint64_t>(r.Integer(r.Required(n, "provenance", "seed"), "seed", 0,
                                                std::numeric_limits<int>::max()));
  return p;
}

}  // namespace

std::optional<std::string> CalibratedStepMismatch(double dt) {
  const Calibration& calibration = ActiveCalibration();
  if (std::abs(dt - calibration.openings_step) <= 1e-12) return std::nullopt;
  std::ostringstream message;
  message << "the calibrated openings (" << calibration.file << ") were grid-searched at a "
          << calibration.openings_step * 1e3 << " ms step and this scene steps at " << dt * 1e3
          << " ms, where the firmest grip that slips can differ by a unit";
  return message.str();
}

std::optional<int> Calibration::OpeningUnits(const std::string& object_id) const {
  const auto it = openings.find(object_id);
  if (it == openings.end()) return std::nullopt;
  return it->second.open_units;
}

Calibration LoadCalibration(const std::string& file) {
  const YAML::Node root = LoadYamlMap(file, "calibration file", kSchemaHint);
  const YamlReader r(file, kSchemaHint);
  r.CheckMap(root, "calibration", {"format", "openings", "lookahead"});
  const YAML::Node format = r.Required(root, "calibration", "format");
  if (!format.IsScalar() || format.Scalar() != kFormat)
    r.Fail(format, "format", "expected " + std::string(kFormat), kSchemaHint);
  Calibration c;
  c.file = file;
  // openings: per object the grid search's result
  const YAML::Node openings = r.Required(root, "calibration", "openings");
  r.CheckMap(openings, "openings", {"physics_step_ms", "provenance", "objects"});
  // absent in files written before the key: their grid searches ran at the default 1 ms step
  c.openings_step = 1e-3 * r.Number(openings, "physics_step_ms", 1.0, Range{0.0, 10.0, true});
  c.openings_provenance = ReadProvenance(r, openings, "openings");
  const YAML::Node objects = r.Required(openings, "openings", "objects");
  if (!objects.IsMap() || objects.size() == 0) r.Fail(objects, "objects", "expected a map of object ids", kSchemaHint);
  for (const auto& kv : objects) {
    const std::string id = kv.first.Scalar();
    r.CheckMap(kv.second, id, {"open_units", "time_to_90_s", "time_to_180_s"});
    CalibratedOpening o;
    o.open_units = r.Integer(r.Required(kv.second, id, "open_units"), "open_units", 0, kMaxGridUnits);
    o.time_to_90 = TimeOrNever(r, kv.second, "time_to_90_s");
    o.time_to_180 = TimeOrNever(r, kv.second, "time_to_180_s");
    c.openings[id] = o;
  }
  // lookahead: the dpm_stopper's l and the sweep it came from
  const YAML::Node lookahead = r.Required(root, "calibration", "lookahead");
  r.CheckMap(lookahead, "lookahead", {"dpm_stopper", "chosen_on", "trials", "provenance"});
  c.lookahead = r.Integer(r.Required(lookahead, "lookahead", "dpm_stopper"), "dpm_stopper", 0, kMaxLookahead);
  const YAML::Node on = r.Required(lookahead, "lookahead", "chosen_on");
  if (!on.IsSequence() || on.size() == 0) r.Fail(on, "chosen_on", "expected a list of object ids", "e.g. [train_a, train_b]");
  for (const auto& id : on) {
    if (!id.IsScalar()) r.Fail(id, "chosen_on", "expected an object id", "e.g. [train_a, train_b]");
    c.lookahead_objects.push_back(id.Scalar());
  }
  if (const YAML::Node trials = lookahead["trials"]) c.lookahead_trials = r.Integer(trials, "trials", 1, 1000000);
  c.lookahead_provenance = ReadProvenance(r, lookahead, "lookahead");
  return c;
}

std::string CalibrationFile() {
  const char* env = std::getenv("SLIPSIM_CALIBRATION");
  if (env && *env) return env;
  return std::string(SLIP_SOURCE_DIR) + "/assets/calibration/calibration.yaml";
}

const Calibration& ActiveCalibration() {
  static const Calibration kCalibration = LoadCalibration(CalibrationFile());
  return kCalibration;
}

}  // namespace slip
