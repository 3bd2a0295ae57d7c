#pragma once
// The paper's analysis of the DPM on the test split (README "The paper's numbers", Results), with MC dropout:
//  - Fig. 5: step-19 errors of every MC pass for test windows whose step-19 angle is 90 deg;
//  - Fig. 6: sigma of the MC belief (step 19) per target angle 20, 40, ..., 160 deg;
//  - Fig. 7: the error distribution per target angle over all 20 predicted steps;
//  - MAE per horizon step, and calibration: the share of true angles inside the MC 95 % interval.
// A window's "target" at step k is its true angle at frame t + k; a window counts for target A when
// that angle lies within A +- target_halfwidth. Errors are prediction - true angle.

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "engine/dpm/dpm_model.h"
#include "engine/dpm/dpm_samples.h"
#include "engine/dpm/dpm_window_set.h"

namespace slip {

struct DpmAnalysisConfig {
  int passes = 500;                               // MC passes per window
  uint64_t seed = 1;                              // dropout masks
  double target_halfwidth = 5.0 * M_PI / 180.0;   // [rad]
  double fig5_target = M_PI / 2;                  // [rad]
  std::vector<double> targets{20, 40, 60, 80, 100, 120, 140, 160};  // [deg]
};

/// Quantiles of a list of errors [rad].
struct DpmErrorStats {
  int count = 0;
  double mae = 0.0, mean = 0.0;
  double q05 = 0.0, q25 = 0.0, median = 0.0, q75 = 0.0, q95 = 0.0;
};

struct DpmTargetRow {
  double target = 0.0;           // [rad]
  int windows = 0;               // test windows whose step-19 angle is near the target
  double sigma_step19 = 0.0;     // mean MC sigma at step 19 over those windows [rad]
  DpmErrorStats step19;          // deterministic prediction (dropout off), step 19
  DpmErrorStats step19_mc;       // MC mean, step 19
  DpmErrorStats all_steps;       // deterministic, every (window, step) whose true angle is near the target
  double coverage95 = 0.0;       // share of those (window, step) inside the MC 95 % interval
};

struct DpmAnalysis {
  int test_demos = 0, test_windows = 0, passes = 0;
  std::array<double, kDpmHorizon> mae_per_step{};         // deterministic vs true angle [rad]
  std::array<double, kDpmHorizon> mae_per_step_label{};   // deterministic vs label angle [rad]
  std::array<double, kDpmHorizon> mae_per_step_mc{};      // MC mean vs true angle [rad]
  std::array<double, kDpmHorizon> coverage95_per_step{};  // share inside the belief's 95 % interval
  double coverage95 = 0.0;                                // over all steps and windows (calibrated)
  double coverage95_raw = 0.0;                            // the same with the raw MC quantiles
  double interval_scale = 1.0;                            // the model's calibration factor
  std::vector<double> fig5_errors;                        // [rad] step 19, every pass of every window
  int fig5_windows = 0;
  std::vector<DpmTargetRow> targets;
  double seconds = 0.0;                                   // [s]
};

DpmErrorStats DpmErrorStatistics(std::vector<double> errors);

/// Runs the analysis on `test`, the windows gathered with their true angles (DpmGatherTargets::kLabelsAndTruth)
/// for the model's input; throws std::invalid_argument otherwise. `progress(done, total)` per window.
DpmAnalysis AnalyzeDpm(const DpmModel& model, const DpmWindowSet& test, const DpmAnalysisConfig& config,
                       const std::function<void(int, int)>& progress = {});

/// The paper's MC sigma at step 19 per target angle [deg] (README "The paper's numbers"), or -1 where none.
double PaperSigmaDeg(double target_deg);

}  // namespace slip
