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
  t[5] += 1e-3;  // 0.1 rad/s
  const JointTargets asked = t;
  ASSERT_TRUE(limits.Apply(t, 0.0));
  EXPECT_EQ(t, asked);
  EXPECT_EQ(limits.stats().total(), 0);
  EXPECT_STREQ(limits.last_event(), "");
}

TEST_F(ClientLimitsTest, TheSpeedLimitShortensTheStep) {
  ClientLimits limits = Make();
  const double step_max = description_.joint_speed_limit * 0.01;  // [rad] per cycle
  JointTargets t = kFakeStartJoints;
  for (int i = 1; i <= 20; ++i) {
    JointTargets ask = t;
    ask[5] += 1.0;  // far more than one cycle at the speed limit
    ask[4] += 0.5 * step_max;  // within it: unchanged
    ASSERT_TRUE(limits.Apply(ask, i * 0.01));
    EXPECT_NEAR(ask[5] - t[5], step_max, 1e-12) << "cycle " << i;
    EXPECT_NEAR(ask[4] - t[4], 0.5 * step_max, 1e-12) << "cycle " << i;
    t = ask;
  }
  EXPECT_EQ(limits.stats().speed_limited, 20);
  EXPECT_NE(std::strstr(limits.last_event(), "speed limit"), nullptr) << limits.last_event();
}

TEST_F(ClientLimitsTest, AnArmAcceleratingPastTheLimitHolds) {
  ClientLimits limits = Make();
  const double a = description_.joint_acceleration_limit;
  JointTargets qd{};
  limits.Measure(qd);
  qd[1] = 1.05 * a * 0.01;  // within the limit and its 10 % measurement tolerance
  limits.Measure(qd);
  JointTargets t = kFakeStartJoints;
  t[1] += 1e-3;
  EXPECT_TRUE(limits.Apply(t, 0.01));
  EXPECT_NEAR(limits.measured_acceleration(), 1.05 * a, 1e-9);
  qd[1] += 1.2 * a * 0.01;  // 20 % past it
  limits.Measure(qd);
  JointTargets u = t;
  u[1] += 1e-3;
  EXPECT_FALSE(limits.Apply(u, 0.02));
  EXPECT_EQ(limits.stats().acceleration_holds, 1);
  EXPECT_NE(std::strstr(limits.last_event(), "accelerated"), nullptr) << limits.last_event();
  limits.Measure(qd);  // steady again
  EXPECT_TRUE(limits.Apply(u, 0.03));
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
