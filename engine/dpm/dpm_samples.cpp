#include "engine/dpm/dpm_samples.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <map>
#include <numeric>
#include <random>

#include "engine/core/config_error.h"
#include "engine/dpm/dpm_window_set.h"

namespace slip {

namespace {

// Balancing without holding the candidates: pass 1 counts each bin, then each full bin's positions are
// shuffled exactly as a list of its samples would be (std::shuffle draws depend only on the length), and
// pass 2 keeps the samples at the chosen positions. `for_each(f)` calls f(sample, label at t) in order.
template <typename ForEach>
std::vector<DpmSample> BalanceImpl(const ForEach& for_each, const DpmBalanceConfig& c, uint64_t seed) {
  struct Bin {
    size_t count = 0;              // candidates in the bin
    size_t seen = 0;               // pass 2: candidates met so far
    bool all = true;               // at most cap_per_bin: every one is kept
    std::vector<uint32_t> kept;    // otherwise the kept positions, ascending
    size_t next = 0;               // pass 2: the next entry of kept
  };
  const auto bin_of = [&](double a) { return static_cast<int>(std::floor(a / c.bin_width)); };
  const auto inside = [&](double a) { return a >= c.min_angle && a < c.max_angle; };
  std::map<int, Bin> bins;
  for_each([&](const DpmSample&, double a) {
    if (inside(a)) ++bins[bin_of(a)].count;
  });
  std::mt19937_64 rng(seed);
  size_t total = 0;
  for (auto& [key, bin] : bins) {
    if (static_cast<int64_t>(bin.count) > c.cap_per_bin) {
      if (bin.count > std::numeric_limits<uint32_t>::max())
        throw ConfigError(fmt::format("dataset: {} examples in one balancing bin, more than 2^32", bin.count));
      std::vector<uint32_t> positions(bin.count);
      std::iota(positions.begin(), positions.end(), 0u);
      std::shuffle(positions.begin(), positions.end(), rng);
      positions.resize(static_cast<size_t>(std::max(0, c.cap_per_bin)));
      std::sort(positions.begin(), positions.end());
      bin.kept = std::move(positions);
      bin.all = false;
      total += bin.kept.size();
    } else {
      total += bin.count;
    }
  }
  std::vector<DpmSample> out;
  out.reserve(total);
  for_each([&](const DpmSample& s, double a) {
    if (!inside(a)) return;
    Bin& bin = bins[bin_of(a)];
    const size_t position = bin.seen++;
    if (bin.all) {
      out.push_back(s);
    } else if (bin.next < bin.kept.size() && bin.kept[bin.next] == position) {
      ++bin.next;
      out.push_back(s);
    }
  });
  std::stable_sort(out.begin(), out.end(), [](const DpmSample& a, const DpmSample& b) {
    return a.demo != b.demo ? a.demo < b.demo : a.t < b.t;
  });
  return out;
}

// `object(d)` for d = 0..demos-1
template <typename ObjectOf>
DpmSplit SplitImpl(int demos, const ObjectOf& object, const std::vector<DpmSample>& samples, const DpmSplitConfig& c,
                   uint64_t seed) {
  // demos grouped by object (in order of appearance), each group shuffled and cut 70/20/10
  std::vector<std::string> objects;
  std::map<std::string, std::vector<int>> by_object;
  for (int d = 0; d < demos; ++d) {
    const std::string& o = object(d);
    if (!by_object.count(o)) objects.push_back(o);
    by_object[o].push_back(d);
  }
  std::mt19937_64 rng(seed);
  DpmSplit split;
  std::vector<int> which(static_cast<size_t>(demos), 0);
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

}  // namespace

std::vector<DpmSample> DpmAllWindows(const DpmDataset& dataset) {
  std::vector<DpmSample> out;
  for (int d = 0; d < static_cast<int>(dataset.demos.size()); ++d) {
    const int n = dataset.demos[d].frames();
    for (int t = kDpmWindow - 1; t <= n - kDpmHorizon; ++t) out.push_back({d, t});
  }
  return out;
}

int64_t DpmCountWindows(const DpmDatasetIndex& index) {
  int64_t count = 0;
  for (const DpmDemoIndex& d : index.demos) count += std::max(0, d.frames() - kDpmHorizon - kDpmWindow + 2);
  return count;
}

std::vector<DpmSample> DpmBalance(const DpmDataset& dataset, const std::vector<DpmSample>& samples,
                                  const DpmBalanceConfig& c, uint64_t seed) {
  return BalanceImpl(
      [&](const auto& f) {
        for (const DpmSample& s : samples) f(s, dataset.demos[s.demo].label_angle[s.t]);
      },
      c, seed);
}

std::vector<DpmSample> DpmBalanceAllWindows(const DpmDatasetIndex& index, const DpmBalanceConfig& c, uint64_t seed) {
  return BalanceImpl(
      [&](const auto& f) {
        for (int d = 0; d < static_cast<int>(index.demos.size()); ++d) {
          const std::vector<double>& label = index.demos[d].label_angle;
          const int n = static_cast<int>(label.size());
          for (int t = kDpmWindow - 1; t <= n - kDpmHorizon; ++t) f(DpmSample{d, t}, label[t]);
        }
      },
      c, seed);
}

DpmSplit DpmSplitByDemo(const DpmDataset& dataset, const std::vector<DpmSample>& samples,
                        const DpmSplitConfig& c, uint64_t seed) {
  return SplitImpl(
      static_cast<int>(dataset.demos.size()), [&](int d) -> const std::string& { return dataset.demos[d].object; },
      samples, c, seed);
}

DpmSplit DpmSplitByDemo(const DpmDatasetIndex& index, const std::vector<DpmSample>& samples,
                        const DpmSplitConfig& c, uint64_t seed) {
  return SplitImpl(
      static_cast<int>(index.demos.size()), [&](int d) -> const std::string& { return index.demos[d].object; },
      samples, c, seed);
}

DpmFeatureTable::DpmFeatureTable(const DpmDataset& dataset, DpmInput input) : input_(input) {
  const size_t count = static_cast<size_t>(features());
  features_.resize(dataset.demos.size());
  for (size_t d = 0; d < dataset.demos.size(); ++d) {
    const DpmDemonstration& demo = dataset.demos[d];
    const TactileFrame baseline = demo.BaselineFrame();
    features_[d].resize(static_cast<size_t>(demo.frames()) * count);
    for (int t = 0; t < demo.frames(); ++t)
      DpmFrameFeatures(input_, demo.Frame(t), baseline, &features_[d][static_cast<size_t>(t) * count]);
  }
}

DpmNormalization DpmComputeNormalization(const DpmDataset& dataset, const DpmFeatureTable& features,
                                         const std::vector<DpmSample>& train) {
  // the windows copied out of the table, then the one computation training uses
  DpmWindowSet set;
  set.input = features.input();
  const size_t count = static_cast<size_t>(features.features());
  set.samples = train;
  set.inputs.resize(train.size() * kDpmWindow * count);
  set.labels.resize(train.size() * kDpmHorizon);
  for (size_t i = 0; i < train.size(); ++i) {
    const DpmSample& s = train[i];
    for (int k = 0; k < kDpmWindow; ++k)
      std::copy_n(features.Frame(s.demo, s.t - kDpmWindow + 1 + k), count,
                  &set.inputs[(i * kDpmWindow + static_cast<size_t>(k)) * count]);
    DpmWindowTargets(dataset, s, false, &set.labels[i * kDpmHorizon]);
  }
  return DpmComputeNormalization(set);
}

void DpmNormalizeFrame(const float* features, const DpmNormalization& n, float* out) {
  for (size_t i = 0; i < n.input_mean.size(); ++i)
    out[i] = static_cast<float>((features[i] - n.input_mean[i]) / n.input_scale[i]);
}

void DpmWindowInput(const DpmFeatureTable& features, const DpmSample& s, const DpmNormalization& n, float* out) {
  for (int k = 0; k < kDpmWindow; ++k)
    DpmNormalizeFrame(features.Frame(s.demo, s.t - kDpmWindow + 1 + k), n, out + k * features.features());
}

void DpmWindowTargets(const DpmDataset& dataset, const DpmSample& s, bool true_angle, double* out) {
  const DpmDemonstration& d = dataset.demos[s.demo];
  const std::vector<double>& a = true_angle ? d.true_angle : d.label_angle;
  for (int k = 0; k < kDpmHorizon; ++k) out[k] = a[s.t + k];
}

DpmPreparedData PrepareDpmData(const DpmDatasetIndex& index, const DpmDataConfig& c) {
  DpmPreparedData d;
  d.windows = DpmCountWindows(index);
  d.balanced = DpmBalanceAllWindows(index, c.balance, c.seed);
  d.split = DpmSplitByDemo(index, d.balanced, c.split, c.seed ^ 0x5bd1e995ULL);
  return d;
}

DpmPreparedData PrepareDpmData(const DpmDataset& dataset, const DpmDataConfig& c) {
  return PrepareDpmData(DpmIndexOf(dataset), c);
}

}  // namespace slip
