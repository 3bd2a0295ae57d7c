// DPM inference for control: one deterministic prediction (Push + Predict, dropout off), the 500-pass
// MC belief (LSTM trunk once, dropout head 500 times, Eigen), and naive LibTorch for comparison (500 full
// passes batched in train mode, and one eval pass). Weights: SLIP_DPM_MODEL=<model.pt> if set, else
// random weights of the default architecture (the latency depends on the sizes only).

#include <benchmark/benchmark.h>
#include <torch/torch.h>

#include <cstdlib>
#include <random>

#include "engine/dpm/dpm_weight_file.h"
#include "engine/dpm/dpm_predictor.h"
#include "engine/dpm/dpm_torch_net.h"

namespace slip {
namespace {

std::shared_ptr<const DpmModel> BenchModel() {
  static std::shared_ptr<const DpmModel> model = [] {
    if (const char* file = std::getenv("SLIP_DPM_MODEL")) return LoadDpmModel(file);
    torch::manual_seed(1);
    auto m = std::make_shared<DpmModel>();
    DpmNet net(m->architecture, m->features());
    ExportDpmWeights(net, *m);
    m->normalization.input_mean.assign(static_cast<size_t>(m->features()), 0.0);
    m->normalization.input_scale.assign(static_cast<size_t>(m->features()), 10.0);
    return std::shared_ptr<const DpmModel>(m);
  }();
  return model;
}

std::vector<TactileFrame> Frames() {
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, 10.0);
  std::vector<TactileFrame> frames(64);
  for (TactileFrame& f : frames) {
    for (uint16_t& s : f.s) s = static_cast<uint16_t>(1020 + n(rng));
    for (int16_t& d : f.d) d = static_cast<int16_t>(20 * n(rng));
  }
  return frames;
}

void Label(benchmark::State& state) {
  const DpmArchitecture& a = BenchModel()->architecture;
  state.SetLabel("lstm " + std::to_string(a.lstm_hidden) + ", dense " + std::to_string(a.dense1) + "/" +
                 std::to_string(a.dense2));
}

void BM_DpmPredict(benchmark::State& state) {
  DpmPredictor p(BenchModel());
  const auto frames = Frames();
  TactileFrame baseline;
  baseline.s.fill(1000);
  p.Reset(baseline);
  size_t i = 0;
  for (auto _ : state) {
    p.Push(frames[i++ % frames.size()]);
    benchmark::DoNotOptimize(p.Predict().data());
  }
  Label(state);
}
BENCHMARK(BM_DpmPredict)->Unit(benchmark::kMicrosecond);

void BM_DpmBelief(benchmark::State& state) {
  DpmPredictor p(BenchModel());
  const auto frames = Frames();
  TactileFrame baseline;
  baseline.s.fill(1000);
  p.Reset(baseline);
  const int passes = static_cast<int>(state.range(0));
  size_t i = 0;
  for (auto _ : state) {
    p.Push(frames[i % frames.size()]);
    benchmark::DoNotOptimize(p.Belief(passes, i++).sigma.data());
  }
  Label(state);
}
BENCHMARK(BM_DpmBelief)->Arg(500)->Unit(benchmark::kMicrosecond);

// the latency side of the size search: random weights of other sizes (hidden, dense1, dense2)
void BM_DpmBeliefSizes(benchmark::State& state) {
  torch::manual_seed(1);
  auto m = std::make_shared<DpmModel>();
  m->architecture.lstm_hidden = static_cast<int>(state.range(0));
  m->architecture.dense1 = static_cast<int>(state.range(1));
  m->architecture.dense2 = static_cast<int>(state.range(2));
  DpmNet net(m->architecture, m->features());
  ExportDpmWeights(net, *m);
  m->normalization.input_mean.assign(static_cast<size_t>(m->features()), 0.0);
  m->normalization.input_scale.assign(static_cast<size_t>(m->features()), 10.0);
  DpmPredictor p(m);
  const auto frames = Frames();
  p.Reset(TactileFrame{});
  const int passes = static_cast<int>(state.range(3));
  size_t i = 0;
  for (auto _ : state) {
    p.Push(frames[i % frames.size()]);
    if (passes > 0) {
      benchmark::DoNotOptimize(p.Belief(passes, i++).sigma.data());
    } else {
      benchmark::DoNotOptimize(p.Predict().data());
    }
  }
}
BENCHMARK(BM_DpmBeliefSizes)
    ->ArgNames({"hidden", "dense1", "dense2", "passes"})
    ->Args({32, 128, 64, 0})->Args({64, 128, 64, 0})->Args({32, 256, 128, 0})->Args({16, 64, 32, 0})
    ->Args({32, 128, 64, 500})->Args({64, 128, 64, 500})->Args({32, 256, 128, 500})->Args({16, 64, 32, 500})
    ->Args({32, 64, 32, 500})->Args({32, 128, 32, 500})
    ->Unit(benchmark::kMicrosecond);

// naive: the LibTorch module, dropout on, the window repeated 500 times in one batch
void BM_DpmNaiveTorchBelief(benchmark::State& state) {
  torch::set_num_threads(static_cast<int>(state.range(1)));
  DpmNet net = MakeDpmNet(*BenchModel());
  net->train();
  torch::NoGradGuard no_grad;
  const torch::Tensor x = torch::randn({1, kDpmWindow, BenchModel()->features()}).repeat({state.range(0), 1, 1});
  for (auto _ : state) {
    const torch::Tensor y = net->forward(x);
    benchmark::DoNotOptimize(y.std(0).data_ptr<float>());
  }
  Label(state);
}
BENCHMARK(BM_DpmNaiveTorchBelief)->Args({500, 1})->Args({500, 2})->Unit(benchmark::kMicrosecond);

void BM_DpmTorchPredict(benchmark::State& state) {
  torch::set_num_threads(1);
  DpmNet net = MakeDpmNet(*BenchModel());
  net->eval();
  torch::NoGradGuard no_grad;
  const torch::Tensor x = torch::randn({1, kDpmWindow, BenchModel()->features()});
  for (auto _ : state) benchmark::DoNotOptimize(net->forward(x).data_ptr<float>());
  Label(state);
}
BENCHMARK(BM_DpmTorchPredict)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace slip

BENCHMARK_MAIN();
