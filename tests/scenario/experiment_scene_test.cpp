// Controlled-experiment scenes: what the experiment/controller/events/metrics blocks set, --set
// overrides, the exact one-line errors, and events applied during a run.

#include "engine/scenario/experiment_scene.h"

#include <gtest/gtest.h>

#include <limits>

#include "controllers/builtin_controllers.h"
#include "engine/core/config_error.h"
#include "engine/scenario/calibration.h"
#include "tests/support/temp_dir.h"
#include "slip_build_info.h"

namespace slip {
namespace {

using testing::TempDir;

const std::string kTrainB = std::string(SLIP_SOURCE_DIR) + "/assets/objects/train_b/train_b.urdf";

class ExperimentSceneTest : public ::testing::Test {
 protected:
  std::string Scene(const std::string& body) {
    return dir_.Write("s.yaml", "format: slipsim-scene-1\nexperiment:\n  object: " + kTrainB +
                                    "\n  grasp: {open_units: 9}\n" + body);
  }
  std::string Error(const std::string& body, const std::vector<std::string>& overrides = {}) {
    const std::string file = Scene(body);
    try {
      LoadScene(file, overrides);
    } catch (const ConfigError& e) {
      std::string what = e.what();
      if (what.rfind(file, 0) == 0) what = "FILE" + what.substr(file.size());
      EXPECT_EQ(what.find('\n'), std::string::npos) << "one line";
      return what;
    }
    return "no error";
  }
  TempDir dir_;
};

TEST_F(ExperimentSceneTest, BundledStopSceneSetsRigLatencyAndOffersTheTask) {
  const SceneConfig s = LoadScene(std::string(SLIP_SOURCE_DIR) + "/scenes/stop/stop_object_4.yaml");
  ASSERT_TRUE(s.experiment);
  EXPECT_TRUE(s.experiment->bundled);
  EXPECT_EQ(s.controller->name, "dpm_stopper");
  const ExperimentConfig c = ExperimentConfigFromScene(s);
  EXPECT_DOUBLE_EQ(c.robot.tick_rate_hz, 100.0);
  EXPECT_DOUBLE_EQ(c.robot.duration, 10.0);
  EXPECT_DOUBLE_EQ(c.robot.rig.tactile.frame_rate_hz, 100.0);
  EXPECT_DOUBLE_EQ(c.robot.rig.control_rate_hz, 125.0);
  EXPECT_DOUBLE_EQ(c.robot.rig.gripper.latency, 0.008);
  EXPECT_DOUBLE_EQ(c.robot.rig.gripper.max_speed, 0.150);
  EXPECT_NEAR(c.target, M_PI / 2, 1e-12);
  // the scene states neither: both come from the calibration file
  EXPECT_EQ(c.params.values().at("open_units"), std::to_string(*ActiveCalibration().OpeningUnits("object_4")));
  EXPECT_EQ(c.params.values().at("lookahead"), std::to_string(ActiveCalibration().lookahead));
  EXPECT_EQ(c.params.values().at("target_deg"), "90");
}

TEST_F(ExperimentSceneTest, BundledObjectsGetTheirGridSearchedOpening) {
  const std::string file =
      dir_.Write("b.yaml", "format: slipsim-scene-1\nexperiment:\n  object: " + std::string(SLIP_SOURCE_DIR) +
                               "/assets/objects/object_6/object_6.urdf\n  grasp: {open_units: 4}\n"
                               "controller: {name: timed_stopper}\n");
  EXPECT_EQ(ExperimentConfigFromScene(LoadScene(file)).params.values().at("open_units"), "4");
  EXPECT_EQ(BundledOpeningUnits("object_6"), ActiveCalibration().OpeningUnits("object_6"));
  EXPECT_FALSE(BundledOpeningUnits("mine"));
  // the calibrated opening holds for the calibration's step: another step must give its own
  const std::string bundled = std::string(SLIP_SOURCE_DIR) + "/scenes/stop/stop_object_4.yaml";
  try {
    ExperimentConfigFromScene(LoadScene(bundled, {"world.dt_ms=0.5"}));
    ADD_FAILURE() << "a 0.5 ms step took the 1 ms opening";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              bundled + ": the calibrated openings (" + CalibrationFile() +
                  ") were grid-searched at a 1 ms step and this scene steps at 0.5 ms, "
                        "where the firmest grip that slips can differ by a unit: give experiment.grasp.open_units "
                        "for this step (e.g. --set experiment.grasp.open_units=N)");
  }
  EXPECT_EQ(ExperimentConfigFromScene(LoadScene(bundled, {"world.dt_ms=0.5", "experiment.grasp.open_units=9"}))
                .params.values()
                .at("open_units"),
            "9");
  EXPECT_EQ(ExperimentConfigFromScene(LoadScene(bundled, {"world.dt_ms=0.5", "controller.params.open_units=8"}))
                .params.values()
                .at("open_units"),
            "8");
}

TEST_F(ExperimentSceneTest, ReadsLatencyEventsMetricsAndOverrides) {
  const std::string file = Scene(
      "  control_rate_hz: 125\n  target_deg: 60\n  object_tilt_deg: 3\n  duration_s: 4\n"
      "  latency: {tactile_frame_period_ms: 16, ur_cycle_ms: 2, gripper_latency_ms: 20, closing_speed_mm_per_s: 50}\n"
      "controller:\n  name: oracle_stopper\n  params: {lead_s: 0.05}\n"
      "events:\n  - at_s: 1.0\n    target_deg: 45\n  - at_s: 2.0\n    params: {lead_s: 0.1}\n"
      "metrics: [offset_deg, stop_time_s]\n");
  const SceneConfig s = LoadScene(file, {"controller.params.lead_s=0.07", "experiment.target_deg=70"});
  const ExperimentConfig c = ExperimentConfigFromScene(s);
  EXPECT_DOUBLE_EQ(c.robot.tick_rate_hz, 125.0);
  EXPECT_NEAR(c.robot.rig.tactile.frame_rate_hz, 62.5, 1e-9);
  EXPECT_NEAR(c.robot.rig.control_rate_hz, 500.0, 1e-9);
  EXPECT_DOUBLE_EQ(c.robot.rig.gripper.latency, 0.020);
  EXPECT_DOUBLE_EQ(c.robot.rig.gripper.max_speed, 0.050);
  EXPECT_NEAR(c.robot.rig.object_tilt, 3.0 * M_PI / 180.0, 1e-12);
  EXPECT_NEAR(c.target, 70.0 * M_PI / 180.0, 1e-12);
  EXPECT_EQ(c.params.values().at("lead_s"), "0.07");
  EXPECT_EQ(c.params.values().at("rate_hz"), "125");
  ASSERT_EQ(c.events.size(), 2u);
  EXPECT_NEAR(*c.events[0].target, M_PI / 4, 1e-12);
  EXPECT_EQ(c.events[1].params.at("lead_s"), "0.1");
  EXPECT_EQ(s.metrics, (std::vector<std::string>{"offset_deg", "stop_time_s"}));
}

TEST_F(ExperimentSceneTest, ErrorsAreOneClearLine) {
  const std::string ctl = "controller: {name: timed_stopper}\n";
  EXPECT_EQ(Error("  bogus: 1\n" + ctl).rfind("FILE:5: key 'bogus': unknown key in 'experiment'", 0), 0u);
  EXPECT_NE(Error("").find("key 'controller': missing in 'scene'"), std::string::npos);
  EXPECT_NE(Error("  latency: {ur_cycle_ms: 2.5}\n" + ctl).find("does not divide it"), std::string::npos);
  EXPECT_NE(Error("  control_rate_hz: 300\n" + ctl).find("does not divide the control period"), std::string::npos);
  EXPECT_NE(Error("  target_deg: abc\n" + ctl).find("key 'target_deg': not a number"), std::string::npos);
  EXPECT_NE(Error(ctl + "metrics: [offset_deg, speed]\n").find("unknown metric 'speed'"), std::string::npos);
  EXPECT_NE(Error(ctl + "events:\n  - at_s: 2\n    target_deg: 1\n  - at_s: 1\n    target_deg: 2\n")
                .find("events must be in time order"),
            std::string::npos);
  EXPECT_NE(Error(ctl + "events:\n  - at_s: 2\n").find("an event changes nothing"), std::string::npos);
  EXPECT_NE(Error(ctl + "duration_s: 3\n").find("experiment.duration_s"), std::string::npos);
  EXPECT_NE(Error("controller: {name: x, params: {a: [1, 2]}}\n").find("expected a plain value"), std::string::npos);
  EXPECT_NE(Error(ctl, {"experiment.target_deg"}).find("expected dotted.key=value"), std::string::npos);
  EXPECT_NE(Error(ctl, {"experiment.object.x=1"}).find("'object' is not a section"), std::string::npos);
  EXPECT_NE(Error(ctl, {"experiment.grasp.bogus=1"}).find("key 'bogus': unknown key in 'grasp'"), std::string::npos);
  // an object of one's own needs its opening
  const std::string mine = dir_.Write("t.yaml", "format: slipsim-scene-1\nexperiment:\n  object: " + kTrainB + "\n" + ctl);
  try {
    LoadScene(mine);
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("needs grasp: open_units"), std::string::npos) << e.what();
  }
  // controller blocks without an experiment
  const std::string plain = dir_.Write("p.yaml", "format: slipsim-scene-1\n" + ctl);
  EXPECT_THROW(LoadScene(plain), ConfigError);
}

