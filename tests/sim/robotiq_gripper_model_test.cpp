// The 2F-85 register model: register maps, latency, speed limits, object detection (gOBJ),
// releasing after a full grasp, force mode, the delay line, config checks and determinism.
// A tiny plant stands in for the finger servo: the fingers follow the reference unless an
// obstacle stops them, and then the force is a saturated spring on the reference error.

#include "engine/sim/robotiq_gripper_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace slip {
namespace {

constexpr double kDt = 0.001;  // [s] physics step

// fingers around an object of width `object` (0 = none: they stop on each other at 0) and inside
// a wall at `wall` (opening can't exceed it); the servo pushes with min(limit, k * error)
struct Plant {
  double object = 0.0;  // [m]
  double wall = 1.0;    // [m]
  double k = 2e4;       // [N/m] servo stiffness on the reference error
  double opening = 0.085;
  double force = 0.0;

  void Apply(const GripperDrive& d) {
    const double r = d.target_opening;
    opening = std::clamp(r, object, wall);
    force = std::min(d.max_force, k * std::abs(r - opening));
  }
};

// steps the model and the plant from step index k0 for n steps; returns the next index
int StepFor(RobotiqGripperModel& g, Plant& p, int k0, int n, std::vector<GripperDrive>* log = nullptr) {
  for (int k = k0; k < k0 + n; ++k) {
    const GripperDrive d = g.Step(k * kDt, kDt, p.opening, p.force);
    p.Apply(d);
    if (log) log->push_back(d);
  }
  return k0 + n;
}

TEST(RobotiqGripperModelTest, RegisterMapsFollowTheEncoderAndRoundTrip) {
  const RobotiqGripperConfig c;
  EXPECT_DOUBLE_EQ(RobotiqOpeningForRegister(c, 3.0), 0.085);
  EXPECT_DOUBLE_EQ(RobotiqOpeningForRegister(c, 230.0), 0.0);
  EXPECT_NEAR(RobotiqOpeningPerUnit(c), 0.374e-3, 0.001e-3);
  EXPECT_NEAR(RobotiqOpeningForRegister(c, 255.0), -25.0 * RobotiqOpeningPerUnit(c), 1e-15);
  for (int pos = 0; pos <= 255; ++pos) {
    const auto reg = static_cast<std::uint8_t>(pos);
    EXPECT_NEAR(RobotiqRegisterForOpening(c, RobotiqOpeningForRegister(c, pos)), pos, 1e-9);
    // a request below the open reading opens fully, which reads back as 3
    EXPECT_EQ(RobotiqPositionForOpening(c, RobotiqTargetOpening(c, reg)), std::max(pos, 3)) << pos;
  }
  EXPECT_DOUBLE_EQ(RobotiqTargetOpening(c, 0), 0.085);
  // gPO rounds to the nearest unit and stays within 0..255
  EXPECT_EQ(RobotiqPositionForOpening(c, 0.0), 230);
  EXPECT_EQ(RobotiqPositionForOpening(c, 0.4 * RobotiqOpeningPerUnit(c)), 230);
  EXPECT_EQ(RobotiqPositionForOpening(c, 0.6 * RobotiqOpeningPerUnit(c)), 229);
  EXPECT_EQ(RobotiqPositionForOpening(c, -1.0), 255);
  EXPECT_EQ(RobotiqPositionForOpening(c, 1.0), 0);
  EXPECT_EQ(RobotiqPositionForOpening(c, std::nan("")), 0);
  // speed and force registers
  EXPECT_DOUBLE_EQ(RobotiqSpeedForRegister(c, 0), 0.020);
  EXPECT_DOUBLE_EQ(RobotiqSpeedForRegister(c, 255), 0.150);
  EXPECT_DOUBLE_EQ(RobotiqForceForRegister(c, 0), 20.0);
  EXPECT_DOUBLE_EQ(RobotiqForceForRegister(c, 255), 235.0);
  EXPECT_NEAR(RobotiqForceForRegister(c, 128), 20.0 + 215.0 * 128.0 / 255.0, 1e-12);
}

TEST(RobotiqGripperModelTest, CommandsWaitForTheLatency) {
  RobotiqGripperModel g;  // 8 ms
  const GripperDrive reset = g.drive();
  EXPECT_DOUBLE_EQ(reset.target_opening, 0.085);
  EXPECT_EQ(g.status().g_gto, 0);
  EXPECT_EQ(g.status().g_pr, 3);

  ASSERT_TRUE(g.Command(255, 255, 255, 0.0));
  EXPECT_EQ(g.pending_commands(), 1u);
  for (int k = 0; k < 8; ++k) {  // steps starting at 0..7 ms: nothing yet
    const GripperDrive d = g.Step(k * kDt, kDt, 0.085, 0.0);
    EXPECT_EQ(d.target_opening, reset.target_opening) << k;
    EXPECT_EQ(d.max_force, reset.max_force) << k;
    EXPECT_EQ(g.status().g_pr, 3) << k;
    EXPECT_EQ(g.status().g_gto, 0) << k;
  }
  // the step starting at 8 ms: in full effect
  const GripperDrive d = g.Step(8 * kDt, kDt, 0.085, 0.0);
  EXPECT_DOUBLE_EQ(d.target_opening, 0.085 - 0.150 * kDt);
  EXPECT_DOUBLE_EQ(d.max_force, 235.0);
  EXPECT_EQ(g.status().g_pr, 255);
  EXPECT_EQ(g.status().g_gto, 1);
  EXPECT_EQ(g.pending_commands(), 0u);
}

TEST(RobotiqGripperModelTest, LatencyIsConfigurable) {
  RobotiqGripperConfig c;
  c.latency = 0.020;
  RobotiqGripperModel g(c);
  ASSERT_TRUE(g.Command(255, 255, 255, 0.005));
  int k = 0;
  for (; k < 25; ++k) EXPECT_EQ(g.Step(k * kDt, kDt, 0.085, 0.0).target_opening, 0.085) << k;
  EXPECT_LT(g.Step(k * kDt, kDt, 0.085, 0.0).target_opening, 0.085);

  c.latency = 0.0;
  RobotiqGripperModel now(c);
  ASSERT_TRUE(now.Command(255, 255, 255, 0.0));
  EXPECT_LT(now.Step(0.0, kDt, 0.085, 0.0).target_opening, 0.085);
}

// rate of the reference [m/s] over `seconds` once it moves
double MeasuredRate(std::uint8_t position, std::uint8_t speed, double start, double seconds) {
  RobotiqGripperModel g;
  g.Reset(start);
  Plant p;
  p.opening = start;
  g.Command(position, speed, 255, 0.0);
  int k = StepFor(g, p, 0, 9);  // through the latency and one step of motion
  const double x0 = g.drive().target_opening;
  double previous = x0;
  const int n = static_cast<int>(std::lround(seconds / kDt));
  for (int i = 0; i < n; ++i) {
    k = StepFor(g, p, k, 1);
    const double step = std::abs(g.drive().target_opening - previous);
    EXPECT_NEAR(step / kDt, RobotiqSpeedForRegister(g.config(), speed), 1e-9) << i;  // constant rate
    previous = g.drive().target_opening;
  }
  return std::abs(previous - x0) / seconds;
}

TEST(RobotiqGripperModelTest, SpeedRegisterLimitsTheOpeningRate) {
  EXPECT_NEAR(MeasuredRate(0, 0, 0.0, 0.5), 0.020, 1e-12);      // opening at 20 mm/s
  EXPECT_NEAR(MeasuredRate(0, 255, 0.0, 0.5), 0.150, 1e-12);    // opening at 150 mm/s
  EXPECT_NEAR(MeasuredRate(255, 0, 0.085, 0.5), 0.020, 1e-12);  // closing at 20 mm/s
  EXPECT_NEAR(MeasuredRate(255, 255, 0.085, 0.5), 0.150, 1e-12);
  EXPECT_NEAR(MeasuredRate(255, 128, 0.085, 0.5), 0.020 + 0.130 * 128.0 / 255.0, 1e-12);
}

TEST(RobotiqGripperModelTest, ReachesTheRequestedPositionExactly) {
  RobotiqGripperModel g;
  Plant p;
  g.Command(128, 255, 255, 0.0);
  int k = StepFor(g, p, 0, 20);
  EXPECT_EQ(g.status().g_obj, 0);  // moving
  EXPECT_FALSE(g.ObjectDetected());
  k = StepFor(g, p, k, 500);
  EXPECT_EQ(g.drive().target_opening, RobotiqTargetOpening(g.config(), 128));
  EXPECT_EQ(g.object_status(), GripperObjectStatus::kAtRequested);
  EXPECT_EQ(g.status().g_po, 128);
  EXPECT_EQ(g.status().g_pr, 128);
  EXPECT_FALSE(g.ObjectDetected());
}

TEST(RobotiqGripperModelTest, ClosingFullyWithoutAnObjectEndsAtRequested) {
  RobotiqGripperModel g;
  Plant p;  // fingers stop on each other at 0
  g.Command(255, 255, 100, 0.0);
  StepFor(g, p, 0, 1000);
  EXPECT_NEAR(g.drive().target_opening, RobotiqOpeningForRegister(g.config(), 255), 1e-15);
  EXPECT_DOUBLE_EQ(p.force, RobotiqForceForRegister(g.config(), 100));  // pads pressed together
  EXPECT_EQ(g.object_status(), GripperObjectStatus::kAtRequested);
  EXPECT_EQ(g.status().g_po, 230);
}

TEST(RobotiqGripperModelTest, ClosingOnAnObjectReportsStoppedWhileClosing) {
  RobotiqGripperModel g;
  Plant p;
  p.object = 0.030;  // [m]
  g.Command(255, 255, 100, 0.0);
  // the fingers reach the object after 8 ms + 55 / 150 s = 375 ms; before that they are moving
  int k = StepFor(g, p, 0, 350);
  EXPECT_EQ(g.status().g_obj, 0);
  k = StepFor(g, p, k, 200);
  EXPECT_EQ(g.object_status(), GripperObjectStatus::kStoppedClosing);
  EXPECT_TRUE(g.ObjectDetected());
  EXPECT_EQ(g.status().g_po, RobotiqPositionForOpening(g.config(), 0.030));
  EXPECT_DOUBLE_EQ(g.drive().max_force, RobotiqForceForRegister(g.config(), 100));
  EXPECT_DOUBLE_EQ(p.force, g.drive().max_force);  // squeezing at the force limit
  // and it stays detected while squeezing
  StepFor(g, p, k, 500);
  EXPECT_EQ(g.object_status(), GripperObjectStatus::kStoppedClosing);
}

TEST(RobotiqGripperModelTest, NoDetectionWhileTheForceIsBelowTheLimit) {
  RobotiqGripperModel g;
  Plant p;
  p.object = 0.030;
  p.k = 1e3;  // soft: 100 N needs 100 mm of error, more than the 39 mm the reference can run past
  g.Command(255, 255, 100, 0.0);
  StepFor(g, p, 0, 2000);
  EXPECT_LT(p.force, 90.0);
  EXPECT_EQ(g.status().g_obj, 0);
}

TEST(RobotiqGripperModelTest, OpeningAgainstAnObstacleReportsStoppedWhileOpening) {
  RobotiqGripperModel g;
  g.Reset(0.010);
  Plant p;
  p.opening = 0.010;
  p.wall = 0.040;
  g.Command(0, 255, 50, 0.0);
  StepFor(g, p, 0, 1000);
  EXPECT_EQ(g.object_status(), GripperObjectStatus::kStoppedOpening);
  EXPECT_TRUE(g.ObjectDetected());
}

TEST(RobotiqGripperModelTest, OpeningByUnitsAfterAFullGraspStartsFromTheFingers) {
  RobotiqGripperModel g;
  Plant p;
  p.object = 0.030;
  g.Command(255, 255, 255, 0.0);
  int k = StepFor(g, p, 0, 1000);  // the reference has run to the register-255 target, ~39 mm inside
  ASSERT_EQ(g.object_status(), GripperObjectStatus::kStoppedClosing);
  ASSERT_LT(g.drive().target_opening, 0.0);
  const std::uint8_t contact = g.status().g_po;

  const int n = 5;
  const auto request = static_cast<std::uint8_t>(contact - n);
  const double expected = RobotiqOpeningForRegister(g.config(), contact) + n * RobotiqOpeningPerUnit(g.config());
  EXPECT_NEAR(RobotiqTargetOpening(g.config(), request), expected, 1e-15);

  g.Command(request, 0, 255, k * kDt);  // slowest speed: 20 mm/s
  k = StepFor(g, p, k, 8);
  EXPECT_LT(g.drive().target_opening, 0.0);  // still the old request
  // in effect: the reference restarts at the fingers (0.030 m) instead of crawling back from inside
  k = StepFor(g, p, k, 1);
  EXPECT_NEAR(g.drive().target_opening, 0.030 + 0.020 * kDt, 1e-12);
  EXPECT_EQ(g.status().g_pr, request);
  // (expected - 0.030) / 20 mm/s is under 0.1 s
  k = StepFor(g, p, k, 100);
  EXPECT_NEAR(g.drive().target_opening, expected, 1e-15);
  EXPECT_EQ(g.object_status(), GripperObjectStatus::kAtRequested);
  EXPECT_EQ(g.status().g_po, request);
}

TEST(RobotiqGripperModelTest, ForceModeHoldsAGivenForce) {
  RobotiqGripperModel g;
  Plant p;
  p.object = 0.030;
  g.Command(0, 255, 255, 0.0);  // pending, then discarded
  g.CommandForce(12.5);
  EXPECT_TRUE(g.force_mode());
  EXPECT_EQ(g.pending_commands(), 0u);
  int k = StepFor(g, p, 0, 1);
  EXPECT_NEAR(g.drive().target_opening, RobotiqOpeningForRegister(g.config(), 255), 1e-15);
  EXPECT_DOUBLE_EQ(g.drive().max_force, 12.5);
  EXPECT_EQ(g.status().g_pr, 255);
  EXPECT_EQ(g.status().g_gto, 1);
  k = StepFor(g, p, k, 20);
  EXPECT_DOUBLE_EQ(p.force, 12.5);
  EXPECT_EQ(g.object_status(), GripperObjectStatus::kStoppedClosing);

  // a force beyond the register range is allowed; negative and NaN mean 0
  g.CommandForce(400.0);
  EXPECT_DOUBLE_EQ(g.Step(k * kDt, kDt, p.opening, p.force).max_force, 400.0);
  g.CommandForce(-1.0);
  EXPECT_EQ(g.Step(k * kDt, kDt, p.opening, p.force).max_force, 0.0);
  g.CommandForce(std::nan(""));
  EXPECT_EQ(g.Step(k * kDt, kDt, p.opening, p.force).max_force, 0.0);

  // a register write ends force mode once it takes effect
  g.Command(100, 255, 0, k * kDt);
  k = StepFor(g, p, k, 8);
  EXPECT_TRUE(g.force_mode());
  k = StepFor(g, p, k, 1);
  EXPECT_FALSE(g.force_mode());
  EXPECT_DOUBLE_EQ(g.drive().max_force, 20.0);
  EXPECT_EQ(g.status().g_pr, 100);
}

TEST(RobotiqGripperModelTest, WritesTakeEffectInOrder) {
  RobotiqGripperModel g;
  ASSERT_TRUE(g.Command(50, 255, 0, 0.000));
  ASSERT_TRUE(g.Command(60, 255, 0, 0.002));
  g.Step(0.008, kDt, 0.085, 0.0);
  EXPECT_EQ(g.status().g_pr, 50);
  g.Step(0.009, kDt, 0.085, 0.0);
  EXPECT_EQ(g.status().g_pr, 50);
  g.Step(0.010, kDt, 0.085, 0.0);
  EXPECT_EQ(g.status().g_pr, 60);
  // two writes due in the same step: the later one wins
  g.Command(70, 255, 0, 0.011);
  g.Command(80, 255, 0, 0.011);
  g.Step(0.019, kDt, 0.085, 0.0);
  EXPECT_EQ(g.status().g_pr, 80);
  // a full delay line refuses writes
  for (std::size_t i = 0; i < RobotiqGripperModel::kMaxPending; ++i) ASSERT_TRUE(g.Command(1, 1, 1, 0.02));
  EXPECT_FALSE(g.Command(1, 1, 1, 0.02));
  EXPECT_FALSE(g.Command(1, 1, 1, std::nan("")));
  g.Reset();
  EXPECT_EQ(g.pending_commands(), 0u);
}

TEST(RobotiqGripperModelTest, RejectsBadSettings) {
  RobotiqGripperConfig c;
  c.encoder_closed = 2.0;
  EXPECT_THROW(RobotiqGripperModel{c}, ConfigError);
  try {
    ValidateRobotiqGripperConfig(c, ErrorSite{"scene.yaml", 12, "gripper", "left"});
    FAIL();
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("scene.yaml:12"), std::string::npos) << what;
    EXPECT_NE(what.find("encoder_closed"), std::string::npos) << what;
  }
  c = RobotiqGripperConfig{};
  c.latency = -0.001;
  EXPECT_THROW(RobotiqGripperModel{c}, ConfigError);
  c = RobotiqGripperConfig{};
  c.max_speed = 0.01;  // below min_speed
  EXPECT_THROW(RobotiqGripperModel{c}, ConfigError);
  EXPECT_NO_THROW(ValidateRobotiqGripperConfig(RobotiqGripperConfig{}));
}

TEST(RobotiqGripperModelTest, IsDeterministic) {
  auto scenario = []() {
    RobotiqGripperModel g;
    Plant p;
    p.object = 0.042;
    std::vector<GripperDrive> log;
    std::vector<int> status;
    g.Command(255, 200, 180, 0.0);
    int k = 0;
    for (int i = 0; i < 6; ++i) {
      k = StepFor(g, p, k, 150, &log);
      status.push_back(g.status().g_obj * 1000 + g.status().g_po);
      g.Command(static_cast<std::uint8_t>(g.status().g_po - 3 * i), static_cast<std::uint8_t>(40 * i), 90,
                k * kDt);
    }
    return std::make_pair(log, status);
  };
  const auto a = scenario();
  const auto b = scenario();
  ASSERT_EQ(a.first.size(), b.first.size());
  for (std::size_t i = 0; i < a.first.size(); ++i) {
    ASSERT_EQ(a.first[i].target_opening, b.first[i].target_opening) << i;
    ASSERT_EQ(a.first[i].max_force, b.first[i].max_force) << i;
  }
  EXPECT_EQ(a.second, b.second);
}

}  // namespace
}  // namespace slip
