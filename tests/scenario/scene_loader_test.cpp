// Scene files: what they set, and their errors on exact one-line messages.

#include <gtest/gtest.h>

#include "engine/core/config_error.h"
#include "engine/scenario/calibration.h"
#include "engine/scenario/scene_config.h"
#include "tests/support/inline_urdf.h"
#include "tests/support/temp_dir.h"

namespace slip {
namespace {

using testing::TempDir;

class SceneLoaderTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_.Write("models/ball.urdf", testing::SphereUrdf(0.1, 0.02)); }
  std::string Scene(const std::string& text) { return dir_.Write("scenes/s.yaml", text); }
  std::string Error(const std::string& text) {
    const std::string file = Scene(text);
    try {
      LoadScene(file);
    } catch (const ConfigError& e) {
      std::string what = e.what();
      if (what.rfind(file, 0) == 0) what = "FILE" + what.substr(file.size());
      return what;
    }
    return "no error";
  }
  TempDir dir_;
};

TEST_F(SceneLoaderTest, ReadsUnitsAndResolvesPathsUpward) {
  const std::string file = Scene(
      "format: slipsim-scene-1\nseed: 7\nduration_s: 0.5\nworld:\n  dt_ms: 0.5\n  solver_iterations: 50\n  solver_residual: 1.0e-9\n  solver_warm_start: 0.5\n"
      "  ground: false\nobjects:\n  - urdf: models/ball.urdf\n    in_grasp: false\n    xyz_m: [0, 0, 1]\n");
  const SceneConfig s = LoadScene(file);
  EXPECT_EQ(s.seed, 7u);
  EXPECT_DOUBLE_EQ(s.duration, 0.5);
  EXPECT_DOUBLE_EQ(s.world.dt, 0.0005);
  EXPECT_EQ(s.world.solver_iterations, 50);
  EXPECT_DOUBLE_EQ(s.world.residual_threshold, 1e-9);
  EXPECT_DOUBLE_EQ(s.world.multibody_warm_start, 0.5);
  EXPECT_FALSE(s.ground);
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.objects[0].urdf, dir_.Path("models/ball.urdf"));
  EXPECT_DOUBLE_EQ(s.objects[0].xyz.z(), 1.0);
  EXPECT_EQ(s.name, "s");
}

TEST_F(SceneLoaderTest, ErrorsNameTheFileLineAndKey) {
  EXPECT_EQ(Error("format: slipsim-scene-1\ndurration_s: 1\n"),
            "FILE:2: key 'durration_s': unknown key in 'scene': expected one of arm, controller, description, "
            "duration_s, events, experiment, faults, format, gripper, metrics, name, objects, seed, slip, world");
  // YAML would keep the first of a repeated key silently
  EXPECT_EQ(Error("format: slipsim-scene-1\nduration_s: 1\nduration_s: 2\n"),
            "FILE:3: key 'duration_s': given twice in 'scene': keep one");
  EXPECT_EQ(Error("format: slipsim-scene-1\nslip:\n  object: models/ball.urdf\n"),
            "FILE:3: key 'slip': give exactly one of open_units and grip_force_n: the grasp is either opened or held");
  EXPECT_EQ(Error("format: slipsim-scene-1\nslip:\n  object: no_such_thing\n  open_units: 3\n"),
            "FILE:3: key 'object': no object 'no_such_thing': give an id from `slipsim objects` or an object URDF");
  EXPECT_EQ(Error("format: slipsim-scene-9\n"),
            "FILE:1: key 'format': unsupported format 'slipsim-scene-9': expected slipsim-scene-1");
  EXPECT_EQ(Error("format: slipsim-scene-1\nduration_s: -3\n"),
            "FILE:2: key 'duration_s': value -3 out of range: must lie in [0, 3600]");
  EXPECT_EQ(Error("format: slipsim-scene-1\nduration_s: long\n"),
            "FILE:2: key 'duration_s': not a number: give a plain decimal number");
  EXPECT_EQ(Error("format: slipsim-scene-1\nworld:\n  dt_ms: 0\n"),
            "FILE:3: key 'dt_ms': value 0 out of range: must lie in [0.01, 10]");
  EXPECT_EQ(Error("format: slipsim-scene-1\nobjects:\n  - urdf: models/nothing.urdf\n    in_grasp: false\n"),
            "FILE:3: key 'urdf': file 'models/nothing.urdf' not found: paths are relative to the scene or the "
            "repository");
  EXPECT_EQ(Error("format: slipsim-scene-1\nobjects:\n  - urdf: models/ball.urdf\n"),
            "FILE:3: key 'in_grasp': in_grasp needs a gripper: add a 'gripper' section");
  EXPECT_EQ(Error("format: slipsim-scene-1\nworld: [1, 2]\n"), "FILE:2: key 'world': expected a map: see scenes/README.md");
  EXPECT_EQ(Error("format: slipsim-scene-1\narm:\n  urdf: models/ball.urdf\n  control_rate_hz: 300\n"),
            "FILE:4: key 'control_rate_hz': the physics step does not divide the control period: with dt_ms "
            "1.000000 use e.g. 125 or 500 Hz");
  EXPECT_EQ(Error("format: slipsim-scene-1\nworld:\n  ground: maybe\n"),
            "FILE:3: key 'ground': not a boolean: use true or false");
  EXPECT_EQ(Error("format: [unclosed\n"), "FILE:2: malformed YAML: end of sequence flow not found: check indentation and syntax");
  // a bundled object's calibrated opening holds for the step it was grid-searched at
  EXPECT_EQ(Error("format: slipsim-scene-1\nworld:\n  dt_ms: 0.5\nslip:\n  object: train_b\n"),
            "FILE:5: key 'slip': the calibrated openings (" + CalibrationFile() +
                ") were grid-searched at a 1 ms step and this scene steps at "
            "0.5 ms, where the firmest grip that slips can differ by a unit: give open_units (or grip_force_n) for "
            "this step");
  EXPECT_EQ(Error("format: slipsim-scene-1\nworld:\n  dt_ms: 0.5\nslip:\n  object: train_b\n  open_units: 5\n"),
            "no error");
}

TEST(SceneLoaderMissingTest, MissingFile) {
  try {
    LoadScene("/no/such/scene.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "/no/such/scene.yaml: scene file not found: check the path");
  }
}

}  // namespace
}  // namespace slip
