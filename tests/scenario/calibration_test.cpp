// The calibration file: the shipped one covers every bundled object and is what scenes and the
// table read; bad files give one line naming the file; the reproduce writer's output loads.

#include "engine/scenario/calibration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/core/config_error.h"
#include "engine/scenario/experiment_scene.h"
#include "tests/support/temp_dir.h"
#include "slip_build_info.h"

namespace slip {
namespace {

using testing::TempDir;

const std::string kShipped = std::string(SLIP_SOURCE_DIR) + "/assets/calibration/calibration.yaml";

const std::string kValid =
    "format: slipsim-calibration-1\n"
    "openings:\n"
    "  provenance: {source: slipsim gridsearch --object ID, seed: 1, commit: abc1234, date: 2026-12-17}\n"
    "  objects:\n"
    "    train_a: {open_units: 5, time_to_90_s: 5.62, time_to_180_s: 5.81}\n"
    "    object_3: {open_units: 8, time_to_90_s: 6.36, time_to_180_s: null}\n"
    "lookahead:\n"
    "  dpm_stopper: 2\n"
    "  chosen_on: [train_a, train_b]\n"
    "  trials: 3\n"
    "  provenance: {source: slipsim evaluate --lookahead-sweep, seed: 1, commit: abc1234, date: 2026-12-17}\n";

// the one-line message of loading `text`, the file's path replaced by FILE
std::string Error(const std::string& text) {
  TempDir dir;
  const std::string file = dir.Write("c.yaml", text);
  try {
    LoadCalibration(file);
  } catch (const ConfigError& e) {
    std::string what = e.what();
    EXPECT_EQ(what.find('\n'), std::string::npos) << "one line";
    if (what.rfind(file, 0) == 0) what = "FILE" + what.substr(file.size());
    return what;
  }
  return "no error";
}

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  const size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(CalibrationTest, ReadsOpeningsTimesLookaheadAndProvenance) {
  TempDir dir;
  const Calibration c = LoadCalibration(dir.Write("c.yaml", kValid));
  ASSERT_EQ(c.openings.size(), 2u);
  EXPECT_EQ(c.OpeningUnits("train_a"), 5);
  EXPECT_EQ(c.OpeningUnits("object_3"), 8);
  EXPECT_FALSE(c.OpeningUnits("mine"));
  EXPECT_DOUBLE_EQ(c.openings.at("train_a").time_to_180, 5.81);
  EXPECT_DOUBLE_EQ(c.openings.at("object_3").time_to_180, -1.0);  // null: not within 7 s
  EXPECT_EQ(c.lookahead, 2);
  EXPECT_EQ(c.lookahead_objects, (std::vector<std::string>{"train_a", "train_b"}));
  EXPECT_EQ(c.lookahead_trials, 3);
  EXPECT_EQ(c.openings_provenance.commit, "abc1234");
  EXPECT_EQ(c.lookahead_provenance.source, "slipsim evaluate --lookahead-sweep");
  EXPECT_EQ(c.lookahead_provenance.seed, 1u);
  EXPECT_DOUBLE_EQ(c.openings_step, 1e-3);  // absent: the default 1 ms step
  const Calibration half = LoadCalibration(dir.Write("h.yaml", Replace(kValid, "openings:\n", "openings:\n  physics_step_ms: 0.5\n")));
  EXPECT_DOUBLE_EQ(half.openings_step, 0.5e-3);
}

TEST(CalibrationTest, ShippedFileCoversEveryBundledObjectAndIsTheActiveOne) {
  const Calibration c = LoadCalibration(kShipped);
  int objects = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(SLIP_SOURCE_DIR) + "/assets/objects")) {
    const std::string id = entry.path().filename().string();
    ++objects;
    ASSERT_TRUE(c.OpeningUnits(id)) << id << " has no calibrated opening";
    EXPECT_GT(c.openings.at(id).time_to_90, 0.0) << id << " slips past 90 deg within 7 s at its opening";
    EXPECT_EQ(BundledOpeningUnits(id), c.OpeningUnits(id)) << id;
  }
  EXPECT_EQ(static_cast<int>(c.openings.size()), objects);
  for (const std::string& id : c.lookahead_objects) EXPECT_EQ(id.rfind("train_", 0), 0u) << "chosen on " << id;
  if (!std::getenv("SLIPSIM_CALIBRATION")) {
    EXPECT_EQ(CalibrationFile(), kShipped);
  }
  EXPECT_EQ(ActiveCalibration().lookahead, LoadCalibration(CalibrationFile()).lookahead);
}

