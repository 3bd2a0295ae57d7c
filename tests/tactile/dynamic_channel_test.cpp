// Dynamic channel: noise floor when stuck, vibration while slipping, transients of force changes.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include "engine/tactile/dynamic_channel.h"

namespace slip {
namespace {

constexpr double kDt = 0.001;  // [s] 1 kHz physics

PadContactInput Contact(double force, Eigen::Vector2d slip = Eigen::Vector2d::Zero(), double spin = 0.0) {
  PadContactInput in = PadContactInput::NoContact();
  in.gap.fill(0.0);
  in.normal_force = force;
  in.slip_velocity = slip;
  in.spin_velocity = spin;
  return in;
}

// rms of n samples of a constant input
double Rms(DynamicChannel& channel, GaussianSource& noise, const PadContactInput& in, int n) {
  double sum2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double d = channel.Step(in, noise);
    sum2 += d * d;
  }
  return std::sqrt(sum2 / n);
}

TEST(DynamicChannelTest, StuckContactReadsTheNoiseFloorOnly) {
  const DynamicSettings s;
  DynamicChannel channel(s, kDt);
  GaussianSource noise(1);
  // constant 20 N from the first sample on: no start-up transient
  const PadContactInput stuck = Contact(20.0);
  int worst = 0;
  double sum2 = 0.0;
  for (int i = 0; i < 1000; ++i) {
    const int d = channel.Step(stuck, noise);
    worst = std::max(worst, std::abs(d));
    sum2 += 1.0 * d * d;
  }
  EXPECT_NEAR(std::sqrt(sum2 / 1000), s.noise_sigma, 0.5);
  EXPECT_LE(worst, 6.0 * s.noise_sigma);
}

TEST(DynamicChannelTest, SlipAndSpinRaiseTheSignalFarAboveStuck) {
  const DynamicSettings s;
  GaussianSource noise(2);
  DynamicChannel stuck(s, kDt), sliding(s, kDt), spinning(s, kDt);
  const double rms_stuck = Rms(stuck, noise, Contact(20.0), 2000);
  const double rms_slip = Rms(sliding, noise, Contact(20.0, Eigen::Vector2d(0.03, -0.04)), 2000);  // 0.05 m/s
  const double rms_spin = Rms(spinning, noise, Contact(20.0, Eigen::Vector2d::Zero(), 2.0), 2000);  // 2 rad/s
  EXPECT_GT(rms_slip / rms_stuck, 10.0);
  EXPECT_GT(rms_spin / rms_stuck, 10.0);
  // rms follows slip_gain * speed (texture is unit rms)
  EXPECT_NEAR(rms_slip, s.slip_gain * 0.05, 0.1 * s.slip_gain * 0.05);
  EXPECT_NEAR(rms_spin, s.slip_gain * 2.0 * s.patch_radius, 0.1 * s.slip_gain * 2.0 * s.patch_radius);
}

TEST(DynamicChannelTest, SlipWithoutForceIsSilent) {
  const DynamicSettings s;
  DynamicChannel channel(s, kDt);
  GaussianSource noise(3);
  EXPECT_LT(Rms(channel, noise, Contact(0.0, Eigen::Vector2d(0.05, 0.0), 2.0), 1000), 1.5 * s.noise_sigma);
}

TEST(DynamicChannelTest, ForceStepGivesASignedDecayingTransient) {
  DynamicSettings s;
  s.noise_sigma = 0.0;
  DynamicChannel channel(s, kDt);
  GaussianSource noise(4);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(channel.Step(Contact(10.0), noise), 0);

  // press 10 -> 20 N: jump of force_gain * pole * 10 N, then exp(-2 pi f_c t)
  const double pole = std::exp(-2.0 * M_PI * s.force_highpass_hz * kDt);
  const int first = channel.Step(Contact(20.0), noise);
  EXPECT_NEAR(first, s.force_gain * pole * 10.0, 1.0);
  double previous = channel.value();
  for (int i = 1; i < 100; ++i) {
    channel.Step(Contact(20.0), noise);
    EXPECT_LT(channel.value(), previous);
    EXPECT_GT(channel.value(), 0.0);
    previous = channel.value();
  }
  EXPECT_LT(previous, 0.01 * first);  // 100 ms = 6.3 time constants

  // release to 0 N: the transient is negative
  EXPECT_LT(channel.Step(Contact(0.0), noise), -1000);
}

TEST(DynamicChannelTest, TextureIsUnitRmsAndBandLimited) {
  DynamicSettings s;
  s.noise_sigma = 0.0;
  s.force_gain = 0.0;
  s.slip_gain = 1.0;  // value() = texture at 1 m/s
  DynamicChannel channel(s, kDt);
  GaussianSource noise(5);
  const PadContactInput slip = Contact(5.0, Eigen::Vector2d(1.0, 0.0));
  const int segments = 20, n = 1000;  // 1 s segments: 1 Hz bins
  double low = 0.0, band = 0.0, sum2 = 0.0;
  std::vector<double> x(n);
  for (int seg = 0; seg < segments; ++seg) {
    for (double& v : x) {
      channel.Step(slip, noise);
      v = channel.value();
      sum2 += v * v;
    }
    // mean power per bin below the band (2..8 Hz) and inside it (120..180 Hz)
    for (int k = 2; k <= 180; ++k) {
      if (k > 8 && k < 120) continue;
      std::complex<double> acc = 0.0;
      for (int i = 0; i < n; ++i) acc += x[i] * std::polar(1.0, -2.0 * M_PI * k * i / n);
      (k <= 8 ? low : band) += std::norm(acc) / (k <= 8 ? 7.0 : 61.0);
    }
  }
  EXPECT_NEAR(std::sqrt(sum2 / (segments * n)), 1.0, 0.05);
  EXPECT_GT(band / low, 10.0);
}

TEST(DynamicChannelTest, SamplesRoundAndSaturateToInt16) {
  EXPECT_EQ(SaturateInt16(1.5), 2);
  EXPECT_EQ(SaturateInt16(-1.5), -1);
  EXPECT_EQ(SaturateInt16(-2.6), -3);
  EXPECT_EQ(SaturateInt16(40000.0), 32767);
  EXPECT_EQ(SaturateInt16(-40000.0), -32768);
  EXPECT_EQ(SaturateInt16(std::nan("")), 0);
  DynamicChannel channel(DynamicSettings{}, kDt);
  GaussianSource noise(6);
  channel.Step(Contact(0.0), noise);
  EXPECT_EQ(channel.Step(Contact(235.0), noise), 32767);  // 200 counts/N * 220 N
}

}  // namespace
}  // namespace slip