TEST_F(ExperimentSceneTest, UnknownControllersParametersAndEventKeysFailAtConstruction) {
  auto build = [&](const std::string& body) {
    Experiment e(ExperimentConfigFromScene(LoadScene(Scene("  duration_s: 0.1\n" + body))), BuiltinControllers());
  };
  EXPECT_THROW(build("controller: {name: no_such}\n"), ConfigError);
  EXPECT_THROW(build("controller: {name: timed_stopper, params: {bogus: 1}}\n"), ConfigError);
  EXPECT_THROW(build("controller: {name: timed_stopper}\nevents:\n  - at_s: 0.05\n    params: {lookahead: 3}\n"),
               ConfigError);
  EXPECT_THROW(build("controller: {name: keyboard}\nevents:\n  - at_s: 0.05\n    target_deg: 3\n"), ConfigError);
  EXPECT_NO_THROW(build("controller: {name: timed_stopper}\nevents:\n  - at_s: 0.05\n    params: {close_after_s: 3}\n"));
}

TEST_F(ExperimentSceneTest, EventsChangeTheTargetWhileRunning) {
  const std::string file = Scene(
      "  duration_s: 0.6\ncontroller: {name: oracle_stopper}\nevents:\n  - at_s: 0.3\n    target_deg: 45\n");
  Experiment e(ExperimentConfigFromScene(LoadScene(file)), BuiltinControllers());
  while (e.time() < 0.25) e.StepControl();
  EXPECT_NEAR(e.controller().Telemetry().target, M_PI / 2, 1e-9);
  const ExperimentMetrics m = e.Run();
  EXPECT_NEAR(e.controller().Telemetry().target, M_PI / 4, 1e-9);
  EXPECT_NEAR(m.target, M_PI / 4, 1e-9);
  EXPECT_NEAR(m.offset, m.final_angle - M_PI / 4, 1e-12);
  EXPECT_TRUE(m.oracle);
}

