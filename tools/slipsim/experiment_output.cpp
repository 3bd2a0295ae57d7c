#include "tools/slipsim/experiment_output.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "engine/core/config_error.h"

namespace slip::cli {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

nlohmann::json Finite(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace

nlohmann::json DeadlinesJson(const DeadlineStats& d) {
  return {{"total", d.total()}, {"step", d.step_overruns}, {"tick", d.tick_overruns}, {"late_reads", d.late_reads}};
}

nlohmann::json ExperimentMetricsJson(const ExperimentMetrics& m) {
  nlohmann::json j{{"controller", m.controller},
                   {"oracle", m.oracle},
                   {"failed", m.failed},
                   {"failure", m.failure},
                   {"duration_s", m.duration},
                   {"target_deg", m.target * kRadToDeg},
                   {"final_angle_deg", m.final_angle * kRadToDeg},
                   {"offset_deg", m.offset * kRadToDeg},
                   {"max_angle_deg", m.max_angle * kRadToDeg},
                   {"slip_start_s", m.slip_start_time},
                   {"stop_time_s", m.stop_time},
                   {"max_tool_rotation_deg", m.max_tool_rotation * kRadToDeg},
                   {"max_orientation_drift_deg", m.max_orientation_drift * kRadToDeg},
                   {"orientation_turn_deg", m.orientation_turn * kRadToDeg},
                   {"ticks", m.ticks},
                   {"step_latency_p50_us", m.step_latency.p50 * 1e6},
                   {"step_latency_p99_us", m.step_latency.p99 * 1e6},
                   {"step_latency_max_us", m.step_latency.max * 1e6},
                   {"missed_deadlines", DeadlinesJson(m.deadlines)},
                   {"safety_filter", {{"rejected_non_finite", m.safety.rejected_non_finite},
                                      {"clamped_joints", m.safety.clamped_joints},
                                      {"rate_limited_joints", m.safety.rate_limited_joints},
                                      {"rate_limited_tool_rotations", m.safety.rate_limited_tool_rotations}}},
                   {"wall_time_s", m.wall_seconds},
                   {"real_time_factor", m.wall_seconds > 0.0 ? Finite(m.duration / m.wall_seconds) : nullptr}};
  if (m.oracle) j["oracle_notice"] = kOracleNotice;
  return j;
}

void PrintExperimentText(const std::string& scene, const ExperimentMetrics& m, const std::vector<std::string>& metrics) {
  auto want = [&](const char* name) {
    return metrics.empty() || std::find(metrics.begin(), metrics.end(), name) != metrics.end();
  };
  if (m.oracle) fmt::print("{}\n", kOracleNotice);
  fmt::print("scene {}: controller {}, {:.2f} s simulated in {} ticks\n", scene, m.controller, m.duration, m.ticks);
  fmt::print("status: {}\n", m.failed ? "FAILED: " + m.failure : "ok");
  if (m.deadlines.total() > 0)
    fmt::print("missed deadlines: {} (step {}, tick {}, late reads {})\n", m.deadlines.total(),
               m.deadlines.step_overruns, m.deadlines.tick_overruns, m.deadlines.late_reads);
  if (want("final_angle_deg")) fmt::print("final angle {:.2f} deg (target {:.1f} deg)\n", m.final_angle * kRadToDeg, m.target * kRadToDeg);
  if (want("offset_deg")) fmt::print("offset {:+.2f} deg (positive = overshoot)\n", m.offset * kRadToDeg);
  if (want("max_angle_deg")) fmt::print("max angle {:.2f} deg\n", m.max_angle * kRadToDeg);
  if (want("stop_time_s"))
    fmt::print("slip started {}, stop commanded {}\n",
               m.slip_start_time < 0.0 ? std::string("never") : fmt::format("at {:.2f} s", m.slip_start_time),
               m.stop_time < 0.0 ? std::string("never") : fmt::format("at {:.2f} s", m.stop_time));
  if (want("max_tool_rotation_deg")) fmt::print("max tool rotation {:.2f} deg\n", m.max_tool_rotation * kRadToDeg);
  if (want("max_orientation_drift_deg"))
    fmt::print("max orientation drift {:.2f} deg\n", m.max_orientation_drift * kRadToDeg);
  if (want("step_latency_p50_us") || want("step_latency_p99_us"))
    fmt::print("controller step p50 {:.1f} us, p99 {:.1f} us\n", m.step_latency.p50 * 1e6, m.step_latency.p99 * 1e6);
  if (want("wall_time_s"))
    fmt::print("wall {:.2f} s ({:.1f}x real time)\n", m.wall_seconds,
               m.wall_seconds > 0.0 ? m.duration / m.wall_seconds : 0.0);
}

void WriteExperimentCsv(const std::string& file, const Experiment& e) {
  std::ofstream out(file);
  if (!out) ThrowConfigError({file, 0, "", ""}, "cannot write the CSV file", "check the folder exists");
  const int oracle = e.controller().Info().reads_oracle ? 1 : 0;
  out << "t_s,angle_deg,in_hand_angle_deg,tool_rotation_deg,estimate_deg,prediction_last_deg,normal_force_0_n,"
         "normal_force_1_n,gripper_position,phase,oracle\n";
  auto deg = [](double v) { return std::isfinite(v) ? fmt::format("{:.4f}", v * kRadToDeg) : std::string(); };
  for (const ExperimentSample& s : e.record())
    out << fmt::format("{:.3f},{},{},{},{},{},{:.4f},{:.4f},{},{},{}\n", s.time, deg(s.angle), deg(s.in_hand_angle),
                       deg(s.tool_rotation), deg(s.estimate), deg(s.prediction_last), s.normal_force[0],
                       s.normal_force[1], static_cast<int>(s.gripper_position), ControllerPhaseName(s.phase), oracle);
}

}  // namespace slip::cli
