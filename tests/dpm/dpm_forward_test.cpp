#include "engine/dpm/dpm_forward.h"

#include <gtest/gtest.h>

#include "engine/dpm/dpm_torch_net.h"
#include "tests/dpm/dpm_test_data.h"

namespace slip {
namespace {

Eigen::MatrixXf RandomWindow(uint64_t seed) {
  std::srand(static_cast<unsigned>(seed));
  return Eigen::MatrixXf::Random(kDpmMaxFeatures, kDpmWindow) * 2.0f;
}

// the same window through LibTorch: [1, T, F] from the Eigen [F, T] (column = frame)
torch::Tensor TorchInput(const Eigen::MatrixXf& w) {
  torch::Tensor x = torch::empty({1, kDpmWindow, kDpmMaxFeatures});
  for (int t = 0; t < kDpmWindow; ++t)
    for (int f = 0; f < kDpmMaxFeatures; ++f) x[0][t][f] = w(f, t);
  return x;
}

TEST(DpmForward, EigenEqualsLibTorch) {
  DpmArchitecture arch;
  arch.lstm_hidden = 24;
  arch.dense1 = 40;
  arch.dense2 = 16;
  const DpmModel model = testing::RandomModel(arch);
  DpmNet net = MakeDpmNet(model);
  net->eval();
  DpmForward forward(model, 8);
  for (uint64_t seed : {1, 2, 3}) {
    const Eigen::MatrixXf w = RandomWindow(seed);
    torch::NoGradGuard no_grad;
    const torch::Tensor y = net->forward(TorchInput(w));
    forward.RunTrunk(w);
    std::array<double, kDpmHorizon> angles{};
    forward.Deterministic(angles);
    for (int k = 0; k < kDpmHorizon; ++k) {
      const double expected = model.normalization.target_mean + model.normalization.target_scale * y[0][k].item<double>();
      EXPECT_NEAR(angles[k], expected, 1e-5) << "step " << k;
    }
  }
}

TEST(DpmForward, ExportAndImportKeepTheWeights) {
  const DpmModel model = testing::RandomModel(DpmArchitecture{});
  DpmNet net = MakeDpmNet(model);
  DpmModel back = model;
  ExportDpmWeights(net, back);
  for (int l = 0; l < 2; ++l) {
    EXPECT_TRUE(back.lstm[l].w_ih.isApprox(model.lstm[l].w_ih));
    EXPECT_TRUE(back.lstm[l].b.isApprox(model.lstm[l].b));
  }
  EXPECT_TRUE(back.dense[2].w.isApprox(model.dense[2].w));
}

TEST(DpmForward, BeliefWithoutDropoutIsTheDeterministicPrediction) {
  DpmArchitecture arch;
  arch.dropout = 0.0;
  const DpmModel model = testing::RandomModel(arch);
  DpmForward forward(model, 100);
  forward.RunTrunk(RandomWindow(4));
  std::array<double, kDpmHorizon> det{};
  forward.Deterministic(det);
  DpmBelief b;
  forward.MonteCarlo(100, 9, b);
  for (int k = 0; k < kDpmHorizon; ++k) {
    EXPECT_NEAR(b.mean[k], det[k], 1e-5);
    EXPECT_NEAR(b.sigma[k], 0.0, 1e-5);
    EXPECT_NEAR(b.lower95[k], det[k], 1e-5);
    EXPECT_NEAR(b.upper95[k], det[k], 1e-5);
  }
}

TEST(DpmForward, BeliefIsSeededAndSpreadByDropout) {
  const DpmModel model = testing::RandomModel(DpmArchitecture{});
  DpmForward forward(model, 500);
  forward.RunTrunk(RandomWindow(5));
  DpmBelief a, b, c;
  forward.MonteCarlo(500, 1, a);
  forward.MonteCarlo(500, 1, b);
  forward.MonteCarlo(500, 2, c);
  EXPECT_EQ(a.mean, b.mean);
  EXPECT_EQ(a.sigma, b.sigma);
  EXPECT_NE(a.mean, c.mean);
  for (int k = 0; k < kDpmHorizon; ++k) {
    EXPECT_GT(a.sigma[k], 0.0);
    EXPECT_LT(a.lower95[k], a.mean[k]);
    EXPECT_GT(a.upper95[k], a.mean[k]);
  }
  EXPECT_EQ(forward.last_passes(), 500);
  EXPECT_EQ(forward.samples().cols(), 500);
}

TEST(DpmForward, McPassesMatchLibTorchDropoutStatistics) {
  // LibTorch in train mode (dropout on) over many passes: same mean and sigma as the Eigen head
  const DpmModel model = testing::RandomModel(DpmArchitecture{});
  DpmNet net = MakeDpmNet(model);
  net->train();
  const Eigen::MatrixXf w = RandomWindow(6);
  torch::NoGradGuard no_grad;
  torch::manual_seed(1);
  const torch::Tensor y = net->forward(TorchInput(w).repeat({4000, 1, 1})) * model.normalization.target_scale +
                          model.normalization.target_mean;
  DpmForward forward(model, 1000);
  forward.RunTrunk(w);
  DpmBelief b;
  forward.MonteCarlo(1000, 3, b);
  for (int k : {0, 19}) {
    const double mean = y.select(1, k).mean().item<double>(), sigma = y.select(1, k).std(false).item<double>();
    EXPECT_NEAR(b.mean[k], mean, 0.1 * sigma + 1e-4);
    EXPECT_NEAR(b.sigma[k], sigma, 0.1 * sigma + 1e-4);
  }
}

}  // namespace
}  // namespace slip
