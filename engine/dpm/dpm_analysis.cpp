#include "engine/dpm/dpm_analysis.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include "engine/dpm/dpm_forward.h"

namespace slip {
namespace {

double Quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0.0;
  const double pos = q * static_cast<double>(sorted.size() - 1);
  const size_t i = static_cast<size_t>(std::floor(pos));
  const size_t j = std::min(i + 1, sorted.size() - 1);
  return sorted[i] + (pos - static_cast<double>(i)) * (sorted[j] - sorted[i]);
}

}  // namespace

DpmErrorStats DpmErrorStatistics(std::vector<double> e) {
  DpmErrorStats s;
  s.count = static_cast<int>(e.size());
  if (e.empty()) return s;
  std::sort(e.begin(), e.end());
  for (double v : e) {
    s.mae += std::abs(v);
    s.mean += v;
  }
  s.mae /= static_cast<double>(e.size());
  s.mean /= static_cast<double>(e.size());
  s.q05 = Quantile(e, 0.05);
  s.q25 = Quantile(e, 0.25);
  s.median = Quantile(e, 0.5);
  s.q75 = Quantile(e, 0.75);
  s.q95 = Quantile(e, 0.95);
  return s;
}

double PaperSigmaDeg(double target_deg) {
  static const std::map<int, double> kPaper{{20, 6.04},  {40, 2.76},  {60, 2.50},  {80, 2.40},
                                            {100, 3.85}, {120, 7.11}, {140, 8.27}, {160, 10.30}};
  const auto it = kPaper.find(static_cast<int>(std::lround(target_deg)));
  return it == kPaper.end() ? -1.0 : it->second;
}

DpmAnalysis AnalyzeDpm(const DpmModel& model, const DpmWindowSet& test, const DpmAnalysisConfig& c,
                       const std::function<void(int, int)>& progress) {
  if (test.input != model.input)
    throw std::invalid_argument(std::string("AnalyzeDpm: windows of input ") + DpmInputName(test.input) +
                                ", the model reads " + DpmInputName(model.input));
  if (test.truths.size() != test.size() * kDpmHorizon)
    throw std::invalid_argument("AnalyzeDpm: the windows were gathered without their true angles");
  const auto t0 = std::chrono::steady_clock::now();
  DpmAnalysis a;
  a.test_windows = static_cast<int>(test.size());
  a.passes = c.passes;
  std::vector<int> demos;
  for (const DpmSample& s : test.samples) demos.push_back(s.demo);
  std::sort(demos.begin(), demos.end());
  a.test_demos = static_cast<int>(std::unique(demos.begin(), demos.end()) - demos.begin());

  DpmForward forward(model, c.passes);
  Eigen::MatrixXf window(model.features(), kDpmWindow);
  std::array<double, kDpmHorizon> pred{};
  DpmBelief belief;
  const size_t n_targets = c.targets.size();
  std::vector<std::vector<double>> step19(n_targets), step19_mc(n_targets), all_steps(n_targets);
  std::vector<double> sigma_sum(n_targets, 0.0), covered(n_targets, 0.0);
  std::array<double, kDpmHorizon> abs_sum{}, abs_label{}, abs_mc{}, inside{};
  double inside_raw = 0.0;
  const double scale = model.interval_scale;
  a.interval_scale = scale;
  const auto near = [&](double angle, double target_rad) { return std::abs(angle - target_rad) <= c.target_halfwidth; };

  // every test window: deterministic prediction, then the MC belief (trunk once, head N times)
  for (size_t w = 0; w < test.size(); ++w) {
    DpmWindowInput(test, w, model.normalization, window.data());
    const double* truth = test.Truths(w);
    const double* label = test.Labels(w);
    forward.RunTrunk(window);
    forward.Deterministic(pred);
    forward.MonteCarlo(c.passes, c.seed + w, belief, 1.0);
    for (int k = 0; k < kDpmHorizon; ++k) {
      abs_sum[k] += std::abs(pred[k] - truth[k]);
      abs_label[k] += std::abs(pred[k] - label[k]);
      abs_mc[k] += std::abs(belief.mean[k] - truth[k]);
      inside_raw += truth[k] >= belief.lower95[k] && truth[k] <= belief.upper95[k];
      const double lo = belief.mean[k] - scale * (belief.mean[k] - belief.lower95[k]);
      const double hi = belief.mean[k] + scale * (belief.upper95[k] - belief.mean[k]);
      const bool in = truth[k] >= lo && truth[k] <= hi;
      inside[k] += in;
      for (size_t i = 0; i < n_targets; ++i) {
        if (!near(truth[k], c.targets[i] * M_PI / 180.0)) continue;
        all_steps[i].push_back(pred[k] - truth[k]);
        covered[i] += in;
      }
    }
    const int last = kDpmHorizon - 1;
    for (size_t i = 0; i < n_targets; ++i) {
      if (!near(truth[last], c.targets[i] * M_PI / 180.0)) continue;
      step19[i].push_back(pred[last] - truth[last]);
      step19_mc[i].push_back(belief.mean[last] - truth[last]);
      sigma_sum[i] += belief.sigma[last];
    }
    if (near(truth[last], c.fig5_target)) {
      ++a.fig5_windows;
      for (int p = 0; p < forward.last_passes(); ++p) a.fig5_errors.push_back(forward.samples()(last, p) - truth[last]);
    }
    if (progress) progress(static_cast<int>(w) + 1, static_cast<int>(test.size()));
  }

  // summaries
  const double n = std::max<double>(1.0, static_cast<double>(test.size()));
  double inside_all = 0.0;
  for (int k = 0; k < kDpmHorizon; ++k) {
    a.mae_per_step[k] = abs_sum[k] / n;
    a.mae_per_step_label[k] = abs_label[k] / n;
    a.mae_per_step_mc[k] = abs_mc[k] / n;
    a.coverage95_per_step[k] = inside[k] / n;
    inside_all += inside[k];
  }
  a.coverage95 = inside_all / (n * kDpmHorizon);
  a.coverage95_raw = inside_raw / (n * kDpmHorizon);
  for (size_t i = 0; i < n_targets; ++i) {
    DpmTargetRow row;
    row.target = c.targets[i] * M_PI / 180.0;
    row.windows = static_cast<int>(step19[i].size());
    row.sigma_step19 = row.windows > 0 ? sigma_sum[i] / row.windows : 0.0;
    row.coverage95 = all_steps[i].empty() ? 0.0 : covered[i] / static_cast<double>(all_steps[i].size());
    row.step19 = DpmErrorStatistics(step19[i]);
    row.step19_mc = DpmErrorStatistics(step19_mc[i]);
    row.all_steps = DpmErrorStatistics(all_steps[i]);
    a.targets.push_back(row);
  }
  a.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return a;
}

}  // namespace slip
