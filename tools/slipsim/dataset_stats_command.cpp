#include "tools/slipsim/dataset_stats_command.h"

#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "engine/core/config_error.h"
#include "engine/dpm/dpm_dataset_reader.h"
#include "engine/dpm/dpm_dataset_stats.h"

namespace slip::cli {
namespace {

using Json = nlohmann::json;

struct DatasetStatsOptions {
  std::string data;
  DpmDatasetStatsConfig config;
  bool json = false;
};

Json BinsJson(const DpmBinCounts& b) {
  return {{"counts", b.counts},
          {"least", b.least},
          {"least_at_deg", b.least_at_deg},
          {"most", b.most},
          {"most_at_deg", b.most_at_deg},
          {"most_over_least", b.most_over_least},
          {"bins_meeting_required", b.bins_meeting_required},
          {"capped_total", b.capped_total},
          {"least_smoothed", b.least_smoothed},
          {"least_smoothed_at_deg", b.least_smoothed_at_deg}};
}

Json StatsJson(const DpmDatasetStats& s, const DpmDatasetStatsConfig& c, const std::string& path) {
  Json objects = Json::array();
  for (const DpmObjectSlipStats& o : s.objects)
    objects.push_back({{"object", o.object},
                       {"demos", o.demos},
                       {"frames", o.frames},
                       {"reached_180", o.reached_180},
                       {"timed_from_labels", o.timed_from_labels},
                       {"rotation_mean_s", o.rotation_mean_s},
                       {"rotation_min_s", o.rotation_min_s},
                       {"rotation_max_s", o.rotation_max_s},
                       {"rest_angle_mean_deg", o.rest_angle_mean_deg},
                       {"fastest_turn_deg_s", o.fastest_turn_deg_s}});
  const DpmBinBootstrap& b = s.label_bootstrap;
  return {{"data", path},
          {"demos", s.demos},
          {"frames", s.frames},
          {"frame_rate_hz", s.frame_rate_hz},
          {"bins",
           {{"from_deg", c.from_deg},
            {"to_deg", c.to_deg},
            {"width_deg", c.bin_deg},
            {"count", s.by_label.counts.size()},
            {"required", c.required_per_bin},
            {"smoothing_bins", c.smoothing_bins},
            {"label", BinsJson(s.by_label)},
            {"truth", BinsJson(s.by_truth)},
            {"label_bootstrap",
             {{"resamples", b.resamples},
              {"seed", c.seed},
              {"least_q05", b.least_q05},
              {"least_median", b.least_median},
              {"least_q95", b.least_q95},
              {"share_meeting_required", b.share_meeting_required}}}}},
          {"rotation",
           {{"mean_s", s.rotation_mean_s},
            {"rest_tolerance_deg", c.rest_tolerance_deg},
            {"turn_window_s", c.turn_window_s},
            {"turn_from_deg", c.turn_from_deg},
            {"turn_to_deg", c.turn_to_deg}}},
          {"objects", objects}};
}

void PrintBins(const char* name, const DpmBinCounts& b) {
  fmt::print("| {} | {} at {:.0f} | {} at {:.0f} | {:.1f} | {} of {} | {} | {:.1f} at {:.0f} |\n", name, b.least,
             b.least_at_deg, b.most, b.most_at_deg, b.most_over_least, b.bins_meeting_required, b.counts.size(),
             b.capped_total, b.least_smoothed, b.least_smoothed_at_deg);
}

void PrintTable(const DpmDatasetStats& s, const DpmDatasetStatsConfig& c, const std::string& path) {
  fmt::print("{}: {} demonstrations, {} frames at {:.0f} Hz\n\n", path, s.demos, s.frames, s.frame_rate_hz);
  fmt::print("Samples per {:g} deg bin from {:g} to {:g} deg (the paper: at least {} in every bin, the low angles "
             "about 25 times more):\n\n",
             c.bin_deg, c.from_deg, c.to_deg, c.required_per_bin);
  fmt::print("| by | least [at deg] | most [at deg] | most / least | bins >= {} | capped at {} | least of the {}-bin "
             "average [at deg] |\n|---|---|---|---|---|---|---|\n",
             c.required_per_bin, c.required_per_bin, c.smoothing_bins);
  PrintBins("label", s.by_label);
  PrintBins("truth", s.by_truth);
  const DpmBinBootstrap& b = s.label_bootstrap;
  if (b.resamples > 0)
    fmt::print("\nBootstrap of the demonstrations ({} resamples, seed {}): the least label bin {:.0f} / {:.0f} / {:.0f} "
               "(5 / 50 / 95 %); every bin >= {} in {:.1f} % of them\n",
               b.resamples, c.seed, b.least_q05, b.least_median, b.least_q95, c.required_per_bin,
               100.0 * b.share_meeting_required);
  fmt::print("\n| object | demos | rotation mean / min / max [s] | reached 180 deg | rest angle [deg] | fastest "
             "{:g} ms, {:g}..{:g} deg [deg/s] |\n|---|---|---|---|---|---|\n",
             1000.0 * c.turn_window_s, c.turn_from_deg, c.turn_to_deg);
  for (const DpmObjectSlipStats& o : s.objects)
    fmt::print("| {} | {} | {:.2f} / {:.2f} / {:.2f} | {} | {} | {:.0f} |\n", o.object, o.demos, o.rotation_mean_s,
               o.rotation_min_s, o.rotation_max_s, o.reached_180,
               o.reached_180 < o.demos ? fmt::format("{:.1f}", o.rest_angle_mean_deg) : std::string("-"),
               o.fastest_turn_deg_s);
  fmt::print("\nMean rotation time {:.2f} s (the paper: about 4 s): from the slope to 180 deg, or to the first frame "
             "within {:g} deg of the recording's last angle\n",
             s.rotation_mean_s, c.rest_tolerance_deg);
}

void RunDatasetStats(const DatasetStatsOptions& o) {
  DpmDatasetReader reader(o.data);
  if (reader.index().demos.empty()) throw ConfigError(o.data + ": the dataset holds no demonstrations");
  const DpmDatasetStats s = ComputeDpmDatasetStats(reader, o.config);
  if (o.json)
    std::cout << StatsJson(s, o.config, o.data).dump(1) << "\n";
  else
    PrintTable(s, o.config, o.data);
}

}  // namespace

void AddDatasetStatsCommand(CLI::App& app) {
  auto o = std::make_shared<DatasetStatsOptions>();
  auto* cmd = app.add_subcommand("dataset-stats",
                                 "A dataset's label samples per 1 deg bin and its slips' rotation times (the paper's "
                                 "data facts)");
  cmd->add_option("--data", o->data, "Dataset from `slipsim collect` (.h5)")->required();
  cmd->add_option("--from-deg", o->config.from_deg, "Lower edge of the first bin [deg]")->capture_default_str();
  cmd->add_option("--to-deg", o->config.to_deg, "Upper edge of the last bin [deg]")->capture_default_str();
  cmd->add_option("--bin-deg", o->config.bin_deg, "Bin width [deg]")->check(CLI::Range(0.01, 90.0))->capture_default_str();
  cmd->add_option("--required", o->config.required_per_bin, "Samples every bin should hold (the paper: 200)")
      ->check(CLI::Range(1, 1000000000))
      ->capture_default_str();
  cmd->add_option("--smoothing-bins", o->config.smoothing_bins, "Odd width of the moving average [bins]")
      ->check(CLI::Range(1, 1001))
      ->capture_default_str();
  cmd->add_option("--bootstrap", o->config.bootstrap_resamples, "Resamples of the demonstrations (0: none)")
      ->check(CLI::Range(0, 100000))
      ->capture_default_str();
  cmd->add_option("--seed", o->config.seed, "Seed of the bootstrap")->capture_default_str();
  cmd->add_flag("--json", o->json, "Print JSON instead of the tables");
  cmd->callback([o] { RunDatasetStats(*o); });
}

}  // namespace slip::cli