TEST(CalibrationTest, BadFilesGiveOneLineNamingTheFile) {
  EXPECT_EQ(Error("format: slipsim-calibration-1\nopenings: [\n"),
            "FILE:3: malformed YAML: end of sequence flow not found: check indentation and syntax");
  EXPECT_EQ(Error(Replace(kValid, "slipsim-calibration-1", "slipsim-calibration-9")),
            "FILE:1: key 'format': expected slipsim-calibration-1: see 'Calibration file' in assets/README.md");
  EXPECT_EQ(Error(Replace(kValid, "open_units: 5", "open_units: 16")),
            "FILE:5: key 'open_units': value 16 out of range: must lie in [0, 15]");
  EXPECT_EQ(Error(Replace(kValid, "dpm_stopper: 2", "dpm_stopper: 20")),
            "FILE:8: key 'dpm_stopper': value 20 out of range: must lie in [0, 19]");
  EXPECT_EQ(Error(Replace(kValid, "time_to_90_s: 6.36", "time_to_90_s: 7.5")),
            "FILE:6: key 'time_to_90_s': value 7.5 out of range: must lie in [0, 7]");
  EXPECT_EQ(Error(Replace(kValid, "  trials: 3\n", "  trails: 3\n")),
            "FILE:10: key 'trails': unknown key in 'lookahead': expected one of chosen_on, dpm_stopper, provenance, trials");
  EXPECT_EQ(Error(Replace(kValid, "commit: abc1234, date", "date")).substr(0, 28), "FILE:3: key 'commit': missin");
  EXPECT_EQ(Error(Replace(kValid, "openings:\n", "openings:\n  physics_step_ms: 0\n")),
            "FILE:3: key 'physics_step_ms': value 0 out of range: must lie in (0, 10]");
  EXPECT_EQ(Error(Replace(kValid, "openings:\n", "openings:\n  physics_step_ms: 1\n  physics_step_ms: 0.5\n")),
            "FILE:4: key 'physics_step_ms': given twice in 'openings': keep one");
  std::string missing = TempDir().Path("none.yaml");
  try {
    LoadCalibration(missing);
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), missing + ": calibration file not found: check the path");
  }
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// the README shows the shipped file; the file is where the values live, the README's copy must match
TEST(CalibrationTest, ReadmeShowsTheShippedFile) {
  const std::string readme = ReadFile(std::string(SLIP_SOURCE_DIR) + "/README.md");
  const size_t marker = readme.find("<!-- calibration-file -->");
  ASSERT_NE(marker, std::string::npos) << "README.md has no <!-- calibration-file --> block";
  const size_t begin = readme.find("```yaml\n", marker);
  ASSERT_NE(begin, std::string::npos);
  const size_t end = readme.find("```", begin + 8);
  ASSERT_NE(end, std::string::npos);
  EXPECT_EQ(readme.substr(begin + 8, end - begin - 8), ReadFile(kShipped))
      << "copy assets/calibration/calibration.yaml into README.md's calibration-file block";
}

// scenes state no opening or lookahead of a bundled object: they inherit the calibration's, and
// may still override it
TEST(CalibrationTest, ScenesInheritTheCalibrationAndMayOverride) {
  const Calibration& c = ActiveCalibration();
  const SceneConfig slip = LoadScene(std::string(SLIP_SOURCE_DIR) + "/scenes/slip/slip_train_a.yaml");
  EXPECT_EQ(slip.slip->opening_units, c.OpeningUnits("train_a"));
  EXPECT_EQ(LoadScene(std::string(SLIP_SOURCE_DIR) + "/scenes/slip/slip_train_a.yaml", {"slip.open_units=3"})
                .slip->opening_units,
            3);
  const std::string stop = std::string(SLIP_SOURCE_DIR) + "/scenes/stop/stop_object_8.yaml";
  const ExperimentConfig e = ExperimentConfigFromScene(LoadScene(stop));
  EXPECT_EQ(e.params.values().at("open_units"), std::to_string(*c.OpeningUnits("object_8")));
  EXPECT_EQ(e.params.values().at("lookahead"), std::to_string(c.lookahead));
  const ExperimentConfig o = ExperimentConfigFromScene(
      LoadScene(stop, {"experiment.grasp.open_units=4", "controller.params.lookahead=11"}));
  EXPECT_EQ(o.params.values().at("open_units"), "4");
  EXPECT_EQ(o.params.values().at("lookahead"), "11");
  // the centrifugal whip closes on v[l] as the dpm_stopper does: it takes the calibrated lookahead too
  const ExperimentConfig w = ExperimentConfigFromScene(
      LoadScene(std::string(SLIP_SOURCE_DIR) + "/scenes/dynamic/dynamic_centrifugal.yaml"));
  EXPECT_EQ(w.params.values().at("lookahead"), std::to_string(c.lookahead));
  // the other controllers keep their own values
  const ExperimentConfig t = ExperimentConfigFromScene(LoadScene(
      std::string(SLIP_SOURCE_DIR) + "/scenes/dynamic/dynamic_keep_orientation.yaml"));
  EXPECT_EQ(t.params.values().at("lookahead"), "5");
  EXPECT_EQ(t.params.values().at("open_units"), std::to_string(*c.OpeningUnits("train_b")));
  const ExperimentConfig r =
      ExperimentConfigFromScene(LoadScene(std::string(SLIP_SOURCE_DIR) + "/scenes/stop/stop_retarget.yaml"));
  EXPECT_EQ(r.params.values().count("lookahead"), 0u);
}

