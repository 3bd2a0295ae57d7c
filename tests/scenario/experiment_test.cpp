// The experiment loop on the simulated robot: tick timing, the release, the oracle channel, records.

#include "engine/scenario/experiment.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/config_error.h"

namespace slip {
namespace {

// grasps with full force at the first tick, then holds; remembers what it saw
class GraspAndHold : public Controller {
 public:
  explicit GraspAndHold(bool oracle) : oracle_(oracle) {}
  ControllerInfo Info() const override { return {"grasp_and_hold", 100.0, oracle_}; }
  void Reset(const RobotDescription&, const Observation& first) override {
    first_ = first;
    steps_ = 0;
  }
  Command Step(const Observation& obs) noexcept override {
    last_ = obs;
    return steps_++ == 0 ? Command::Gripper(255, 255, 255) : Command::Hold();
  }
  Observation first_, last_;
  int steps_ = 0;
  bool oracle_;
};

ControllerRegistry TestRegistry(GraspAndHold** made) {
  ControllerRegistry r;
  r.Register("grasp_and_hold", "test", [made](const ControllerParams& p) {
    auto c = std::make_unique<GraspAndHold>(p.Flag("oracle", false));
    *made = c.get();
    return c;
  });
  return r;
}

ExperimentConfig TrainB(double seconds) {
  ExperimentConfig c;
  c.robot.rig.object_urdf = ResolveObjectUrdf("train_b");
  c.robot.duration = seconds;
  c.controller = "grasp_and_hold";
  return c;
}

TEST(ExperimentTest, TicksAtTheControlRateAndHoldsAFullGrasp) {
  GraspAndHold* made = nullptr;
  const ControllerRegistry registry = TestRegistry(&made);
  Experiment e(TrainB(1.0), registry);
  const ExperimentMetrics m = e.Run();
  EXPECT_FALSE(m.failed) << m.failure;
  EXPECT_EQ(m.ticks, 100);                       // 1 s at 100 Hz
  EXPECT_NEAR(e.time(), 1.0, 1e-9);
  EXPECT_TRUE(e.robot().released());             // the person let go once gOBJ reported the object
  EXPECT_LT(std::abs(m.final_angle), 2.0 * M_PI / 180.0);  // full force: it does not slip
  EXPECT_EQ(made->last_.gripper.g_obj, 2);
  // the baseline is the open sensor (~1000 counts); the grasped frame presses above it
  double above = 0.0;
  for (int k = 0; k < kFrameTaxels; ++k) {
    EXPECT_GT(made->first_.tactile_baseline.s[k], 900);
    above += made->last_.tactile.s[k] - made->last_.tactile_baseline.s[k];
  }
  EXPECT_GT(above, 100.0);
  EXPECT_TRUE(std::isnan(made->last_.oracle.in_hand_angle));
}

TEST(ExperimentTest, TheRobotDescribesTheArmsUrdfLimits) {
  GraspAndHold* made = nullptr;
  const ControllerRegistry registry = TestRegistry(&made);
  Experiment e(TrainB(0.1), registry);
  const RobotDescription d = e.robot().Describe();
  EXPECT_NEAR(d.joint_upper[0], 2.0 * M_PI, 1e-9);   // assets/robots/ur5: +-2 pi, elbow +-pi, pi rad/s
  EXPECT_NEAR(d.joint_lower[2], -M_PI, 1e-9);
  EXPECT_NEAR(d.joint_speed_limit, M_PI, 1e-9);
  EXPECT_DOUBLE_EQ(d.tick_rate_hz, 100.0);
}

TEST(ExperimentTest, OracleChannelOnlyForOracleControllers) {
  GraspAndHold* made = nullptr;
  const ControllerRegistry registry = TestRegistry(&made);
  ExperimentConfig c = TrainB(0.2);
  c.params.Set("oracle", "true");
  Experiment e(c, registry);
  e.Run();
  EXPECT_TRUE(e.Metrics().oracle);
  EXPECT_TRUE(std::isfinite(made->last_.oracle.in_hand_angle));
}

TEST(ExperimentTest, RejectsARateThePhysicsStepDoesNotDivide) {
  GraspAndHold* made = nullptr;
  const ControllerRegistry registry = TestRegistry(&made);
  ExperimentConfig c = TrainB(0.2);
  c.robot.tick_rate_hz = 300.0;
  EXPECT_THROW(Experiment(c, registry), ConfigError);
}

TEST(ExperimentTest, SameSeedSameRecord) {
  GraspAndHold* made = nullptr;
  const ControllerRegistry registry = TestRegistry(&made);
  Experiment a(TrainB(0.5), registry), b(TrainB(0.5), registry);
  a.Run();
  b.Run();
  ASSERT_EQ(a.record().size(), b.record().size());
  for (size_t i = 0; i < a.record().size(); ++i) EXPECT_EQ(a.record()[i].angle, b.record()[i].angle);
}

}  // namespace
}  // namespace slip
