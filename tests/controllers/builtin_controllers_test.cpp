// The controller contract over every registered controller: the name it reports is its registry
// name, its rate is the declared one, Step gives finite commands, never allocates, and the same
// observations give the same commands; only the oracle baseline reads ground truth.

#include "controllers/builtin_controllers.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <map>
#include <new>

#include "engine/core/config_error.h"
#include "tests/controllers/test_dpm_models.h"
#include "tests/controllers/synthetic_observations.h"
#include "tests/support/allocation_counter.h"

namespace slip {
namespace {

// the parameters each registered controller needs in this test (a new controller adds a line)
ControllerParams TestParams(const std::string& name) {
  static const std::map<std::string, std::map<std::string, std::string>> kParams = {
      {"dpm_stopper", {{"model", "memory:random_dpm"}, {"validation_deg", "360"}, {"target_deg", "200"}}},
      {"timed_stopper", {{"close_after_s", "0.5"}}},
      {"oracle_stopper", {}},
      {"free_slip", {{"open_units", "9"}}},
      {"keyboard", {}},
      {"hold_orientation", {{"model", "memory:random_dpm"}}},
      {"centrifugal_whip", {{"model", "memory:random_dpm"}}},
  };
  const auto it = kParams.find(name);
  if (it == kParams.end()) ADD_FAILURE() << "controller '" << name << "' has no test parameters: add it to kParams";
  return ControllerParams(it == kParams.end() ? std::map<std::string, std::string>{} : it->second, "test");
}

bool Finite(const Command& c) {
  for (double q : c.joint_targets)
    if (!std::isfinite(q)) return false;
  return std::isfinite(c.tool_rotation);
}

bool Same(const Command& a, const Command& b) {
  return a.arm_mode == b.arm_mode && a.joint_targets == b.joint_targets && a.tool_rotation == b.tool_rotation &&
         a.gripper_write == b.gripper_write && a.gripper_position == b.gripper_position &&
         a.gripper_speed == b.gripper_speed && a.gripper_force == b.gripper_force;
}

TEST(BuiltinControllersTest, EveryControllerKeepsTheContract) {
  testing::RegisterRandomDpmModel();
  const std::vector<std::string> names = BuiltinControllers().Names();
  ASSERT_GE(names.size(), 4u);
  for (const std::string& name : names) {
    SCOPED_TRACE(name);
    auto a = BuiltinControllers().Create(name, TestParams(name));
    auto b = BuiltinControllers().Create(name, TestParams(name));
    const ControllerInfo info = a->Info();
    EXPECT_EQ(info.name, name);
    EXPECT_DOUBLE_EQ(info.rate_hz, 100.0);
    EXPECT_EQ(info.reads_oracle, name == "oracle_stopper") << "only the oracle baseline may read ground truth";
    testing::SyntheticRun run;
    run.oracle = info.reads_oracle;
    const std::vector<Observation> obs = testing::MakeObservations(run, 400);
    const RobotDescription robot;
    a->Reset(robot, obs[0]);
    b->Reset(robot, obs[0]);
    long allocations = 0;
    for (size_t i = 1; i < obs.size(); ++i) {
      const long before = testing_support::Allocations();
      const Command ca = a->Step(obs[i]);
      allocations += testing_support::Allocations() - before;
      const Command cb = b->Step(obs[i]);
      ASSERT_TRUE(Finite(ca)) << "tick " << i;
      ASSERT_TRUE(Same(ca, cb)) << "tick " << i;
      EXPECT_NE(a->Telemetry().phase, ControllerPhase::kNone) << "tick " << i;
    }
    EXPECT_EQ(allocations, 0) << "Step allocated";
    // a reset starts over: the same commands again
    a->Reset(robot, obs[0]);
    auto c = BuiltinControllers().Create(name, TestParams(name));
    c->Reset(robot, obs[0]);
    for (size_t i = 1; i < obs.size(); ++i) ASSERT_TRUE(Same(a->Step(obs[i]), c->Step(obs[i]))) << "tick " << i;
  }
}

TEST(BuiltinControllersTest, UnknownNamesAndParametersAreConfigErrors) {
  EXPECT_THROW(BuiltinControllers().Create("no_such", ControllerParams()), ConfigError);
  EXPECT_THROW(BuiltinControllers().Create("timed_stopper", ControllerParams({{"bogus", "1"}}, "t")), ConfigError);
  EXPECT_THROW(BuiltinControllers().Create("timed_stopper", ControllerParams({{"close_after_s", "x"}}, "t")),
               ConfigError);
  EXPECT_THROW(BuiltinControllers().Create("dpm_stopper", ControllerParams()), ConfigError);  // no model
  EXPECT_THROW(BuiltinControllers().Create("dpm_stopper", ControllerParams({{"model", "/no/such.pt"}}, "t")),
               ConfigError);
  // the scene's task values are offered: a controller that does not use them is fine
  ControllerParams p;
  p.Offer("open_units", "9");
  p.Offer("target_deg", "90");
  EXPECT_NO_THROW(BuiltinControllers().Create("keyboard", p));
}

}  // namespace
}  // namespace slip