// tools/write_calibration.py (what tools/run reproduce runs) writes a file this loader reads, with
// the lookahead of the smallest mean |offset| over the swept objects
TEST(CalibrationTest, ReproduceWriterOutputLoads) {
  if (std::system("/usr/bin/python3 -c 'import sys' > /dev/null 2>&1") != 0) GTEST_SKIP() << "no /usr/bin/python3";
  TempDir dir;
  dir.Write("grid/train_a.json",
            R"({"object": "a.urdf", "opening_units": 5, "time_to_90_s": 5.62, "time_to_180_s": 5.81, "dt_ms": 0.5})");
  dir.Write("grid/object_3.json",
            R"({"object": "b.urdf", "opening_units": 8, "time_to_90_s": 6.355, "time_to_180_s": null, "dt_ms": 0.5})");
  std::string controllers_a, controllers_b;
  for (int l = 0; l < 20; ++l) {
    // train_a is best at l = 4, train_b at l = 6; their mean |offset| together is smallest at l = 5
    const double a = 1.0 + (l - 4) * (l - 4), b = 1.0 + (l - 6) * (l - 6);
    const std::string head = std::string(l ? ", " : "") + R"({"controller": "dpm_stopper l=)" + std::to_string(l) +
                             R"(", "no_slip_trials_excluded": 0, "mean_abs_offset_deg": )";
    controllers_a += head + std::to_string(a) + "}";
    controllers_b += head + std::to_string(b) + "}";
  }
  const std::string sweep = dir.Write(
      "sweep.json", R"({"trials": 3, "seed": 7, "target_deg": 90, "objects": [{"object": "train_a", "controllers": [)" +
                        controllers_a + R"(]}, {"object": "train_b", "controllers": [)" + controllers_b + "]}]}");
  const std::string out = dir.Path("calibration.yaml");
  const std::string cmd = "/usr/bin/python3 " + std::string(SLIP_SOURCE_DIR) + "/tools/write_calibration.py --gridsearch " +
                          dir.Path("grid") + " --sweep " + sweep + " --seed 7 --root " + dir.Path("") + " --out " + out +
                          " > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const Calibration c = LoadCalibration(out);
  EXPECT_EQ(c.OpeningUnits("train_a"), 5);
  EXPECT_EQ(c.OpeningUnits("object_3"), 8);
  EXPECT_DOUBLE_EQ(c.openings.at("object_3").time_to_90, 6.355);
  EXPECT_DOUBLE_EQ(c.openings.at("object_3").time_to_180, -1.0);
  EXPECT_EQ(c.lookahead, 5);
  EXPECT_EQ(c.lookahead_objects, (std::vector<std::string>{"train_a", "train_b"}));
  EXPECT_EQ(c.lookahead_trials, 3);
  EXPECT_EQ(c.lookahead_provenance.seed, 7u);
  EXPECT_EQ(c.openings_provenance.commit, "unknown");  // the temporary folder is no git tree
  EXPECT_DOUBLE_EQ(c.openings_step, 0.5e-3);            // the step the grid searches ran at
  // grid searches at different steps make no calibration
  dir.Write("grid/object_3.json",
            R"({"object": "b.urdf", "opening_units": 8, "time_to_90_s": 6.355, "time_to_180_s": null, "dt_ms": 1})");
  EXPECT_NE(std::system((cmd + " 2> /dev/null").c_str()), 0);
}

}  // namespace
}  // namespace slip
