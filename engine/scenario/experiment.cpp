#include "engine/scenario/experiment.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/core/config_error.h"

namespace slip {
namespace {

constexpr double kTurnThreshold = M_PI / 180.0;  // [rad] the tool counts as turning past 1 deg

}  // namespace

Experiment::Experiment(const ExperimentConfig& config, const ControllerRegistry& registry)
    : config_(config), registry_(registry) {
  Reset(config_.robot.rig.seed);
}

Experiment::~Experiment() = default;

void Experiment::Reset(uint64_t seed) {
  // robot, then controller (its Info tells whether the oracle channel is filled), then the episode
  controller_ = registry_.Create(config_.controller, config_.params);
  // every event's parameters must be changeable at run time (checked on a throwaway instance)
  if (!config_.events.empty()) {
    std::unique_ptr<Controller> probe = registry_.Create(config_.controller, config_.params);
    for (const ExperimentEvent& e : config_.events) {
      if (e.target && !probe->SetParameter("target_deg", std::to_string(*e.target * 180.0 / M_PI)))
        throw ConfigError(config_.params.source() + ": event at " + std::to_string(e.time) + " s: controller '" +
                          config_.controller + "' has no target to change");
      for (const auto& [key, value] : e.params)
        if (!probe->SetParameter(key, value))
          throw ConfigError(config_.params.source() + ": event at " + std::to_string(e.time) + " s: controller '" +
                            config_.controller + "' cannot change '" + key + "' while running");
    }
  }
  SimRobotConfig robot = config_.robot;
  robot.rig.seed = seed;
  robot.oracle = controller_->Info().reads_oracle;
  episode_.reset();
  faulty_.reset();
  robot_ = std::make_unique<SimRobot>(robot);
  if (config_.faults) faulty_ = std::make_unique<FaultInjectingRobot>(*robot_, *config_.faults);
  RobotInterface& loop_robot = faulty_ ? static_cast<RobotInterface&>(*faulty_) : *robot_;
  episode_ = std::make_unique<Episode>(loop_robot, *controller_, config_.events, config_.target);
  episode_->AddObserver(*this);
  record_.clear();
  record_.reserve(static_cast<std::size_t>(robot.duration * robot.tick_rate_hz) + 2);
  failure_.clear();
  finished_ = !episode_->Start();
  NoteFailure();
}

void Experiment::NoteFailure() {
  if (episode_->failed() && failure_.empty()) failure_ = episode_->failure();
}

bool Experiment::StepControl() {
  if (finished_) return false;
  finished_ = !episode_->Tick();
  NoteFailure();
  return !finished_;
}

ExperimentMetrics Experiment::Run(const std::function<void(double)>& progress) {
  std::int64_t i = 0;
  while (StepControl())
    if (progress && ++i % 100 == 0) progress(std::min(1.0, time() / config_.robot.duration));
  if (progress) progress(1.0);
  return Metrics();
}

void Experiment::SwapController(const std::string& name, const ControllerParams& params) {
  std::unique_ptr<Controller> next = registry_.Create(name, params);
  if (next->Info().reads_oracle != controller_->Info().reads_oracle)
    throw ConfigError("controller '" + name + "': swapping to or from the oracle needs a reset of the experiment");
  episode_->SwapController(*next);
  controller_ = std::move(next);
  config_.controller = name;
  config_.params = params;
}

void Experiment::Observe(const Observation& obs, const Controller& controller) {
  // the start angle: the truth when the first observation was read
  if (record_.empty()) angle0_ = robot_->rig().truth().angle;
  Record(obs, controller);
}

void Experiment::Record(const Observation& obs, const Controller& controller) {
  const SlipRigTruth& truth = robot_->rig().truth();
  const ControllerTelemetry& tel = controller.Telemetry();
  ExperimentSample s;
  s.time = robot_->time();
  s.in_hand_angle = truth.angle - angle0_;
  s.tool_rotation = obs.tool_rotation;
  s.angle = s.in_hand_angle + s.tool_rotation;
  s.estimate = tel.estimate;
  s.prediction_last = tel.has_prediction ? tel.prediction[kPredictionHorizon - 1]
                                         : std::numeric_limits<double>::quiet_NaN();
  s.normal_force = truth.normal_force;
  s.gripper_position = obs.gripper.g_po;
  s.phase = tel.phase;
  record_.push_back(s);
}

ExperimentMetrics Experiment::Metrics() const {
  ExperimentMetrics m;
  m.controller = config_.controller;
  m.oracle = controller_->Info().reads_oracle;
  m.failed = episode_->failed();
  m.failure = failure_;
  m.duration = robot_->time();
  m.ticks = episode_->ticks();
  m.step_latency = episode_->started() ? episode_->loop().StepLatency() : LatencySummary{};
  if (episode_->started()) {
    m.deadlines = episode_->loop().deadlines();
    m.safety = episode_->loop().safety();
  }
  m.wall_seconds = episode_->wall_seconds();
  m.stop_time = controller_->Telemetry().stop_time;
  m.target = episode_->target();
  // the keep-orientation reference: the start of the controller's "hold" phase where it has one (it
  // lets the object slip to the tilt it then keeps), else the tool turning past 1 deg
  const bool has_hold = std::any_of(record_.begin(), record_.end(),
                                    [](const ExperimentSample& s) { return s.phase == ControllerPhase::kHold; });
  bool turning = false;
  double turn_angle = 0.0, turn_tool = 0.0;
  for (const ExperimentSample& s : record_) {
    m.max_angle = std::max(m.max_angle, s.angle);
    m.max_tool_rotation = std::max(m.max_tool_rotation, std::abs(s.tool_rotation));
    if (!turning && (has_hold ? s.phase == ControllerPhase::kHold : std::abs(s.tool_rotation) > kTurnThreshold)) {
      turning = true;
      turn_angle = s.angle;
      turn_tool = s.tool_rotation;
    }
    if (turning) {
      m.max_orientation_drift = std::max(m.max_orientation_drift, std::abs(s.angle - turn_angle));
      m.orientation_turn = std::max(m.orientation_turn, std::abs(s.tool_rotation - turn_tool));
    }
    if (m.slip_start_time < 0.0 && SlopeCommanded(s.phase))
      m.slip_start_time = s.time;
  }
  if (!record_.empty()) m.final_angle = record_.back().angle;
  m.offset = m.final_angle - m.target;
  return m;
}

}  // namespace slip
