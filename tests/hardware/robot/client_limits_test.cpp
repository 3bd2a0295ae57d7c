#include "engine/hardware/robot/client_limits.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "tests/hardware/robot/fake_links.h"
#include "tests/hardware/robot/test_description.h"

namespace slip::hw {
namespace {

using testing_support::HardwareTestDescription;
using testing_support::kFakeStartJoints;

class ClientLimitsTest : public ::testing::Test {
 protected:
  ClientLimits Make(const ClientLimitsConfig& config = {}) {
    ClientLimits limits(description_, config, 100.0);
    limits.Reset(UrKinematics().Forward(Eigen::Map<const JointVector>(kFakeStartJoints.data())), kFakeStartJoints);
    return limits;
  }
  RobotDescription description_ = HardwareTestDescription();
};

TEST_F(ClientLimitsTest, ASmallStepAtRestPassesUnchanged) {
  ClientLimits limits = Make();
  JointTargets t = kFakeStartJoints;
  t[5] += 1e-3;  // 0.1 rad/s after one cycle: within 14 rad/s^2 * 10 ms
  const JointTargets asked = t;
  ASSERT_TRUE(limits.Apply(t, 0.0));
  EXPECT_EQ(t, asked);
  EXPECT_EQ(limits.stats().total(), 0);
  EXPECT_STREQ(limits.last_event(), "");
}

TEST_F(ClientLimitsTest, AccelerationRampsTheSpeedUpAndTheSpeedLimitCapsIt) {
  ClientLimits limits = Make();
  const double dv = description_.joint_acceleration_limit * 0.01;  // [rad/s] per cycle
  JointTargets t = kFakeStartJoints;
  double previous = t[5];
  for (int i = 1; i <= 40; ++i) {  // up to the speed limit after 23 cycles, then at it
    JointTargets ask = t;
    ask[5] += 1.0;  // far more than the speed limit allows
    ASSERT_TRUE(limits.Apply(ask, i * 0.01));
    const double v = (ask[5] - previous) / 0.01;
    EXPECT_LE(v, std::min(i * dv, description_.joint_speed_limit) + 1e-9) << "cycle " << i;
    EXPECT_GE(v, std::min(i * dv, description_.joint_speed_limit) - 1e-9) << "cycle " << i;
    previous = ask[5];
    t = ask;
  }
  EXPECT_GT(limits.stats().acceleration_limited, 0);
  EXPECT_GT(limits.stats().speed_limited, 0);
  EXPECT_NE(std::strstr(limits.last_event(), "limit"), nullptr) << limits.last_event();
}

TEST_F(ClientLimitsTest, SlowingDownIsNotLimited) {
  ClientLimits limits = Make();
  JointTargets t = kFakeStartJoints;
  for (int i = 0; i < 30; ++i) {
    t[5] += 0.01;  // up to 1 rad/s (the ramp shortens the first steps)
    ASSERT_TRUE(limits.Apply(t, i * 0.01));
  }
  JointTargets same = t;  // stop at once
  ASSERT_TRUE(limits.Apply(same, 0.3));
  EXPECT_EQ(same, t);
}

TEST_F(ClientLimitsTest, TargetsOutsideTheJointLimitsOrNotFiniteHold) {
  ClientLimits limits = Make();
  JointTargets t = kFakeStartJoints;
  t[2] = description_.joint_upper[2] + 0.01;
  EXPECT_FALSE(limits.Apply(t, 1.0));
  EXPECT_EQ(limits.stats().joint_limit_holds, 1);
  EXPECT_NE(std::strstr(limits.last_event(), "joint 2"), nullptr) << limits.last_event();
  JointTargets n = kFakeStartJoints;
  n[0] = std::nan("");
  EXPECT_FALSE(limits.Apply(n, 1.01));
  EXPECT_EQ(limits.stats().non_finite_holds, 1);
}

TEST_F(ClientLimitsTest, LeavingTheWorkspaceBoxHolds) {
  ClientLimitsConfig config;
  config.workspace_half_extent = 0.002;  // [m]
  ClientLimits limits = Make(config);
  JointTargets t = kFakeStartJoints;
  int held_at = -1;
  for (int i = 0; i < 200 && held_at < 0; ++i) {
    t[0] += 0.001;  // the base turns: the TCP moves sideways
    if (!limits.Apply(t, i * 0.01)) held_at = i;
  }
  ASSERT_GE(held_at, 0);
  EXPECT_EQ(limits.stats().workspace_holds, 1);
  EXPECT_NE(std::strstr(limits.last_event(), "workspace"), nullptr) << limits.last_event();
}

TEST_F(ClientLimitsTest, TurningPastTheLargestToolRotationHolds) {
  ClientLimitsConfig config;
  config.max_tool_rotation = 0.0505;  // [rad]: 50 steps of 1 mrad pass, the 51st does not
  ClientLimits limits = Make(config);
  JointTargets t = kFakeStartJoints;
  int passed = 0;
  for (int i = 0; i < 100; ++i) {
    JointTargets ask = t;
    ask[5] += 0.001;  // wrist 3 turns the tool about the grasp axis
    if (!limits.Apply(ask, i * 0.01)) break;
    t = ask;
    ++passed;
  }
  EXPECT_EQ(limits.stats().tool_rotation_holds, 1);
  EXPECT_NEAR(t[5] - kFakeStartJoints[5], 0.05, 0.0011);
  EXPECT_EQ(passed, 50);
}

}  // namespace
}  // namespace slip::hw
