#pragma once
// What a demonstrations dataset holds, measured the way the paper describes its own: the label samples in
// every 1 deg bin (at least 200 per bin from 0 to 180 deg, the low angles about 25 times more), with a
// bootstrap over the demonstrations for the counting noise of the least bin; and per object how the slips
// went: the rotation time (slope to 180 deg, or to rest), the angle it rests at, the fastest 100 ms turn.
// Motion figures read the simulator's truth, or the labels where the truth is not known (a demonstration
// recorded on the robot stores NaN); bins read both the labels (what trains) and the truth.

#include <cstdint>
#include <string>
#include <vector>

#include "engine/dpm/dpm_dataset_index.h"

namespace slip {

struct DpmDatasetStatsConfig {
  double from_deg = 13.0;           // first bin's lower edge: the paper cuts the labels below 13 deg [deg]
  double to_deg = 170.0;            // last bin's upper edge; a last bin cut short by it counts below it only [deg]
  double bin_deg = 1.0;             // bin width [deg]
  int required_per_bin = 200;       // the paper's least count per bin (its balancing cap) [samples]
  int smoothing_bins = 5;           // moving average for the underlying density (odd, >= 1) [bins]
  int bootstrap_resamples = 1000;   // resamples of the demonstrations, with replacement (0 = none)
  uint64_t seed = 1;                // the bootstrap's
  double rest_tolerance_deg = 1.0;  // a slip ends once within this of the recording's last angle [deg]
  double turn_window_s = 0.1;       // window of the fastest turn [s]
  double turn_from_deg = 30.0;      // the fastest turn counts between these angles [deg]
  double turn_to_deg = 170.0;
};

/// Samples per bin and what summarizes them.
struct DpmBinCounts {
  std::vector<int64_t> counts;      // per bin, from from_deg up
  int64_t least = 0, most = 0;
  double least_at_deg = 0.0;        // lower edge of the least (first such) bin [deg]
  double most_at_deg = 0.0;
  double most_over_least = 0.0;     // 0 when a bin is empty
  int bins_meeting_required = 0;
  int64_t capped_total = 0;         // sum of min(count, required): what the paper's balancing keeps
  double least_smoothed = 0.0;      // least of the counts' centred moving average, over the centres whose
                                    // window fits (a window wider than the range is narrowed to fit)
  double least_smoothed_at_deg = 0.0;
};

/// The least bin over resampled datasets of as many demonstrations: how far counting noise moves it.
struct DpmBinBootstrap {
  int resamples = 0;
  double least_q05 = 0.0, least_median = 0.0, least_q95 = 0.0;
  double share_meeting_required = 0.0;  // of the resamples, those whose every bin meets the required count
};

struct DpmObjectSlipStats {
  std::string object;
  int demos = 0;
  int64_t frames = 0;
  int reached_180 = 0;
  int timed_from_labels = 0;            // demos without a finite truth, whose motion figures read the labels
  double rotation_mean_s = 0.0, rotation_min_s = 0.0, rotation_max_s = 0.0;
  double rest_angle_mean_deg = 0.0;     // last angle of the demos that stayed short of 180 deg (0 if none)
  double fastest_turn_deg_s = 0.0;      // over any turn_window_s between turn_from_deg and turn_to_deg
};

struct DpmDatasetStats {
  int demos = 0;
  int64_t frames = 0;
  double frame_rate_hz = 0.0;
  DpmBinCounts by_label, by_truth;
  DpmBinBootstrap label_bootstrap;
  double rotation_mean_s = 0.0;         // over every demo
  std::vector<DpmObjectSlipStats> objects;  // in the order they first appear
};

/// Reads every demonstration of `source` once. Throws ConfigError for a bad configuration or a dataset
/// without demonstrations.
DpmDatasetStats ComputeDpmDatasetStats(DpmDemoSource& source, const DpmDatasetStatsConfig& config);

/// The rotation time of one slip [s]: from the slope (time 0) to the first frame at or past 180 deg, or
/// else to the first frame within `rest_tolerance` of its last angle; angles [rad], times [s].
double SlipRotationTime(const std::vector<double>& time, const std::vector<double>& angle, double rest_tolerance);

/// The fastest turn over any `window` [s] whose ends both lie in [from, to] [rad]; [rad/s], 0 if none.
double FastestTurn(const std::vector<double>& time, const std::vector<double>& angle, double window, double from,
                   double to);

}  // namespace slip
