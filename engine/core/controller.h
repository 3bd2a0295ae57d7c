#pragma once
// A controller is a fixed-rate function of observations with explicit internal state (engine/README.md, "Conventions").

#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "engine/core/command.h"
#include "engine/core/controller_phase.h"
#include "engine/core/observation.h"
#include "engine/core/robot_description.h"

namespace slip {

constexpr int kPredictionHorizon = 20;  ///< steps a predictive controller publishes (10 ms each)

struct ControllerInfo {
  std::string name;              ///< registry name, e.g. "dpm_stopper"
  double rate_hz = 100.0;        ///< Step is called every 1 / rate_hz [s]
  bool reads_oracle = false;     ///< reads Observation::oracle (ground truth): baselines only
};

/// Read-only view of what a controller is doing, for HUDs, recorders and reports (never for other
/// controllers' decisions). Fields a controller does not use stay at their defaults.
struct ControllerTelemetry {
  ControllerPhase phase = ControllerPhase::kNone;          ///< what it is doing (grasp, validate, slip, ...)
  double estimate = std::numeric_limits<double>::quiet_NaN();  ///< [rad] its in-hand angle estimate
  bool has_prediction = false;
  std::array<double, kPredictionHorizon> prediction{};    ///< [rad] v[0..19]
  bool has_band = false;
  std::array<double, kPredictionHorizon> lower95{}, upper95{};  ///< [rad] MC dropout 95 % band
  double target = std::numeric_limits<double>::quiet_NaN();    ///< [rad] its goal angle, if any
  double stop_time = -1.0;                                 ///< [s] when it commanded the stop; -1 = not yet
};

class Controller {
 public:
  virtual ~Controller() = default;
  virtual ControllerInfo Info() const = 0;
  /// Setup: may allocate, load weights, throw ConfigError with a clear message; fully resets state.
  virtual void Reset(const RobotDescription& robot, const Observation& first) = 0;
  /// Cyclic: every 1 / rate_hz s. Must not allocate, block or throw; on trouble returns a safe command.
  virtual Command Step(const Observation& obs) noexcept = 0;
  virtual const ControllerTelemetry& Telemetry() const noexcept { return telemetry_; }
  /// Changes one parameter while running (a scene's timed event), between ticks, without a reset.
  /// Returns false for a key it cannot change at run time; throws ConfigError for a bad value.
  virtual bool SetParameter(const std::string& /*key*/, const std::string& /*value*/) { return false; }

 protected:
  ControllerTelemetry telemetry_;
};

}  // namespace slip