TEST_F(ExperimentSceneTest, ReadsTheFaultsBlockWithTimesInSeconds) {
  const std::string ctl = "controller: {name: timed_stopper}\n";
  const SceneConfig none = LoadScene(Scene(ctl));
  EXPECT_FALSE(none.faults);
  EXPECT_FALSE(ExperimentConfigFromScene(none).faults);
  const SceneConfig s = LoadScene(Scene(ctl + "faults:\n  stale_state_s: 1.25\n  stale_state_reads: 4\n"
                                             "  drop_tactile_s: 2\n  protective_stop_s: 3.5\n"
                                             "  gripper_fault_s: 4\n  gripper_fault_code: 0x0B\n"));
  ASSERT_TRUE(s.faults);
  EXPECT_DOUBLE_EQ(s.faults->stale_state_at, 1.25);
  EXPECT_EQ(s.faults->stale_state_reads, 4);
  EXPECT_DOUBLE_EQ(s.faults->drop_tactile_at, 2.0);
  EXPECT_EQ(s.faults->drop_tactile_reads, std::numeric_limits<int>::max());  // until the end
  EXPECT_DOUBLE_EQ(s.faults->protective_stop_at, 3.5);
  EXPECT_DOUBLE_EQ(s.faults->gripper_fault_at, 4.0);
  EXPECT_EQ(s.faults->gripper_fault, 0x0B);
  const ExperimentConfig c = ExperimentConfigFromScene(s);
  ASSERT_TRUE(c.faults);
  EXPECT_DOUBLE_EQ(c.faults->protective_stop_at, 3.5);
  // --set adds the block to a scene without one
  const SceneConfig set = LoadScene(Scene(ctl), {"faults.protective_stop_s=2.0"});
  ASSERT_TRUE(set.faults);
  EXPECT_DOUBLE_EQ(set.faults->protective_stop_at, 2.0);
  EXPECT_LT(set.faults->gripper_fault_at, 0.0);
}

