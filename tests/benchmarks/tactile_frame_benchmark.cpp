// Cost of the tactile fingertips. BM_TactileFrame is one 10 ms frame of both pads at 1 kHz physics: the
// 10 Steps that make it (20 dynamic samples, one static refresh of 2 x 28 taxels, the frame). Target:
// 20 us or less per frame. The inputs: a 16 mm cylinder at 40 N, slipping, on both pads.

#include <benchmark/benchmark.h>

#include <cmath>

#include "engine/tactile/tactile_sensor.h"
#include "engine/tactile/taxel_forces.h"

namespace slip {
namespace {

constexpr double kDt = 0.001;  // [s]

PadContactInput SlippingCylinder(const TaxelLayout& layout, double phi) {
  PadContactInput in = PadContactInput::NoContact();
  const double radius = 0.016;  // [m]
  const Eigen::Vector2d lateral(-std::sin(phi), std::cos(phi));
  for (int i = 0; i < kTaxelsPerPad; ++i) {
    const double u = lateral.dot(layout.centre[i]);
    if (std::abs(u) < radius) in.gap[i] = radius - std::sqrt(radius * radius - u * u);
  }
  in.normal_force = 40.0;
  in.slip_velocity = {0.03, 0.04};
  in.spin_velocity = 2.0;
  return in;
}

void BM_TactileFrame(benchmark::State& state) {
  const TactileSettings settings;
  TactileSensor sensor(settings, 1);
  const PadContactInput pad0 = SlippingCylinder(settings.layout, 0.4);
  const PadContactInput pad1 = SlippingCylinder(settings.layout, -0.4);
  long step = 0;
  int frames = 0;
  for (auto _ : state) {
    for (int i = 0; i < 10; ++i) {
      sensor.Step(static_cast<double>(++step) * kDt, pad0, pad1);
      frames += sensor.FrameReady() ? 1 : 0;
    }
    benchmark::DoNotOptimize(sensor.frame());
  }
  state.counters["frames_per_iteration"] = static_cast<double>(frames) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_TactileFrame)->Unit(benchmark::kMicrosecond);

// one physics step of both pads without a static refresh (the dynamic channels only)
void BM_TactileDynamicStep(benchmark::State& state) {
  TactileSettings settings;
  settings.static_refresh_hz = 1e-3;  // effectively never after the first step
  settings.frame_rate_hz = 1e-3;
  TactileSensor sensor(settings, 1);
  const PadContactInput pad0 = SlippingCylinder(settings.layout, 0.4);
  long step = 0;
  for (auto _ : state) {
    sensor.Step(static_cast<double>(++step) * kDt, pad0, pad0);
    benchmark::DoNotOptimize(sensor.dynamic_sample());
  }
}
BENCHMARK(BM_TactileDynamicStep)->Unit(benchmark::kNanosecond);

// the noise-free taxel forces of one pad (the geometric core of a static refresh)
void BM_TaxelForcesOnePad(benchmark::State& state) {
  const TactileSettings settings;
  const PadContactInput pad = SlippingCylinder(settings.layout, 0.4);
  std::array<double, kTaxelsPerPad> force;
  for (auto _ : state) {
    ComputeTaxelForces(settings.layout, settings.elastomer, pad, force);
    benchmark::DoNotOptimize(force);
  }
}
BENCHMARK(BM_TaxelForcesOnePad)->Unit(benchmark::kNanosecond);

}  // namespace
}  // namespace slip

BENCHMARK_MAIN();
