// Headless rendering of the slip scene (UR5 + 2F-85 + train_b part way through its slip) through
// EGL: one frame = collect the draw items, draw, read the pixels back. "fps" = frames per wall
// second. Args: width, height, MSAA samples (0 = none, `slipsim render`'s default). On a CPU-only
// machine this is Mesa's llvmpipe.

#include <benchmark/benchmark.h>

#include <filesystem>

#include "engine/render/rig_camera.h"
#include "engine/render/world_render_adapter.h"
#include "engine/sim/slip_rig.h"
#include "engine/sim/tool_rotation_drive.h"

namespace slip {
namespace {

// the rig part way through a free slip of train_b (grasp, open 9 units, slope, 1 s)
std::unique_ptr<SlipRig> SlippingRig() {
  SlipRigConfig config;
  config.object_urdf = ResolveObjectUrdf("train_b");
  auto rig = std::make_unique<SlipRig>(config);
  rig->HoldObject(true);
  rig->CommandGripper(255, 255, 255);
  for (int i = 0; i < 300; ++i) rig->Step();
  rig->HoldObject(false);
  for (int i = 0; i < 300; ++i) rig->Step();
  rig->CommandGripper(static_cast<uint8_t>(rig->gripper_status().g_po - 9), 0, 255);
  for (int i = 0; i < 300; ++i) rig->Step();
  ToolRotationDrive drive(*rig);
  drive.Command(10.0 * M_PI / 180.0);
  for (int i = 0; i < 1000; ++i) drive.Step();
  return rig;
}

RenderView ViewFor(const OrbitCamera& c, int w, int h) {
  RenderView v;
  v.width = w;
  v.height = h;
  v.view = c.ViewMatrix().cast<float>();
  v.projection = c.ProjectionMatrix(static_cast<double>(w) / h).cast<float>();
  v.eye = c.Eye().cast<float>();
  return v;
}

void BM_RenderSlipFrame(benchmark::State& state) {
  const int w = static_cast<int>(state.range(0)), h = static_cast<int>(state.range(1));
  const auto rig = SlippingRig();
  auto renderer = CreateHeadlessRenderer("egl", w, h, static_cast<int>(state.range(2)));
  const auto adapter = MakeRigRenderAdapter(*rig, *renderer);
  const RenderView view = ViewFor(RigCamera(*rig, "grasp"), w, h);
  std::vector<DrawItem> items;
  Image image;
  for (auto _ : state) {
    adapter->Collect(rig->world(), items);
    renderer->Draw(view, items);
    renderer->ReadPixels(image);
    benchmark::DoNotOptimize(image.rgba.data());
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["items"] = static_cast<double>(items.size());
  state.SetLabel(renderer->Describe());
}
BENCHMARK(BM_RenderSlipFrame)
    ->Args({1280, 720, 0})
    ->Args({1280, 720, 4})
    ->Args({640, 480, 0})
    ->Args({640, 480, 4})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// the same (1280x720, no MSAA) plus writing the frame as a PNG (zlib level 2, as `slipsim render` does)
void BM_RenderSlipFramePng(benchmark::State& state) {
  const auto rig = SlippingRig();
  auto renderer = CreateHeadlessRenderer("egl", 1280, 720, 0);
  const auto adapter = MakeRigRenderAdapter(*rig, *renderer);
  const RenderView view = ViewFor(RigCamera(*rig, "grasp"), 1280, 720);
  const std::string file = (std::filesystem::temp_directory_path() / "slip_bench_render.png").string();
  std::vector<DrawItem> items;
  Image image;
  for (auto _ : state) {
    adapter->Collect(rig->world(), items);
    renderer->Draw(view, items);
    renderer->ReadPixels(image);
    WritePng(image, file, 2);
  }
  std::filesystem::remove(file);
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderSlipFramePng)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace slip

BENCHMARK_MAIN();
