#include "engine/dpm/dpm_dataset_stats.h"


#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "engine/core/config_error.h"
#include "engine/dpm/dpm_demonstration.h"

namespace slip {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

void CheckConfig(const DpmDatasetStatsConfig& c) {
  auto require = [](bool ok, const char* what) {
    if (!ok) throw ConfigError(std::string("dataset statistics: ") + what);
  };
  require(std::isfinite(c.from_deg) && std::isfinite(c.to_deg) && c.to_deg > c.from_deg, "need from < to (finite)");
  require(std::isfinite(c.bin_deg) && c.bin_deg > 0.0, "the bin width must be > 0");
  require((c.to_deg - c.from_deg) / c.bin_deg <= 100000.0, "more than 100,000 bins");
  require(c.required_per_bin >= 1, "the required count must be >= 1");
  require(c.smoothing_bins >= 1 && c.smoothing_bins % 2 == 1, "the smoothing must be an odd number of bins");
  require(c.bootstrap_resamples >= 0, "the resamples must be >= 0");
  require(c.rest_tolerance_deg >= 0.0 && c.turn_window_s > 0.0, "the rest tolerance must be >= 0, the window > 0");
}

// bins of one demonstration's angles [rad]; values outside [from, to) or not finite are not counted
class Binning {
 public:
  explicit Binning(const DpmDatasetStatsConfig& c)
      : from_(c.from_deg), to_(c.to_deg), width_(c.bin_deg),
        bins_(static_cast<int>(std::ceil((c.to_deg - c.from_deg) / c.bin_deg - 1e-9))) {}
  int bins() const { return bins_; }
  double LowerEdge(int k) const { return from_ + width_ * k; }
  void Add(const std::vector<double>& angles, std::vector<int64_t>& counts) const {
    for (double a : angles) {
      const double x = (a * kRadToDeg - from_) / width_;
      if (!(x >= 0.0) || x >= bins_ || a * kRadToDeg >= to_) continue;
      ++counts[static_cast<size_t>(x)];
    }
  }

 private:
  double from_, to_, width_;  // [deg]
  int bins_;
};

DpmBinCounts Summarize(std::vector<int64_t> counts, const Binning& b, const DpmDatasetStatsConfig& c) {
  DpmBinCounts s;
  const auto least = std::min_element(counts.begin(), counts.end());
  const auto most = std::max_element(counts.begin(), counts.end());
  s.least = *least;
  s.most = *most;
  s.least_at_deg = b.LowerEdge(static_cast<int>(least - counts.begin()));
  s.most_at_deg = b.LowerEdge(static_cast<int>(most - counts.begin()));
  s.most_over_least = s.least > 0 ? static_cast<double>(s.most) / static_cast<double>(s.least) : 0.0;
  for (int64_t n : counts) {
    s.bins_meeting_required += n >= c.required_per_bin;
    s.capped_total += std::min<int64_t>(n, c.required_per_bin);
  }
  // the centred moving average over the centres whose whole window fits (narrowed to fit a short range)
  const int n = static_cast<int>(counts.size());
  const int half = std::min(c.smoothing_bins / 2, (n - 1) / 2);
  s.least_smoothed = std::numeric_limits<double>::infinity();
  for (int k = half; k < n - half; ++k) {
    double sum = 0.0;
    for (int i = k - half; i <= k + half; ++i) sum += static_cast<double>(counts[static_cast<size_t>(i)]);
    const double mean = sum / (2 * half + 1);
    if (mean < s.least_smoothed) {
      s.least_smoothed = mean;
      s.least_smoothed_at_deg = b.LowerEdge(k);
    }
  }
  s.counts = std::move(counts);
  return s;
}

double Quantile(const std::vector<double>& sorted, double q) {
  const double x = q * static_cast<double>(sorted.size() - 1);
  const auto i = static_cast<size_t>(x);
  if (i + 1 >= sorted.size()) return sorted.back();
  return sorted[i] + (x - static_cast<double>(i)) * (sorted[i + 1] - sorted[i]);
}

bool AllFinite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

DpmBinBootstrap Bootstrap(const std::vector<std::vector<int64_t>>& per_demo, const DpmDatasetStatsConfig& c) {
  DpmBinBootstrap r;
  r.resamples = c.bootstrap_resamples;
  if (r.resamples == 0) return r;
  const size_t demos = per_demo.size(), bins = per_demo.front().size();
  std::mt19937_64 rng(c.seed);
  std::uniform_int_distribution<size_t> pick(0, demos - 1);
  std::vector<double> least(static_cast<size_t>(r.resamples));
  std::vector<int64_t> sum(bins);
  int meeting = 0;
  for (int s = 0; s < r.resamples; ++s) {
    std::fill(sum.begin(), sum.end(), 0);
    for (size_t d = 0; d < demos; ++d) {
      const std::vector<int64_t>& one = per_demo[pick(rng)];
      for (size_t k = 0; k < bins; ++k) sum[k] += one[k];
    }
    const int64_t m = *std::min_element(sum.begin(), sum.end());
    least[static_cast<size_t>(s)] = static_cast<double>(m);
    meeting += m >= c.required_per_bin;
  }
  std::sort(least.begin(), least.end());
  r.least_q05 = Quantile(least, 0.05);
  r.least_median = Quantile(least, 0.5);
  r.least_q95 = Quantile(least, 0.95);
  r.share_meeting_required = static_cast<double>(meeting) / r.resamples;
  return r;
}

}  // namespace

