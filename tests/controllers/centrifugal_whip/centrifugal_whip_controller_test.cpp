// centrifugal_whip: a base swing turns the object in the grasp with no wrist rotation (oracle estimator:
// the motion and the stop logic are under test here, not the DPM).

#include "controllers/centrifugal_whip/centrifugal_whip_controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "controllers/builtin_controllers.h"
#include "engine/scenario/experiment.h"

namespace slip {
namespace {

constexpr double kDeg = M_PI / 180.0;

TEST(CentrifugalWhipTest, TheSwingTurnsTheObjectWithoutTurningTheWrist) {
  ExperimentConfig c;
  c.robot.rig.object_urdf = ResolveObjectUrdf("train_b");
  c.robot.duration = 3.0;
  c.controller = "centrifugal_whip";
  c.params.Set("estimator", "oracle");
  c.params.Set("open_units", "9");
  Experiment e(c, BuiltinControllers());
  const Observation first = e.observation();
  double max_speed = 0.0;
  while (e.StepControl()) {
    const Observation& o = e.observation();
    max_speed = std::max(max_speed, std::abs(o.joint_velocities[0]));
    for (int j = 1; j < kArmJoints; ++j) ASSERT_NEAR(o.joint_positions[j], first.joint_positions[j], 1e-9) << j;
  }
  const ExperimentMetrics m = e.Metrics();
  ASSERT_FALSE(m.failed) << m.failure;
  EXPECT_LT(m.max_tool_rotation, 0.1 * kDeg);           // no rotation about the grasp axis
  EXPECT_LE(max_speed, M_PI + 1e-9);                    // within the UR5's 180 deg/s
  EXPECT_GT(max_speed, 30.0 * kDeg);                    // and it did swing
  EXPECT_EQ(e.record().back().phase, ControllerPhase::kStopped);     // the estimate reached the target: closed
  EXPECT_GT(m.final_angle, 45.0 * kDeg);                // turned by the motion, then held
  EXPECT_LT(m.final_angle, 120.0 * kDeg);
}

TEST(CentrifugalWhipTest, NoSlopeAndAHonestOracleFlag) {
  ControllerParams p;
  p.Set("estimator", "oracle");
  p.Set("slope_deg", "10");  // a scene's slope is ignored: the arm's motion starts the slip
  const CentrifugalWhipConfig c = CentrifugalWhipFromParams(p);
  EXPECT_EQ(c.grasp.slope, 0.0);
  EXPECT_TRUE(MakeCentrifugalWhip(p)->Info().reads_oracle);
}

}  // namespace
}  // namespace slip
