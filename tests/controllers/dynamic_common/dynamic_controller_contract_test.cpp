// The controller contract for the dynamic controllers (hold_orientation, centrifugal_whip) on observations
// of a real simulated run (recorded, then replayed into fresh controllers), with the random in-memory DPM
// (tests/controllers/test_dpm_models.h) and with the oracle estimator: finite commands, no heap
// allocation in Step, the same observations give the same commands.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <vector>

#include "controllers/builtin_controllers.h"
#include "engine/core/config_error.h"
#include "engine/scenario/experiment.h"
#include "tests/controllers/test_dpm_models.h"
#include "tests/support/allocation_counter.h"

namespace slip {
namespace {

struct Case {
  const char* controller;
  const char* estimator;
};

ControllerParams Params(const Case& c) {
  ControllerParams p;
  p.Set("estimator", c.estimator);
  if (std::string(c.estimator) == "dpm") p.Set("model", testing::RegisterRandomDpmModel());
  return p;
}

std::vector<Observation> RecordObservations(const Case& c, double seconds) {
  ExperimentConfig config;
  config.robot.rig.object_urdf = ResolveObjectUrdf("train_b");
  config.robot.duration = seconds;
  config.controller = c.controller;
  config.params = Params(c);
  Experiment e(config, BuiltinControllers());
  std::vector<Observation> out{e.observation()};
  while (e.StepControl()) out.push_back(e.observation());
  return out;
}

bool Finite(const Command& c) {
  for (double q : c.joint_targets)
    if (!std::isfinite(q)) return false;
  return std::isfinite(c.tool_rotation);
}

class DynamicControllerContract : public ::testing::TestWithParam<Case> {};

TEST_P(DynamicControllerContract, FiniteAllocationFreeDeterministic) {
  const Case c = GetParam();
  const std::vector<Observation> obs = RecordObservations(c, 2.5);
  ASSERT_GT(obs.size(), 200u);
  const RobotDescription robot;
  auto a = BuiltinControllers().Create(c.controller, Params(c));
  auto b = BuiltinControllers().Create(c.controller, Params(c));
  a->Reset(robot, obs[0]);
  b->Reset(robot, obs[0]);
  long allocations = 0;
  int writes = 0;
  for (size_t i = 1; i < obs.size(); ++i) {
    const long before = testing_support::Allocations();
    const Command ca = a->Step(obs[i]);
    allocations += testing_support::Allocations() - before;
    const Command cb = b->Step(obs[i]);
    ASSERT_TRUE(Finite(ca)) << "tick " << i;
    EXPECT_EQ(ca.arm_mode, cb.arm_mode) << "tick " << i;
    EXPECT_EQ(ca.tool_rotation, cb.tool_rotation) << "tick " << i;
    EXPECT_EQ(ca.joint_targets, cb.joint_targets) << "tick " << i;
    EXPECT_EQ(ca.gripper_write, cb.gripper_write) << "tick " << i;
    EXPECT_EQ(ca.gripper_position, cb.gripper_position) << "tick " << i;
    writes += ca.gripper_write;
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_GE(writes, 2);  // at least the grasp and the opening
  EXPECT_EQ(a->Info().reads_oracle, std::string(c.estimator) == "oracle");
}

INSTANTIATE_TEST_SUITE_P(Dynamic, DynamicControllerContract,
                         ::testing::Values(Case{"hold_orientation", "dpm"}, Case{"hold_orientation", "oracle"},
                                           Case{"centrifugal_whip", "dpm"}, Case{"centrifugal_whip", "oracle"}),
                         [](const auto& test_info) {
                           return std::string(test_info.param.controller) + "_" + test_info.param.estimator;
                         });

TEST(DynamicControllerContract, LearnedControllersNeedAModel) {
  for (const char* name : {"hold_orientation", "centrifugal_whip"}) {
    EXPECT_THROW(BuiltinControllers().Create(name, ControllerParams()), ConfigError) << name;
    ControllerParams p;
    p.Set("model", "/nonexistent/model.pt");
    EXPECT_THROW(BuiltinControllers().Create(name, p), ConfigError) << name;
    ControllerParams q;
    q.Set("estimator", "truth");
    EXPECT_THROW(BuiltinControllers().Create(name, q), ConfigError) << name;
  }
}

}  // namespace
}  // namespace slip
