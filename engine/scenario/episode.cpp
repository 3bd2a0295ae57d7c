#include "engine/scenario/episode.h"

#include <chrono>
#include <utility>

namespace slip {
namespace {

double Since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

Episode::Episode(RobotInterface& robot, Controller& controller, std::vector<EpisodeEvent> events, double target)
    : robot_(robot), controller_(&controller), events_(std::move(events)), target_(target) {}

Episode::~Episode() = default;

void Episode::AddObserver(EpisodeObserver& observer) { observers_.push_back(&observer); }

const Observation& Episode::observation() const {
  static const Observation kNone;
  return loop_ ? loop_->observation() : kNone;
}

bool Episode::Start() {
  // connect first: the robot describes its limits once connected (building a simulated robot is
  // set-up, not part of the episode's wall time)
  robot_.Connect();
  const auto t0 = std::chrono::steady_clock::now();
  loop_ = std::make_unique<ControlLoop>(robot_);
  const IoStatus status = loop_->Start(*controller_);
  wall_seconds_ += Since(t0);
  End(status);
  Notify();
  return !finished_;
}

void Episode::End(IoStatus status) {
  if (status == IoStatus::kOk) return;
  finished_ = true;
  if (status == IoStatus::kFailed && !failed_) {
    failed_ = true;
    // the loop's reason covers its own stops (stale robot, protective stop, gripper fault) and the
    // robot's failures
    const char* reason = loop_ ? loop_->failure_reason() : robot_.failure_reason();
    failure_ = reason && *reason ? reason : "the robot reported a failure without a reason";
  }
}

void Episode::ApplyEvents() {
  // events due by the current time, between ticks
  for (; next_event_ < events_.size() && events_[next_event_].time <= time() + 1e-9; ++next_event_) {
    const EpisodeEvent& e = events_[next_event_];
    if (e.target) {
      target_ = *e.target;
      controller_->SetParameter("target_deg", std::to_string(*e.target * 180.0 / M_PI));
    }
    for (const auto& [key, value] : e.params) controller_->SetParameter(key, value);
  }
}

bool Episode::Tick() {
  if (!loop_ || finished_) return false;
  ApplyEvents();
  const auto t0 = std::chrono::steady_clock::now();
  const IoStatus status = loop_->Tick();
  wall_seconds_ += Since(t0);
  End(status);
  Notify();
  return !finished_;
}

void Episode::SwapController(Controller& controller) {
  loop_->SwapController(controller);
  controller_ = &controller;
}

void Episode::Notify() {
  for (EpisodeObserver* o : observers_) o->Observe(loop_->observation(), *controller_);
}

}  // namespace slip
