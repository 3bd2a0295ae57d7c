#pragma once
// Printing a controlled experiment (`slipsim run` of an experiment scene): text, JSON, the per-tick
// CSV. A run whose controller read the oracle channel says so in every output.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/scenario/experiment.h"

namespace slip::cli {

constexpr const char* kOracleNotice =
    "ORACLE: this controller read the simulator's ground truth (an upper-bound baseline, not a sensor-based result)";

/// Missed deadlines as JSON: {"total", "step", "tick", "late_reads"} (counts of ticks).
nlohmann::json DeadlinesJson(const DeadlineStats& d);
/// The metrics as JSON (angles in degrees); "oracle" and, when set, "oracle_notice" always present.
nlohmann::json ExperimentMetricsJson(const ExperimentMetrics& m);
/// Text lines; `metrics` (names of ExperimentMetricNames) limits them (empty = all).
void PrintExperimentText(const std::string& scene, const ExperimentMetrics& m, const std::vector<std::string>& metrics);
/// One row per control tick: t_s, angle_deg, in_hand_angle_deg, tool_rotation_deg, estimate_deg,
/// prediction_last_deg, normal_force_0_n, normal_force_1_n, gripper_position, phase, oracle.
void WriteExperimentCsv(const std::string& file, const Experiment& e);

}  // namespace slip::cli