TEST_F(ExperimentSceneTest, FaultErrorsAreOneClearLine) {
  const std::string ctl = "controller: {name: timed_stopper}\n";
  EXPECT_EQ(Error(ctl + "faults:\n  stop_s: 1\n").rfind("FILE:7: key 'stop_s': unknown key in 'faults'", 0), 0u);
  EXPECT_NE(Error(ctl + "faults: {protective_stop_s: 11}\n").find("key 'protective_stop_s': value 11"),
            std::string::npos);
  EXPECT_NE(Error(ctl + "faults: {gripper_fault_s: -1}\n").find("key 'gripper_fault_s'"), std::string::npos);
  EXPECT_NE(Error(ctl + "faults: {stale_state_s: x}\n").find("key 'stale_state_s': not a number"), std::string::npos);
  EXPECT_NE(Error(ctl + "faults: {gripper_fault_s: 1, gripper_fault_code: 0}\n").find("key 'gripper_fault_code'"),
            std::string::npos);
  EXPECT_NE(Error(ctl + "faults: {drop_tactile_reads: 3}\n").find("has no effect without drop_tactile_s"),
            std::string::npos);
  EXPECT_NE(Error(ctl + "faults: {}\n").find("no fault is scheduled"), std::string::npos);
  EXPECT_NE(Error(ctl, {"faults.protective_stop_s=[1]"}).find("key 'protective_stop_s'"), std::string::npos);
  const std::string plain = dir_.Write("p.yaml", "format: slipsim-scene-1\nfaults: {protective_stop_s: 1}\n");
  try {
    LoadScene(plain);
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("key 'faults': only a controlled experiment"), std::string::npos) << e.what();
  }
}

// a scene's fault ends the run failed on the first control tick at or after it, with the loop's reason
ExperimentMetrics RunWithFault(const std::string& file, const std::string& fault) {
  Experiment e(ExperimentConfigFromScene(LoadScene(file, {fault})), BuiltinControllers());
  return e.Run();
}

TEST_F(ExperimentSceneTest, AProtectiveStopEndsTheRunFailedWithinOneTick) {
  const std::string file = Scene("  duration_s: 3\ncontroller: {name: timed_stopper}\n");
  const ExperimentMetrics m = RunWithFault(file, "faults.protective_stop_s=1.2");
  EXPECT_TRUE(m.failed);
  EXPECT_EQ(m.failure, "protective stop of the arm at t = 1.200 s");
  EXPECT_GE(m.duration, 1.2 - 1e-9);
  EXPECT_LE(m.duration, 1.2 + 0.01 + 1e-9);  // one control tick at 100 Hz
}

TEST_F(ExperimentSceneTest, AGripperFaultEndsTheRunFailedWithinOneTick) {
  // the code in the file, the time from --set (applied to the tree before it is read)
  const std::string file =
      Scene("  duration_s: 3\ncontroller: {name: timed_stopper}\nfaults: {gripper_fault_code: 0x0B}\n");
  const ExperimentMetrics m = RunWithFault(file, "faults.gripper_fault_s=0.735");
  EXPECT_TRUE(m.failed);
  EXPECT_NE(m.failure.find("gripper fault gFLT = 0x0B at t = "), std::string::npos) << m.failure;
  EXPECT_GE(m.duration, 0.735 - 1e-9);
  EXPECT_LE(m.duration, 0.735 + 0.01 + 1e-9);
}

TEST_F(ExperimentSceneTest, AStaleRobotStateEndsTheRunFailed) {
  const std::string file = Scene("  duration_s: 3\ncontroller: {name: timed_stopper}\n");
  const ExperimentMetrics m = RunWithFault(file, "faults.stale_state_s=0.5");
  EXPECT_TRUE(m.failed);
  EXPECT_NE(m.failure.find("stale robot state"), std::string::npos) << m.failure;
  EXPECT_LT(m.duration, 1.0);
}

TEST_F(ExperimentSceneTest, TheBundledFaultSceneStopsTheArmAtItsTime) {
  const SceneConfig s = LoadScene(std::string(SLIP_SOURCE_DIR) + "/scenes/faults/faults_protective_stop.yaml");
  ASSERT_TRUE(s.faults);
  Experiment e(ExperimentConfigFromScene(s), BuiltinControllers());
  const ExperimentMetrics m = e.Run();
  EXPECT_TRUE(m.failed);
  EXPECT_EQ(m.failure, "protective stop of the arm at t = 1.500 s");
  EXPECT_NEAR(m.duration, 1.5, 0.01 + 1e-9);
}

}  // namespace
}  // namespace slip
