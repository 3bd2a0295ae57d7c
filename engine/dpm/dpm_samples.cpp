#include "engine/dpm/dpm_samples.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

namespace slip {

std::vector<DpmSample> DpmAllWindows(const DpmDataset& dataset) {
  std::vector<DpmSample> out;
  for (int d = 0; d < static_cast<int>(dataset.demos.size()); ++d) {
    const int n = dataset.demos[d].frames();
    for (int t = kDpmWindow - 1; t <= n - kDpmHorizon; ++t) out.push_back({d, t});
  }
  return out;
}

std::vector<DpmSample> DpmBalance(const DpmDataset& dataset, const std::vector<DpmSample>& samples,
                                  const DpmBalanceConfig& c, uint64_t seed) {
  // bin by the label at t, shuffle each bin with the seed, keep the first cap_per_bin
  std::map<int, std::vector<DpmSample>> bins;
  for (const DpmSample& s : samples) {
    const double a = dataset.demos[s.demo].label_angle[s.t];
    if (!(a >= c.min_angle && a < c.max_angle)) continue;
    bins[static_cast<int>(std::floor(a / c.bin_width))].push_back(s);
  }
  std::mt19937_64 rng(seed);
  std::vector<DpmSample> out;
  for (auto& [bin, list] : bins) {
    if (static_cast<int>(list.size()) > c.cap_per_bin) {
      std::shuffle(list.begin(), list.end(), rng);
      list.resize(c.cap_per_bin);
    }
    out.insert(out.end(), list.begin(), list.end());
  }
  std::sort(out.begin(), out.end(), [](const DpmSample& a, const DpmSample& b) {
    return a.demo != b.demo ? a.demo < b.demo : a.t < b.t;
  });
  return out;
}

DpmSplit DpmSplitByDemo(const DpmDataset& dataset, const std::vector<DpmSample>& samples,
                        const DpmSplitConfig& c, uint64_t seed) {
  // demos grouped by object (in order of appearance), each group shuffled and cut 70/20/10
  std::vector<std::string> objects;
  std::map<std::string, std::vector<int>> by_object;
  for (int d = 0; d < static_cast<int>(dataset.demos.size()); ++d) {
    const std::string& o = dataset.demos[d].object;
    if (!by_object.count(o)) objects.push_back(o);
    by_object[o].push_back(d);
  }
  std::mt19937_64 rng(seed);
  DpmSplit split;
  std::vector<int> which(dataset.demos.size(), 0);
  for (const std::string& o : objects) {
    std::vector<int>& list = by_object[o];
    std::shuffle(list.begin(), list.end(), rng);
    const int n = static_cast<int>(list.size());
    const int n_train = static_cast<int>(std::lround(c.train * n));
    const int n_val = std::min(n - n_train, static_cast<int>(std::lround(c.validation * n)));
    for (int k = 0; k < n; ++k) which[list[k]] = k < n_train ? 0 : (k < n_train + n_val ? 1 : 2);
  }
  for (int d = 0; d < static_cast<int>(which.size()); ++d)
    (which[d] == 0 ? split.train_demos : which[d] == 1 ? split.validation_demos : split.test_demos).push_back(d);
  for (const DpmSample& s : samples)
    (which[s.demo] == 0 ? split.train : which[s.demo] == 1 ? split.validation : split.test).push_back(s);
  return split;
}

DpmFeatureTable::DpmFeatureTable(const DpmDataset& dataset) {
  features_.resize(dataset.demos.size());
  for (size_t d = 0; d < dataset.demos.size(); ++d) {
    const DpmDemonstration& demo = dataset.demos[d];
    const TactileFrame baseline = demo.BaselineFrame();
    features_[d].resize(static_cast<size_t>(demo.frames()) * kDpmFeatures);
    for (int t = 0; t < demo.frames(); ++t)
      DpmFrameFeatures(demo.Frame(t), baseline, &features_[d][static_cast<size_t>(t) * kDpmFeatures]);
  }
}

DpmNormalization DpmComputeNormalization(const DpmDataset& dataset, const DpmFeatureTable& features,
                                         const std::vector<DpmSample>& train) {
  // means and variances over every input frame and every target of the training examples
  std::array<double, kDpmFeatures> sum{}, sum2{};
  double tsum = 0.0, tsum2 = 0.0;
  size_t frames = 0, targets = 0;
  for (const DpmSample& s : train) {
    for (int t = s.t - kDpmWindow + 1; t <= s.t; ++t) {
      const float* f = features.Frame(s.demo, t);
      for (int i = 0; i < kDpmFeatures; ++i) {
        sum[i] += f[i];
        sum2[i] += static_cast<double>(f[i]) * f[i];
      }
      ++frames;
    }
    for (int k = 0; k < kDpmHorizon; ++k) {
      const double a = dataset.demos[s.demo].label_angle[s.t + k];
      tsum += a;
      tsum2 += a * a;
      ++targets;
    }
  }
  DpmNormalization n;
  const double nf = static_cast<double>(std::max<size_t>(frames, 1));
  const double nt = static_cast<double>(std::max<size_t>(targets, 1));
  for (int i = 0; i < kDpmFeatures; ++i) {
    n.input_mean[i] = sum[i] / nf;
    n.input_scale[i] = std::max(1.0, std::sqrt(std::max(0.0, sum2[i] / nf - n.input_mean[i] * n.input_mean[i])));
  }
  n.target_mean = tsum / nt;
  n.target_scale = std::max(1e-3, std::sqrt(std::max(0.0, tsum2 / nt - n.target_mean * n.target_mean)));
  return n;
}

void DpmWindowInput(const DpmFeatureTable& features, const DpmSample& s, const DpmNormalization& n, float* out) {
  for (int k = 0; k < kDpmWindow; ++k) {
    const float* f = features.Frame(s.demo, s.t - kDpmWindow + 1 + k);
    for (int i = 0; i < kDpmFeatures; ++i)
      out[k * kDpmFeatures + i] = static_cast<float>((f[i] - n.input_mean[i]) / n.input_scale[i]);
  }
}

void DpmWindowTargets(const DpmDataset& dataset, const DpmSample& s, bool true_angle, double* out) {
  const DpmDemonstration& d = dataset.demos[s.demo];
  const std::vector<double>& a = true_angle ? d.true_angle : d.label_angle;
  for (int k = 0; k < kDpmHorizon; ++k) out[k] = a[s.t + k];
}

DpmPreparedData PrepareDpmData(const DpmDataset& dataset, const DpmDataConfig& c) {
  DpmPreparedData d;
  const std::vector<DpmSample> all = DpmAllWindows(dataset);
  d.windows = static_cast<int>(all.size());
  d.balanced = DpmBalance(dataset, all, c.balance, c.seed);
  d.split = DpmSplitByDemo(dataset, d.balanced, c.split, c.seed ^ 0x5bd1e995ULL);
  return d;
}

}  // namespace slip
