// dpm_stopper's decisions with a model whose prediction is known: zero weights, so v[k] is the
// output bias (v[k] = 0.5 + 0.05 k rad whatever the frames say).

#include "controllers/dpm_stopper/dpm_stopper.h"

#include <gtest/gtest.h>

#include "controllers/dpm_stopper/dpm_model_cache.h"
#include "engine/core/config_error.h"
#include "engine/dpm/dpm_model.h"
#include "tests/controllers/test_dpm_models.h"
#include "tests/controllers/synthetic_observations.h"

namespace slip {
namespace {

constexpr double kDeg = M_PI / 180.0;

std::shared_ptr<const DpmModel> RampModel() { return testing::MakeRampDpmModel(); }

// runs the stopper over a synthetic grasp; returns the tick of the stop (-1 = none)
int RunUntilStop(DpmStopper& s, const std::vector<Observation>& obs) {
  s.Reset(RobotDescription{}, obs[0]);
  for (size_t i = 1; i < obs.size(); ++i) {
    const Command c = s.Step(obs[i]);
    if (c.gripper_write && c.gripper_position == 255 && s.procedure().phase() == GraspPhase::kDone)
      return static_cast<int>(i);
  }
  return -1;
}

DpmStopperConfig Config(double target_deg, int lookahead) {
  DpmStopperConfig c;
  c.stopper.target = target_deg * kDeg;
  c.lookahead = lookahead;
  c.max_rise_rate = 0.0;  // the paper's rule: v[l] alone decides
  return c;
}

TEST(DpmStopperTest, ClosesWhenThePredictionAtTheLookaheadReachesTheTarget) {
  const auto obs = testing::MakeObservations({}, 300);
  // v[19] = 1.45 rad (83 deg): a 80 deg target is reached at the first slip tick, 90 deg never
  DpmStopper at80(RampModel(), Config(80.0, 19));
  const int stop = RunUntilStop(at80, obs);
  ASSERT_GT(stop, 0);
  EXPECT_NEAR(at80.Telemetry().stop_time, obs[stop].time, 1e-12);
  // the tick after the hand-over (the wrist at the slope, 0.5 deg)
  EXPECT_GT(at80.Telemetry().stop_time, at80.procedure().slope_time());
  EXPECT_NEAR(obs[stop - 1].tool_rotation, 10.0 * kDeg, 0.5 * kDeg);
  EXPECT_GT(std::abs(obs[stop - 2].tool_rotation - 10.0 * kDeg), 0.5 * kDeg);
  EXPECT_TRUE(at80.Telemetry().has_prediction);
  EXPECT_NEAR(at80.Telemetry().prediction[19], 1.45, 1e-5);
  EXPECT_NEAR(at80.Telemetry().estimate, 0.5, 1e-5);
  DpmStopper at90(RampModel(), Config(90.0, 19));
  EXPECT_EQ(RunUntilStop(at90, obs), -1);
  EXPECT_EQ(at90.Telemetry().phase, ControllerPhase::kSlip);
  // a smaller lookahead sees a smaller angle: v[10] = 1.0 rad (57 deg) < 80 deg
  DpmStopper l10(RampModel(), Config(80.0, 10));
  EXPECT_EQ(RunUntilStop(l10, obs), -1);
  EXPECT_TRUE(l10.SetParameter("lookahead", "19"));
  EXPECT_EQ(l10.lookahead(), 19);
}

TEST(DpmStopperTest, AMedianOfSteadyPredictionsClosesOnTheSameTick) {
  // v[19] is 83 deg on every frame, so the median of the latest 5 is too: the same stop as the paper's rule
  const auto obs = testing::MakeObservations({}, 300);
  DpmStopper plain(RampModel(), Config(80.0, 19));
  DpmStopperConfig c = Config(80.0, 19);
  c.median_frames = 5;
  DpmStopper median(RampModel(), c);
  const int stop = RunUntilStop(plain, obs);
  ASSERT_GT(stop, 0);
  EXPECT_EQ(RunUntilStop(median, obs), stop);
}

TEST(DpmStopperTest, TheRiseLimitRampsTheDecisionFromTheSlopeTilt) {
  // v[19] = 83 deg from the first frame: with the limit the decision climbs from the 10 deg slope at
  // 300 deg/s and reaches 80 deg (80 - 10) / 300 s = 0.233 s after the hand-over, within a frame
  const auto obs = testing::MakeObservations({}, 300);
  DpmStopper plain(RampModel(), Config(80.0, 19));
  DpmStopperConfig c = Config(80.0, 19);
  c.max_rise_rate = 300.0 * kDeg;
  DpmStopper ramped(RampModel(), c);
  const int first = RunUntilStop(plain, obs);
  const int stop = RunUntilStop(ramped, obs);
  ASSERT_GT(first, 0);
  ASSERT_GT(stop, first);
  const double hand_over = obs[first - 1].time;  // the plain rule closes on the first slip tick
  EXPECT_NEAR(obs[stop].time - hand_over, 70.0 / 300.0, 0.011);
  // the default is the limited rule
  EXPECT_NEAR(DpmStopperConfig{}.max_rise_rate, 300.0 * kDeg, 1e-12);
  // a limit faster than any frame step closes on the same tick as the paper's rule
  c.max_rise_rate = 1e5 * kDeg;
  DpmStopper fast(RampModel(), c);
  EXPECT_EQ(RunUntilStop(fast, obs), first);
  // the ramp steps once per frame: a robot without a frame rate is refused
  RobotDescription no_rate;
  no_rate.tactile_rate_hz = 0.0;
  EXPECT_THROW(ramped.Reset(no_rate, obs[0]), ConfigError);
}

TEST(DpmStopperTest, ValidatesOnlyWhenPredictionsStayBelowTheThreshold) {
  const auto obs = testing::MakeObservations({}, 400);
  DpmStopperConfig c = Config(80.0, 19);
  c.validation = 60.0 * kDeg;  // v[19] = 83 deg: never valid, no slope, no stop
  DpmStopper s(RampModel(), c);
  EXPECT_EQ(RunUntilStop(s, obs), -1);
  EXPECT_EQ(s.procedure().phase(), GraspPhase::kAborted);
  EXPECT_LT(s.procedure().slope_time(), 0.0);
}

TEST(DpmStopperTest, FactoryReadsItsParameters) {
  RegisterDpmModel("memory:ramp", RampModel());
  ControllerParams p({{"model", "memory:ramp"}, {"lookahead", "4"}, {"belief_passes", "10"}}, "t");
  auto c = MakeDpmStopper(p);
  EXPECT_EQ(static_cast<DpmStopper&>(*c).lookahead(), 4);
  EXPECT_THROW(MakeDpmStopper(ControllerParams({{"model", "memory:ramp"}, {"lookahead", "20"}}, "t")), ConfigError);
  EXPECT_THROW(MakeDpmStopper(ControllerParams({{"model", "memory:ramp"}, {"median_frames", "0"}}, "t")), ConfigError);
  EXPECT_THROW(MakeDpmStopper(ControllerParams({{"model", "memory:ramp"}, {"median_frames", "16"}}, "t")), ConfigError);
  EXPECT_THROW(MakeDpmStopper(ControllerParams({{"model", "memory:ramp"}, {"max_rise_deg_s", "-1"}}, "t")), ConfigError);
  // with MC passes the band is published
  const auto obs = testing::MakeObservations({}, 20);
  c->Reset(RobotDescription{}, obs[0]);
  for (size_t i = 1; i < obs.size(); ++i) c->Step(obs[i]);
  EXPECT_TRUE(c->Telemetry().has_band);
}

}  // namespace
}  // namespace slip