double SlipRotationTime(const std::vector<double>& time, const std::vector<double>& angle, double rest_tolerance) {
  if (angle.empty()) return 0.0;
  for (size_t i = 0; i < angle.size(); ++i)
    if (angle[i] >= M_PI) return time[i];
  for (size_t i = 0; i < angle.size(); ++i)
    if (std::abs(angle[i] - angle.back()) <= rest_tolerance) return time[i];
  return time.back();
}

double FastestTurn(const std::vector<double>& time, const std::vector<double>& angle, double window, double from,
                   double to) {
  double fastest = 0.0;
  size_t j = 0;
  for (size_t i = 0; i < angle.size(); ++i) {
    // the first frame at least `window` after frame i (times ascend)
    j = std::max(j, i + 1);
    while (j < angle.size() && time[j] - time[i] < window - 1e-9) ++j;
    if (j >= angle.size()) break;
    if (angle[i] < from || angle[i] > to || angle[j] < from || angle[j] > to) continue;
    fastest = std::max(fastest, (angle[j] - angle[i]) / (time[j] - time[i]));
  }
  return fastest;
}

DpmDatasetStats ComputeDpmDatasetStats(DpmDemoSource& source, const DpmDatasetStatsConfig& c) {
  CheckConfig(c);
  const DpmDatasetIndex& index = source.index();
  if (index.demos.empty()) throw ConfigError("the dataset holds no demonstrations");
  const Binning binning(c);
  const auto bins = static_cast<size_t>(binning.bins());
  const double deg = M_PI / 180.0;

  DpmDatasetStats s;
  s.demos = static_cast<int>(index.demos.size());
  s.frame_rate_hz = index.frame_rate_hz;
  std::vector<std::vector<int64_t>> label_per_demo(index.demos.size(), std::vector<int64_t>(bins, 0));
  std::vector<int64_t> truth(bins, 0);
  struct Sums {
    double rotation = 0.0, rest = 0.0;
    int resting = 0;
  };
  std::vector<Sums> sums;
  double rotation_all = 0.0;
  for (int k = 0; k < s.demos; ++k) {
    const DpmDemonstration& d = source.Demo(k);
    s.frames += d.frames();
    binning.Add(d.label_angle, label_per_demo[static_cast<size_t>(k)]);
    binning.Add(d.true_angle, truth);

    auto it = std::find_if(s.objects.begin(), s.objects.end(), [&](const DpmObjectSlipStats& o) { return o.object == d.object; });
    if (it == s.objects.end()) {
      s.objects.push_back({});
      s.objects.back().object = d.object;
      sums.push_back({});
      it = s.objects.end() - 1;
    }
    DpmObjectSlipStats& o = *it;
    Sums& sum = sums[static_cast<size_t>(it - s.objects.begin())];
    // the truth where the simulator recorded it, the labels on hardware (NaN truth)
    const bool from_labels = !AllFinite(d.true_angle);
    const std::vector<double>& motion = from_labels ? d.label_angle : d.true_angle;
    const double rotation = SlipRotationTime(d.time, motion, c.rest_tolerance_deg * deg);
    const bool reached = !motion.empty() && *std::max_element(motion.begin(), motion.end()) >= M_PI;
    o.rotation_min_s = o.demos == 0 ? rotation : std::min(o.rotation_min_s, rotation);
    o.rotation_max_s = o.demos == 0 ? rotation : std::max(o.rotation_max_s, rotation);
    ++o.demos;
    o.frames += d.frames();
    o.reached_180 += reached;
    o.timed_from_labels += from_labels;
    sum.rotation += rotation;
    rotation_all += rotation;
    if (!reached && !motion.empty()) {
      sum.rest += motion.back() * kRadToDeg;
      ++sum.resting;
    }
    o.fastest_turn_deg_s = std::max(o.fastest_turn_deg_s, kRadToDeg * FastestTurn(d.time, motion, c.turn_window_s,
                                                                                    c.turn_from_deg * deg, c.turn_to_deg * deg));
  }
  for (size_t i = 0; i < s.objects.size(); ++i) {
    s.objects[i].rotation_mean_s = sums[i].rotation / s.objects[i].demos;
    s.objects[i].rest_angle_mean_deg = sums[i].resting > 0 ? sums[i].rest / sums[i].resting : 0.0;
  }
  s.rotation_mean_s = rotation_all / s.demos;

  std::vector<int64_t> label(bins, 0);
  for (const auto& one : label_per_demo)
    for (size_t k = 0; k < bins; ++k) label[k] += one[k];
  s.by_label = Summarize(std::move(label), binning, c);
  s.by_truth = Summarize(std::move(truth), binning, c);
  s.label_bootstrap = Bootstrap(label_per_demo, c);
  return s;
}

}  // namespace slip
