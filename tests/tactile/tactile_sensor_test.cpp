// The two-pad sensor: counts, no-contact frames, timing and zero-order hold, dynamic peak hold,
// determinism, bad input, and no allocation in Step.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <set>
#include <stdexcept>
#include <vector>

#include "engine/tactile/tactile_sensor.h"
#include "tests/tactile/cylinder_contact.h"
#include "tests/support/allocation_counter.h"

namespace slip {
namespace {

using testing::CylinderContact;

constexpr double kDt = 0.001;       // [s] 1 kHz physics
constexpr double kRadius = 0.016;   // [m]

double Time(int step) { return step * kDt; }

class TactileSensorTest : public ::testing::Test {
 protected:
  PadContactInput Cylinder(double force, double phi) const {
    return CylinderContact(settings_.layout, kRadius, phi, force);
  }
  // steps a sensor on from its step counter until the next frame, with the same inputs
  static const TactileFrame& NextFrame(TactileSensor& sensor, int& step, const PadContactInput& a,
                                       const PadContactInput& b) {
    for (int i = 0; i < 1000; ++i) {
      EXPECT_EQ(sensor.Step(Time(++step), a, b), TactileStatus::kOk);
      if (sensor.FrameReady()) return sensor.frame();
    }
    ADD_FAILURE() << "no frame";
    return sensor.frame();
  }
  double PadCountSum(const TactileFrame& f, const TactileSensor& sensor, int pad) const {
    double sum = 0.0;
    for (int i = 0; i < kTaxelsPerPad; ++i) {
      const int k = pad * kTaxelsPerPad + i;
      sum += f.s[k] - sensor.baselines()[k];
    }
    return sum;
  }
  TactileSettings settings_;
};

TEST_F(TactileSensorTest, ForcesSumToTheNormalForceAndCountsAreProportional) {
  TactileSettings quiet = settings_;
  quiet.counts.noise_sigma = 0.0;
  TactileSensor exact(quiet, 1);
  TactileSensor noisy(settings_, 1);
  int exact_step = 0, noisy_step = 0;
  for (double force : {1.0, 2.0, 5.0, 10.0, 20.0, 30.0, 40.0, 50.0}) {
    const PadContactInput pad0 = Cylinder(force, 0.3);
    const PadContactInput pad1 = Cylinder(0.5 * force, 2.0);
    const TactileFrame& f = NextFrame(exact, exact_step, pad0, pad1);
    for (int pad = 0; pad < 2; ++pad) {
      const double expected = pad == 0 ? force : 0.5 * force;
      double sum = 0.0;
      for (int i = 0; i < kTaxelsPerPad; ++i) sum += exact.taxel_forces()[pad * kTaxelsPerPad + i];
      EXPECT_NEAR(sum, expected, 1e-9);
      EXPECT_NEAR(PadCountSum(f, exact, pad), settings_.counts.gain * expected, 0.05 * settings_.counts.gain * expected)
          << expected << " N, pad " << pad;
    }
    // with the default noise: the mean over 400 frames
    double mean = 0.0;
    for (int i = 0; i < 400; ++i) mean += PadCountSum(NextFrame(noisy, noisy_step, pad0, pad1), noisy, 0) / 400.0;
    EXPECT_NEAR(mean, settings_.counts.gain * force, 0.05 * settings_.counts.gain * force) << force << " N";
  }
}

TEST_F(TactileSensorTest, NoContactGivesBaselinePlusNoiseOnly) {
  const double sigma = settings_.counts.noise_sigma;
  PadContactInput missed = PadContactInput::NoContact();
  missed.normal_force = 12.0;  // a force, but no ray hits the object
  const PadContactInput idle = PadContactInput::NoContact();
  TactileSensor sensor(settings_, 7), other(settings_, 8);
  int step = 0, other_step = 0;
  for (int frame = 0; frame < 10; ++frame) {
    const TactileFrame& f =
        frame < 5 ? NextFrame(sensor, step, idle, idle) : NextFrame(other, other_step, missed, missed);
    double mean = 0.0, var = 0.0;
    for (uint16_t v : f.s) mean += v / double(kFrameTaxels);
    for (uint16_t v : f.s) {
      var += (v - mean) * (v - mean) / (kFrameTaxels - 1);
      EXPECT_LE(std::abs(v - settings_.counts.baseline), 6.0 * sigma);
    }
    EXPECT_NEAR(mean, settings_.counts.baseline, 3.0 * sigma / std::sqrt(double(kFrameTaxels)));
    EXPECT_GT(std::sqrt(var), 0.5 * sigma);  // the noise is there
    EXPECT_LT(std::sqrt(var), 1.5 * sigma);
    for (int16_t d : f.d) EXPECT_LE(std::abs(d), 6.0 * settings_.dynamic.noise_sigma);
    for (double force : (frame < 5 ? sensor : other).taxel_forces()) EXPECT_EQ(force, 0.0);
  }
}

TEST_F(TactileSensorTest, FramesComeOnEveryMultipleOfTheFramePeriod) {
  TactileSensor sensor(settings_, 1);
  const PadContactInput idle = PadContactInput::NoContact();
  std::vector<double> times;
  for (int n = 0; n <= 1000; ++n) {  // t = 0 .. 1 s
    sensor.Step(Time(n), idle, idle);
    if (sensor.FrameReady()) times.push_back(sensor.frame().time);
  }
  ASSERT_EQ(times.size(), 101u);
  for (size_t k = 0; k < times.size(); ++k) EXPECT_DOUBLE_EQ(times[k], 0.01 * static_cast<double>(k));
  // starting off the grid: the first frame waits for the next multiple
  TactileSensor late(settings_, 1);
  late.Step(0.0034, idle, idle);
  EXPECT_FALSE(late.FrameReady());
  for (int n = 1; n <= 7; ++n) late.Step(0.0034 + n * kDt, idle, idle);
  EXPECT_TRUE(late.FrameReady());
  EXPECT_DOUBLE_EQ(late.frame().time, 0.0104);
}

TEST_F(TactileSensorTest, StaticArrayIsHeldBetweenRefreshes) {
  // the real sensor refreshes at 60 Hz; frames stay at 100 Hz
  for (double refresh : {60.0, 100.0}) {
    TactileSettings s = settings_;
    s.static_refresh_hz = refresh;
    TactileSensor sensor(s, 3);
    std::set<std::vector<uint16_t>> images;
    int frames = 0;
    for (int n = 1; n <= 1000; ++n) {
      const PadContactInput pad = Cylinder(5.0 + 0.02 * n, 0.0);  // ramp: each refresh differs
      sensor.Step(Time(n), pad, pad);
      if (!sensor.FrameReady()) continue;
      ++frames;
      images.insert(std::vector<uint16_t>(sensor.frame().s.begin(), sensor.frame().s.end()));
    }
    EXPECT_EQ(frames, 100);
    EXPECT_NEAR(double(images.size()), refresh, 1.0) << refresh << " Hz";
  }
}

TEST_F(TactileSensorTest, FrameCarriesTheLargestDynamicSampleOfItsWindow) {
  TactileSettings s = settings_;
  s.dynamic.noise_sigma = 0.0;
  TactileSensor sensor(s, 1);
  const PadContactInput idle = PadContactInput::NoContact();
  int16_t peak = 0;
  for (int n = 1; n <= 20; ++n) {
    const PadContactInput pad = Cylinder(n < 15 ? 10.0 : 20.0, 0.0);  // press at 15 ms
    sensor.Step(Time(n), pad, idle);
    if (n > 10 && std::abs(sensor.dynamic_sample()[0]) > std::abs(peak)) peak = sensor.dynamic_sample()[0];
    if (n == 10) {
      ASSERT_TRUE(sensor.FrameReady());
      EXPECT_EQ(sensor.frame().d[0], 0);
    }
  }
  ASSERT_TRUE(sensor.FrameReady());
  EXPECT_GT(peak, 1000);
  EXPECT_EQ(sensor.frame().d[0], peak);
  EXPECT_EQ(sensor.frame().d[1], 0);
}

TEST_F(TactileSensorTest, SameSeedSameFramesOtherSeedOtherNoise) {
  TactileSensor a(settings_, 42), b(settings_, 42), c(settings_, 43);
  auto run = [&](TactileSensor& sensor) {
    std::vector<TactileFrame> frames;
    for (int n = 1; n <= 500; ++n) {
      const double t = Time(n);
      PadContactInput pad0 = Cylinder(10.0 + 5.0 * std::sin(8.0 * t), 0.5 * t);
      pad0.slip_velocity = {0.02, 0.0};
      pad0.spin_velocity = 1.0;
      const PadContactInput pad1 = Cylinder(10.0, -0.5 * t);
      sensor.Step(t, pad0, pad1);
      if (sensor.FrameReady()) frames.push_back(sensor.frame());
    }
    return frames;
  };
  const auto fa = run(a), fb = run(b), fc = run(c);
  ASSERT_EQ(fa.size(), 50u);
  ASSERT_EQ(fb.size(), 50u);
  bool other = false;
  for (size_t k = 0; k < fa.size(); ++k) {
    EXPECT_EQ(fa[k].time, fb[k].time);
    EXPECT_EQ(fa[k].s, fb[k].s);
    EXPECT_EQ(fa[k].d, fb[k].d);
    other = other || fa[k].s != fc[k].s || fa[k].d != fc[k].d;
  }
  EXPECT_TRUE(other);
  // reset replays the same stream
  a.Reset(42);
  const auto again = run(a);
  for (size_t k = 0; k < fa.size(); ++k) EXPECT_EQ(again[k].s, fa[k].s);
}

TEST_F(TactileSensorTest, BadInputIsReportedAndReadAsUntouched) {
  TactileSensor sensor(settings_, 1);
  PadContactInput bad = Cylinder(10.0, 0.0);
  bad.normal_force = std::nan("");
  const PadContactInput good = Cylinder(10.0, 0.0);
  EXPECT_EQ(sensor.Step(0.0, bad, good), TactileStatus::kBadInput);
  for (int i = 0; i < kTaxelsPerPad; ++i) EXPECT_EQ(sensor.taxel_forces()[i], 0.0);
  EXPECT_GT(sensor.taxel_forces()[kTaxelsPerPad + 13], 0.0);
  bad = good;
  bad.gap[5] = -std::numeric_limits<double>::infinity();
  EXPECT_EQ(sensor.Step(0.001, good, bad), TactileStatus::kBadInput);
  bad = good;
  bad.slip_velocity.x() = std::numeric_limits<double>::infinity();
  EXPECT_EQ(sensor.Step(0.002, bad, good), TactileStatus::kBadInput);
  // time must advance; the step rate should match input_rate_hz
  EXPECT_EQ(sensor.Step(0.002, good, good), TactileStatus::kTimeNotIncreasing);
  EXPECT_EQ(sensor.Step(0.003, good, good), TactileStatus::kOk);
  EXPECT_EQ(sensor.Step(0.005, good, good), TactileStatus::kRateMismatch);
}

TEST_F(TactileSensorTest, CountsSaturateAtTheAdcLimit) {
  TactileSettings s = settings_;
  s.counts.gain = 1e5;  // [counts/N]
  TactileSensor sensor(s, 1);
  int step = 0;
  const TactileFrame& f = NextFrame(sensor, step, Cylinder(50.0, 0.0), PadContactInput::NoContact());
  int saturated = 0;
  for (int i = 0; i < kTaxelsPerPad; ++i) saturated += f.s[i] == 65535 ? 1 : 0;
  EXPECT_GT(saturated, 4);
}

TEST_F(TactileSensorTest, BaselineSpreadIsFixedPerTaxel) {
  TactileSettings s = settings_;
  s.counts.baseline_spread = 40.0;
  TactileSensor sensor(s, 9);
  double var = 0.0;
  for (double b : sensor.baselines()) var += (b - s.counts.baseline) * (b - s.counts.baseline) / kFrameTaxels;
  EXPECT_NEAR(std::sqrt(var), 40.0, 15.0);
  int step = 0;
  const TactileFrame& f = NextFrame(sensor, step, PadContactInput::NoContact(), PadContactInput::NoContact());
  for (int k = 0; k < kFrameTaxels; ++k) EXPECT_NEAR(f.s[k], sensor.baselines()[k], 6.0 * s.counts.noise_sigma);
}

TEST_F(TactileSensorTest, RejectsSettingsOutOfRange) {
  TactileSettings s = settings_;
  s.frame_rate_hz = 2000.0;  // above the input rate
  EXPECT_THROW(TactileSensor(s, 0), std::invalid_argument);
  s = settings_;
  s.elastomer.spread_kernel[4] = 0.0;
  EXPECT_THROW(TactileSensor(s, 0), std::invalid_argument);
}

TEST_F(TactileSensorTest, StepDoesNotAllocate) {
  TactileSensor sensor(settings_, 1);
  PadContactInput pad0 = Cylinder(20.0, 0.4);
  pad0.slip_velocity = {0.05, 0.0};
  const PadContactInput pad1 = PadContactInput::NoContact();
  sensor.Step(0.0, pad0, pad1);
  const long before = testing_support::Allocations();
  for (int n = 1; n <= 1000; ++n) sensor.Step(Time(n), pad0, pad1);
  EXPECT_EQ(testing_support::Allocations(), before);
}

}  // namespace
}  // namespace slip
