// The episode runner on the scripted fake robot: connect, first read, ticks, timed events between
// ticks, observers after every read, and the robot's failure with its reason.

#include "engine/scenario/episode.h"

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "tests/support/scripted_robot.h"

namespace slip {
namespace {

using testing_support::MakeScript;
using testing_support::ScriptedRobot;

// holds; remembers the observation times it stepped on and the parameters it was given
class RecordingController final : public Controller {
 public:
  ControllerInfo Info() const override { return {"recording", 100.0, false}; }
  void Reset(const RobotDescription&, const Observation& first) override {
    reset_time = first.time;
    stepped.clear();
  }
  Command Step(const Observation& obs) noexcept override {
    stepped.push_back(obs.time);
    return Command::Gripper(100, 0, 255);
  }
  bool SetParameter(const std::string& key, const std::string& value) override {
    changes.emplace_back(stepped.size(), key + "=" + value);
    return true;
  }
  double reset_time = -1.0;
  std::vector<double> stepped;
  std::vector<std::pair<std::size_t, std::string>> changes;  // (steps before, key=value)
};

class TimeObserver final : public EpisodeObserver {
 public:
  void Observe(const Observation& obs, const Controller&) override { times.push_back(obs.time); }
  std::vector<double> times;
};

TEST(EpisodeTest, RunsTheScriptThroughTheLoopWithEventsBetweenTicks) {
  ScriptedRobot robot(MakeScript(50));
  RecordingController controller;
  EpisodeEvent at_half;
  at_half.time = 0.2;
  at_half.target = 60.0 * M_PI / 180.0;
  at_half.params = {{"gain", "2"}};
  Episode episode(robot, controller, {at_half}, M_PI / 2);
  TimeObserver observer;
  episode.AddObserver(observer);
  ASSERT_TRUE(episode.Start());
  EXPECT_EQ(controller.reset_time, 0.0);
  int ticks = 0;
  while (episode.Tick()) ++ticks;
  EXPECT_TRUE(episode.finished());
  EXPECT_FALSE(episode.failed());
  EXPECT_EQ(episode.failure(), "");
  // 50 observations: the first resets the controller, the other 49 follow its 49 steps
  EXPECT_EQ(ticks + 1, 49);
  ASSERT_EQ(controller.stepped.size(), 49u);
  EXPECT_NEAR(controller.stepped.back(), 0.48, 1e-12);
  ASSERT_EQ(observer.times.size(), 50u);
  EXPECT_NEAR(observer.times.back(), 0.49, 1e-12);
  EXPECT_EQ(robot.commands().size(), 49u);
  // the event: once, between the step on t = 0.19 and the step on t = 0.2
  ASSERT_EQ(controller.changes.size(), 2u);
  EXPECT_EQ(controller.changes[0].first, 20u);
  EXPECT_EQ(controller.changes[0].second.rfind("target_deg=60", 0), 0u);
  EXPECT_EQ(controller.changes[1].second, "gain=2");
  EXPECT_NEAR(episode.target(), 60.0 * M_PI / 180.0, 1e-12);
  EXPECT_FALSE(episode.Tick());  // over: nothing more
  EXPECT_EQ(controller.stepped.size(), 49u);
}

TEST(EpisodeTest, TheRobotsFailureEndsItWithItsReason) {
  ScriptedRobot robot(MakeScript(50));
  robot.FailAtRead(10, "link to the robot lost");
  RecordingController controller;
  Episode episode(robot, controller);
  ASSERT_TRUE(episode.Start());
  while (episode.Tick()) {
  }
  EXPECT_TRUE(episode.failed());
  EXPECT_EQ(episode.failure(), "link to the robot lost");
  EXPECT_EQ(controller.stepped.size(), 10u);
}

}  // namespace
}  // namespace slip
