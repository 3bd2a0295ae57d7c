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

TEST(ExperimentTest, FaultsRunTheRobotBehindTheInjector) {
  GraspAndHold* made = nullptr;
  const ControllerRegistry registry = TestRegistry(&made);
  Experiment plain(TrainB(0.5), registry);
  plain.Run();
  // a plan with nothing due passes every observation through: the same record, bit for bit
  ExperimentConfig idle = TrainB(0.5);
  idle.faults = FaultPlan{};
  Experiment wrapped(idle, registry);
  const ExperimentMetrics mw = wrapped.Run();
  EXPECT_FALSE(mw.failed) << mw.failure;
  ASSERT_EQ(wrapped.record().size(), plain.record().size());
  for (size_t i = 0; i < plain.record().size(); ++i) EXPECT_EQ(wrapped.record()[i].angle, plain.record()[i].angle);
  // a protective stop ends it on the first tick at or after its time, also after a Reset
  ExperimentConfig stop = TrainB(0.5);
  stop.faults = FaultPlan{};
  stop.faults->protective_stop_at = 0.305;
  Experiment e(stop, registry);
  for (int run = 0; run < 2; ++run) {
    if (run == 1) e.Reset(1);
    const ExperimentMetrics m = e.Run();
    EXPECT_TRUE(m.failed);
    EXPECT_EQ(m.failure, "protective stop of the arm at t = 0.310 s");
    EXPECT_NEAR(m.duration, 0.31, 1e-9);
    EXPECT_LT(made->last_.time, 0.305);  // the controller never saw the stopped observation
  }
}

}  // namespace
}  // namespace slip
