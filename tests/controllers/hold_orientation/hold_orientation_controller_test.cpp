// hold_orientation: the keep-orientation experiment on the simulated rig (oracle estimator: the control
// law, not the DPM, is under test here), and the regulator's direction on synthetic observations.

#include "controllers/hold_orientation/hold_orientation_controller.h"

#include <gtest/gtest.h>

#include <cmath>

#include "controllers/builtin_controllers.h"
#include "engine/scenario/calibration.h"
#include "engine/scenario/experiment.h"

namespace slip {
namespace {

constexpr double kDeg = M_PI / 180.0;

TEST(HoldOrientationTest, KeepsTheWorldOrientationWhileTheWristTurnsNinetyDegrees) {
  ExperimentConfig c;
  c.robot.rig.object_urdf = ResolveObjectUrdf("train_b");
  c.robot.duration = 8.0;
  c.controller = "hold_orientation";
  c.params.Set("estimator", "oracle");
  c.params.Set("open_units", std::to_string(ActiveCalibration().OpeningUnits("train_b").value()));
  Experiment e(c, BuiltinControllers());
  const ExperimentMetrics m = e.Run();
  ASSERT_FALSE(m.failed) << m.failure;
  EXPECT_GE(m.orientation_turn, 90.0 * kDeg);           // the wrist turned at least 90 deg while holding
  EXPECT_LT(m.max_orientation_drift, 10.0 * kDeg);      // the object stayed within 10 deg in the world
  EXPECT_EQ(e.record().back().phase, ControllerPhase::kDone);
  // the object slipped in the grasp by about the wrist's turn (that is how it stayed put)
  EXPECT_GT(e.record().back().in_hand_angle, 80.0 * kDeg);
}

// synthetic observations: the grasp procedure, the slope, the catch, then the hold with a chosen tilt
class SyntheticRun {
 public:
  SyntheticRun() {
    ControllerParams p;
    p.Set("estimator", "oracle");
    p.Set("open_units", "9");
    controller_ = MakeHoldOrientation(p);
    obs_.gripper.g_po = 154;
    obs_.tactile_fresh = true;
    obs_.oracle.in_hand_angle = 0.0;
    controller_->Reset(RobotDescription{}, obs_);
  }
  // ticks until the controller reports `phase` (the object at `in_hand`, the tool as commanded)
  bool RunUntil(ControllerPhase phase, double in_hand, int max_ticks = 1000) {
    for (int i = 0; i < max_ticks; ++i) {
      Tick(in_hand);
      if (controller_->Telemetry().phase == phase) return true;
    }
    return false;
  }
  Command Tick(double in_hand) {
    obs_.time += 0.01;
    obs_.gripper.g_obj = 2;
    obs_.oracle.in_hand_angle = in_hand;
    last_ = controller_->Step(obs_);
    if (last_.arm_mode == ArmMode::kToolRotation) obs_.tool_rotation = last_.tool_rotation;  // an ideal wrist
    if (last_.gripper_write) position_ = last_.gripper_position;
    return last_;
  }
  Observation obs_;
  Command last_;
  int position_ = 0;
  std::unique_ptr<Controller> controller_;
};

TEST(HoldOrientationTest, TightensWhenTheObjectFallsAheadAndLoosensWhenDragged) {
  SyntheticRun run;
  ASSERT_TRUE(run.RunUntil(ControllerPhase::kApproach, 0.0));
  EXPECT_NEAR(run.obs_.tool_rotation, 10.0 * kDeg, 1e-12);  // the initial slope
  ASSERT_TRUE(run.RunUntil(ControllerPhase::kCatch, 25.0 * kDeg));           // world tilt 35 deg >= 30 deg
  EXPECT_EQ(run.position_, 145 + 3);                          // caught 3 units tighter than the opening
  ASSERT_TRUE(run.RunUntil(ControllerPhase::kHold, 20.0 * kDeg));             // settles at a world tilt of 30 deg
  EXPECT_NEAR(run.controller_->Telemetry().target, 30.0 * kDeg, 1e-9);
  // hold: the wrist turns back (negative); the object keeps its world tilt when in-hand = 30 - tool
  for (int i = 0; i < 20; ++i) run.Tick(30.0 * kDeg - run.obs_.tool_rotation);
  EXPECT_LT(run.obs_.tool_rotation, 10.0 * kDeg - 2.0 * kDeg);
  const int steady = run.position_;
  // falls 5 deg ahead of the world orientation: tighter
  for (int i = 0; i < 10; ++i) run.Tick(35.0 * kDeg - run.obs_.tool_rotation);
  EXPECT_GT(run.position_, steady);
  // dragged 5 deg back with the gripper: looser, below the steady grip
  for (int i = 0; i < 60; ++i) run.Tick(25.0 * kDeg - run.obs_.tool_rotation);
  EXPECT_LT(run.position_, steady);
  EXPECT_GE(run.position_, 145 - 4);                          // never outside the regulation band
}

TEST(HoldOrientationTest, HoldsNoFirmerThanTheCatchUnlessAsked) {
  // the object far ahead for a long time: the integral saturates at the top of the band, which is
  // the catch grip (opening + catch_units) unless tighten_units says otherwise
  SyntheticRun run;
  ASSERT_TRUE(run.RunUntil(ControllerPhase::kCatch, 25.0 * kDeg));
  ASSERT_TRUE(run.RunUntil(ControllerPhase::kHold, 20.0 * kDeg));
  for (int i = 0; i < 200; ++i) run.Tick(60.0 * kDeg - run.obs_.tool_rotation);
  EXPECT_EQ(run.position_, 145 + 3);
  ControllerParams p;
  p.Set("estimator", "oracle");
  p.Set("catch_units", "2");
  EXPECT_EQ(HoldOrientationFromParams(p).tighten_units, 2);
  p.Set("tighten_units", "5");
  EXPECT_EQ(HoldOrientationFromParams(p).tighten_units, 5);
}

TEST(HoldOrientationTest, ReadsTheOracleOnlyWhenAsked) {
  ControllerParams p;
  p.Set("estimator", "oracle");
  EXPECT_TRUE(MakeHoldOrientation(p)->Info().reads_oracle);
  EXPECT_EQ(MakeHoldOrientation(p)->Info().name, "hold_orientation");
}

}  // namespace
}  // namespace slip
