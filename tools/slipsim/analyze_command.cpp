#include "tools/slipsim/analyze_command.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "engine/core/config_error.h"
#include "engine/dpm/dpm_analysis.h"
#include "engine/dpm/dpm_dataset_reader.h"
#include "engine/dpm/dpm_samples.h"
#include "engine/dpm/dpm_window_set.h"
#include "engine/dpm/dpm_weight_file.h"
#include "tools/slipsim/peak_rss.h"
#include "tools/slipsim/progress_line.h"
#include "slip_build_info.h"

namespace slip::cli {
namespace {

constexpr double kDeg = 180.0 / M_PI;
using Json = nlohmann::json;

struct AnalyzeOptions {
  std::string model, data, out;
  int passes = 500;
  uint64_t seed = 1;
  std::string split = "test";
  bool plots = true;
  bool json = false;
  bool quiet = false;
};

// the data configuration the model was trained with (its test split), from the model's metadata
DpmDataConfig TrainedDataConfig(const DpmModel& model, const DpmDatasetIndex& ds, const std::string& model_file,
                                const std::string& data_file) {
  const Json j = Json::parse(model.metadata_json, nullptr, false);
  if (!j.contains("training")) throw ConfigError(model_file + ": model metadata: no training record (use --split all)");
  const Json& t = j["training"];
  DpmDataConfig c;
  try {
    c.seed = t.at("data_seed").get<uint64_t>();
    c.split.train = t.at("train_share").get<double>();
    c.split.validation = t.at("validation_share").get<double>();
    c.balance.min_angle = t.at("balance").at("min_angle_rad").get<double>();
    c.balance.max_angle = t.at("balance").at("max_angle_rad").get<double>();
    c.balance.bin_width = t.at("balance").at("bin_width_rad").get<double>();
    c.balance.cap_per_bin = t.at("balance").at("cap_per_bin").get<int>();
    const size_t demos = t.at("dataset_demos").get<size_t>();
    const uint64_t seed = t.at("dataset_collect_seed").get<uint64_t>();
    if (demos != ds.demos.size() || seed != ds.collect_seed)
      throw ConfigError(fmt::format("{}: not the dataset the model was trained on ({} demos, collect seed {}; the model's: "
                                    "{} demos, seed {}); use --split all for a held-out dataset",
                                    data_file, ds.demos.size(), ds.collect_seed, demos, seed));
  } catch (const Json::exception& e) {
    throw ConfigError(model_file + ": model metadata: training record: " + e.what());
  }
  return c;
}

Json StatsJson(const DpmErrorStats& s) {
  return {{"count", s.count},           {"mae_deg", s.mae * kDeg},   {"mean_deg", s.mean * kDeg},
          {"q05_deg", s.q05 * kDeg},    {"q25_deg", s.q25 * kDeg},   {"median_deg", s.median * kDeg},
          {"q75_deg", s.q75 * kDeg},    {"q95_deg", s.q95 * kDeg}};
}

std::ofstream OpenOut(const std::filesystem::path& p) {
  std::ofstream out(p);
  if (!out) throw ConfigError(p.string() + ": cannot write");
  return out;
}

void WriteOutputs(const DpmAnalysis& a, const std::filesystem::path& dir, Json& j) {
  // JSON with everything
  Json steps = Json::array();
  for (int k = 0; k < kDpmHorizon; ++k)
    steps.push_back({{"step", k},
                     {"mae_deg", a.mae_per_step[k] * kDeg},
                     {"mae_vs_label_deg", a.mae_per_step_label[k] * kDeg},
                     {"mae_mc_mean_deg", a.mae_per_step_mc[k] * kDeg},
                     {"coverage95", a.coverage95_per_step[k]}});
  Json targets = Json::array();
  for (const DpmTargetRow& r : a.targets) {
    const double paper = PaperSigmaDeg(r.target * kDeg);
    targets.push_back({{"target_deg", r.target * kDeg},
                       {"windows", r.windows},
                       {"sigma_step19_deg", r.sigma_step19 * kDeg},
                       {"paper_sigma_step19_deg", paper < 0 ? Json(nullptr) : Json(paper)},
                       {"step19", StatsJson(r.step19)},
                       {"step19_mc_mean", StatsJson(r.step19_mc)},
                       {"all_steps", StatsJson(r.all_steps)},
                       {"coverage95_all_steps", r.coverage95}});
  }
  const DpmErrorStats fig5 = DpmErrorStatistics(a.fig5_errors);
  j["test_demos"] = a.test_demos;
  j["test_windows"] = a.test_windows;
  j["passes"] = a.passes;
  j["coverage95"] = a.coverage95;
  j["coverage95_raw"] = a.coverage95_raw;
  j["interval_scale"] = a.interval_scale;
  j["per_step"] = steps;
  j["per_target"] = targets;
  j["fig5"] = {{"windows", a.fig5_windows}, {"errors", StatsJson(fig5)}};
  j["seconds"] = a.seconds;
  OpenOut(dir / "analysis.json") << j.dump(1) << "\n";

  // CSVs for the plots
  auto mae = OpenOut(dir / "mae_per_step.csv");
  mae << "step,mae_deg,mae_vs_label_deg,mae_mc_mean_deg,coverage95\n";
  for (int k = 0; k < kDpmHorizon; ++k)
    mae << fmt::format("{},{:.4f},{:.4f},{:.4f},{:.4f}\n", k, a.mae_per_step[k] * kDeg, a.mae_per_step_label[k] * kDeg,
                       a.mae_per_step_mc[k] * kDeg, a.coverage95_per_step[k]);
  auto tgt = OpenOut(dir / "per_target.csv");
  tgt << "target_deg,windows,sigma_step19_deg,paper_sigma_step19_deg,step19_mae_deg,all_count,all_q05_deg,"
         "all_q25_deg,all_median_deg,all_q75_deg,all_q95_deg,coverage95\n";
  for (const DpmTargetRow& r : a.targets)
    tgt << fmt::format("{:.0f},{},{:.4f},{:.2f},{:.4f},{},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f}\n", r.target * kDeg,
                       r.windows, r.sigma_step19 * kDeg, PaperSigmaDeg(r.target * kDeg), r.step19.mae * kDeg,
                       r.all_steps.count, r.all_steps.q05 * kDeg, r.all_steps.q25 * kDeg, r.all_steps.median * kDeg,
                       r.all_steps.q75 * kDeg, r.all_steps.q95 * kDeg, r.coverage95);
  auto f5 = OpenOut(dir / "fig5_step19_errors_90deg.csv");
  f5 << "error_deg\n";
  for (double e : a.fig5_errors) f5 << fmt::format("{:.4f}\n", e * kDeg);

  // the table next to the paper's numbers
  auto t = OpenOut(dir / "table.md");
  t << fmt::format("DPM on the test split: {} windows of {} demonstrations, {} MC passes each\n\n", a.test_windows,
                   a.test_demos, a.passes);
  t << "| target [deg] | windows | sigma step 19 [deg] | paper sigma [deg] | step-19 MAE [deg] | "
       "all-step IQR [deg] | all-step 5..95 % [deg] | in 95 % interval |\n|---|---|---|---|---|---|---|---|\n";
  for (const DpmTargetRow& r : a.targets)
    t << fmt::format("| {:.0f} | {} | {:.2f} | {:.2f} | {:.2f} | {:+.2f} .. {:+.2f} | {:+.1f} .. {:+.1f} | {:.1f} % |\n",
                     r.target * kDeg, r.windows, r.sigma_step19 * kDeg, PaperSigmaDeg(r.target * kDeg),
                     r.step19.mae * kDeg, r.all_steps.q25 * kDeg, r.all_steps.q75 * kDeg, r.all_steps.q05 * kDeg,
                     r.all_steps.q95 * kDeg, 100.0 * r.coverage95);
  t << fmt::format("\nPaper: about +-10 deg (+-4 deg inter-quartile) over all 20 steps for targets 60..100 deg.\n");
  t << fmt::format("Fig. 5 (step 19, targets 90 +- 5 deg, {} windows x {} passes): median {:+.2f}, IQR {:+.2f} .. {:+.2f} deg\n",
                   a.fig5_windows, a.passes, fig5.median * kDeg, fig5.q25 * kDeg, fig5.q75 * kDeg);
  t << fmt::format("Calibration (the paper did not report it): {:.1f} % of the true angles inside the belief's 95 % "
                   "interval over all steps; {:.1f} % inside the raw MC 2.5..97.5 % quantiles, which the model widens "
                   "by {:.2f} (fitted on the validation split's labels)\n",
                   100.0 * a.coverage95, 100.0 * a.coverage95_raw, a.interval_scale);
  t << "\n| step | MAE [deg] | MAE vs label [deg] | MC-mean MAE [deg] | in 95 % interval |\n|---|---|---|---|---|\n";
  for (int k = 0; k < kDpmHorizon; ++k)
    t << fmt::format("| {} | {:.2f} | {:.2f} | {:.2f} | {:.1f} % |\n", k, a.mae_per_step[k] * kDeg,
                     a.mae_per_step_label[k] * kDeg, a.mae_per_step_mc[k] * kDeg, 100.0 * a.coverage95_per_step[k]);
}

void RunAnalyze(const AnalyzeOptions& o) {
  const auto model = LoadDpmModel(o.model);
  // the file's index, then only the demos that hold a window (the dataset is never read whole)
  DpmDatasetReader reader(o.data);
  const DpmDatasetIndex& index = reader.index();
  std::vector<DpmSample> windows;
  if (o.split == "all") {
    windows = DpmBalanceAllWindows(index, DpmBalanceConfig{}, 1);
  } else {
    const DpmPreparedData d = PrepareDpmData(index, TrainedDataConfig(*model, index, o.model, o.data));
    windows = o.split == "validation" ? d.split.validation : d.split.test;
  }
  if (windows.empty()) throw ConfigError(o.data + ": no " + o.split + " windows to analyze");
  const DpmWindowSet test = DpmGatherWindows(reader, {&windows}, model->input, DpmGatherTargets::kLabelsAndTruth)[0];
  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  if (ec) throw ConfigError(o.out + ": cannot create the folder: " + ec.message());

  DpmAnalysisConfig c;
  c.passes = o.passes;
  c.seed = o.seed;
  ProgressLine bar(!o.quiet);
  const DpmAnalysis a = AnalyzeDpm(*model, test, c, [&](int done, int total) { bar.Update("analyze", done, total); });
  bar.Finish();
  Json j{{"model", o.model}, {"data", o.data}, {"split", o.split}};
  WriteOutputs(a, o.out, j);
  // after the analysis, before the plots (a child process): the windows' memory, not the file's
  j["peak_rss_bytes"] = PeakRssBytes();

  // plots (matplotlib); everything else is written already
  bool plotted = false;
  if (o.plots) {
    const std::string script = std::string(SLIP_SOURCE_DIR) + "/tools/plot_dpm_analysis.py";
    const std::string cmd = fmt::format("/usr/bin/python3 '{}' '{}' >/dev/null 2>&1", script, o.out);
    plotted = std::filesystem::exists(script) && std::system(cmd.c_str()) == 0;
  }

  if (o.json) {
    std::cout << j.dump(1) << "\n";
  } else {
    std::ifstream table(std::filesystem::path(o.out) / "table.md");
    std::cout << table.rdbuf();
    fmt::print("\nwrote {}/analysis.json, CSVs, table.md{} ({:.1f} s)\n", o.out,
               plotted ? ", PNG plots" : o.plots ? "; plots skipped (needs /usr/bin/python3 with matplotlib)" : "",
               a.seconds);
  }
}

}  // namespace

void AddAnalyzeCommand(CLI::App& app) {
  auto o = std::make_shared<AnalyzeOptions>();
  auto* cmd = app.add_subcommand("analyze", "MC-dropout analysis of a model on its test split (the paper's Fig. 5-7)");
  cmd->add_option("--model", o->model, "Model from `slipsim train` (.pt or its .weights.json)")->required();
  cmd->add_option("--data", o->data, "The dataset it was trained on (or a held-out one with --split all)")->required();
  cmd->add_option("--out", o->out, "Folder for analysis.json, CSVs, table.md and PNG plots")->required();
  cmd->add_option("--passes", o->passes, "MC dropout passes per window")->check(CLI::Range(1, 1000));
  cmd->add_option("--seed", o->seed, "Seed of the dropout masks");
  cmd->add_option("--split", o->split, "Windows to analyze: test (default), validation, or all (balanced)")
      ->check(CLI::IsMember({"test", "validation", "all"}));
  cmd->add_flag("!--no-plots", o->plots, "Skip the PNG plots");
  cmd->add_flag("--json", o->json, "Print analysis.json");
  cmd->add_flag("--quiet", o->quiet, "No progress bar");
  cmd->callback([o] { RunAnalyze(*o); });
}

}  // namespace slip::cli
