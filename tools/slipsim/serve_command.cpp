#include "tools/slipsim/serve_command.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "engine/core/config_error.h"
#include "engine/hardware/fingertips/fingertip_stream_server.h"
#include "engine/hardware/robotiq/gripper_register_bank.h"
#include "engine/hardware/robotiq/robotiq_modbus_server.h"
#include "engine/hardware/robotiq/robotiq_register_codec.h"
#include "engine/hardware/robotiq/robotiq_urcap_server.h"
#include "engine/hardware/ur/ur_sim_server.h"
#include "engine/scenario/experiment_scene.h"
#include "engine/scenario/scene_config.h"
#include "tools/slipsim/object_options.h"
#include "tools/slipsim/sim_cell.h"

namespace slip::cli {
namespace {

using Clock = std::chrono::steady_clock;

std::atomic<bool> g_interrupted{false};

void OnSignal(int) { g_interrupted = true; }

struct ServeOptions {
  std::string scene;
  std::vector<std::string> set;
  std::string bind = "127.0.0.1";
  int rtde_port = 30004, primary_port = 30001, secondary_port = 30002, dashboard_port = 29999, urcap_port = 63352;
  bool lock_step = false;
  double lock_step_timeout = 2.0;   // [s]
  double linger = 0.5;              // [s] simulated after the client left
  std::int64_t seed = -1;
  double duration = -1.0;           // [s] simulated; < 0 = until interrupted or the client left
  std::string truth_json;
  // faults, at simulated time [s]; < 0 = never
  double drop_rtde_at = -1.0, delay_at = -1.0, malformed_at = -1.0, gripper_gone_at = -1.0,
         tactile_stall_at = -1.0, protective_stop_at = -1.0;
  int delay_cycles = 3;
};

bool Due(double at, double t) { return at >= 0.0 && t + 1e-9 >= at; }

// one line per event on stderr
void Note(const std::string& line) { std::fprintf(stderr, "serve: %s\n", line.c_str()); }

std::uint16_t Port(int port, const char* name) {
  if (port < 0 || port > 65535) throw ConfigError(fmt::format("--{}: {} is not a TCP port (0..65535)", name, port));
  return static_cast<std::uint16_t>(port);
}

void RunServe(const ServeOptions& o) {
  SceneConfig scene = LoadScene(o.scene, o.set);
  if (!scene.experiment)
    throw ConfigError(o.scene + ": serve needs a scene with an 'experiment' block (scenes/stop/, scenes/dynamic/)");
  ExperimentConfig experiment = ExperimentConfigFromScene(scene);
  SimRobotConfig robot = experiment.robot;
  if (o.seed >= 0) robot.rig.seed = static_cast<std::uint64_t>(o.seed);
  robot.duration = o.duration >= 0.0 ? o.duration : 1e9;  // serve ends the episode itself
  robot.oracle = false;
  // one controller cycle is one UR control cycle of the scene (the rig's arm servo cycle)
  const double ur_rate_hz = robot.rig.control_rate_hz;
  const double period = 1.0 / ur_rate_hz;

  // lock-step: a second cell, built alike, takes over at the client's first command, so the episode's
  // physics starts from the state `slipsim run` starts from, whatever the client did while connecting
  // (its handshake and tactile baseline take a varying number of ticks)
  auto cell = std::make_unique<SimCell>(robot);
  cell->Connect();
  std::unique_ptr<SimCell> fresh;
  if (o.lock_step) {
    fresh = std::make_unique<SimCell>(robot);
    fresh->Connect();
  }
  // the simulated 2F-85 is activated from the start: its request registers say so (rACT 1, no go-to),
  // as its status does, so a client that finds it active (the URCap link) need not activate it
  hw::GripperRegisterBank bank;
  {
    hw::RobotiqGripperRequest activated;
    activated.r_gto = 0;
    std::uint8_t bytes[hw::kGripperBlockBytes] = {};
    hw::PackRobotiqRequest(activated, bytes);
    bank.WriteRequestBytes(0, bytes, sizeof(bytes));
  }
  bank.SetStatus(cell->gripper_status());

  hw::UrSimServerConfig ur_config;
  ur_config.bind_address = o.bind;
  ur_config.rtde_port = Port(o.rtde_port, "rtde-port");
  ur_config.primary_port = Port(o.primary_port, "primary-port");
  ur_config.secondary_port = Port(o.secondary_port, "secondary-port");
  ur_config.dashboard_port = Port(o.dashboard_port, "dashboard-port");
  ur_config.frequency_hz = ur_rate_hz;
  // the UR cycle of the scene: a CB3 at 125 Hz, an e-Series at 500 Hz (the client reckons the rates
  // it may ask for from the controller's version)
  if (std::abs(ur_rate_hz - 125.0) > 1e-9) {
    if (std::abs(ur_rate_hz - 500.0) > 1e-9)
      throw ConfigError(fmt::format("{}: UR cycle {} ms: the served UR is a CB3 (8 ms) or an e-Series (2 ms)", o.scene,
                                    1e3 / ur_rate_hz));
    ur_config.version = hw::UrControllerVersion{5, 11, 8, 112059};
  }
  ur_config.log = [](const std::string& line) { Note(line); };
  hw::UrSimServer ur(ur_config);
  ur.Start();
  hw::RobotiqUrcapServerConfig urcap_config;
  urcap_config.bind_address = o.bind;
  urcap_config.port = Port(o.urcap_port, "urcap-port");
  hw::RobotiqUrcapServer urcap(bank, urcap_config);
  hw::RobotiqModbusServer modbus(bank);
  hw::FingertipStreamServerConfig fingertip_config;
  fingertip_config.frame_period_ms = static_cast<int>(std::lround(1000.0 / robot.rig.tactile.frame_rate_hz));
  hw::FingertipStreamServer fingertips(fingertip_config);
  // machine-readable: one "name value" per line, then "ready"
  std::printf("rtde_port %d\nprimary_port %d\nsecondary_port %d\ndashboard_port %d\nurcap_port %d\n", ur.rtde_port(),
              ur.primary_port(), ur.secondary_port(), ur.dashboard_port(), urcap.port());
  std::printf("modbus_device %s\ntactile_device %s\nready\n", modbus.device_path().c_str(),
              fingertips.device_path().c_str());
  std::fflush(stdout);
  Note(fmt::format("{}: a UR cycle of {:.0f} Hz, {} (seed {}); bound to {}", o.scene, ur_rate_hz,
                   o.lock_step ? "lock-stepped to the client" : "real time", robot.rig.seed, o.bind));

  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  std::uint64_t request_writes = bank.request_writes();
  bool streaming = false;          // a client sends inputs (lock-step follows it)
  bool client_left = false;        // it stopped: real time from then, for `linger`
  double left_at = 0.0;            // [s] simulated
  double client_angle = 0.0, client_time = 0.0;  // truth at the last tick a client drove
  bool ur_dropped = false, malformed = false, gripper_gone = false, delayed = false, protective = false;
  Clock::time_point connected_since{};  // when the first RTDE client came (lock-step waits from then)
  bool connected = false;
  auto deadline = Clock::now();
  std::uint64_t inputs_at_publish = 0;  // input packages counted just before the latest publish
  std::size_t open_frames_sent = 0;     // of the episode cell's open-gripper frames, before it takes over
  auto publish = [&] {
    inputs_at_publish = ur.counters().rtde_inputs_received;
    bank.SetStatus(cell->gripper_status());
    if (cell->tactile_fresh() && !Due(o.tactile_stall_at, cell->time())) {
      // while a lock-stepped client captures its open-gripper baseline, it streams the frames the
      // episode's cell took its own baseline from (then that cell's last one), so both baselines
      // and the episode's first frame are the ones `slipsim run` has
      const std::vector<TactileFrame>* open = fresh && streaming ? &fresh->robot().baseline_frames() : nullptr;
      if (open && !open->empty()) {
        if (fingertips.Publish((*open)[std::min(open_frames_sent, open->size() - 1)])) ++open_frames_sent;
      } else {
        fingertips.Publish(cell->tactile_frame());
      }
    }
    ur.PublishState(cell->ArmState(0));
  };
  bool published_first = false;
  if (!o.lock_step) {
    publish();
    published_first = true;
  }
  while (!g_interrupted && !cell->ended()) {
    const double t = cell->time();  // the episode's clock (faults, duration)
    if (o.duration >= 0.0 && t + 1e-9 >= o.duration) break;
    if (client_left && t - left_at + 1e-9 >= o.linger) break;
    // faults due now
    if (!ur_dropped && Due(o.drop_rtde_at, t)) {
      Note(fmt::format("fault: every RTDE connection dropped at t = {:.3f} s", t));
      ur.DropRtdeClients();
      ur_dropped = true;
    }
    if (!malformed && Due(o.malformed_at, t)) {
      // a data package ('U') whose size covers its recipe id and 4 bytes: far short of the recipe
      Note(fmt::format("fault: a malformed RTDE data package (8 bytes) sent at t = {:.3f} s", t));
      ur.SendRawToRtdeClients({0x00, 0x08, 0x55, 0x01, 0xDE, 0xAD, 0xBE, 0xEF});
      malformed = true;
    }
    if (!gripper_gone && Due(o.gripper_gone_at, t)) {
      Note(fmt::format("fault: the gripper's Modbus serial link and URCap socket closed at t = {:.3f} s", t));
      modbus.Stop();
      urcap.Stop();
      gripper_gone = true;
    }
    if (!protective && Due(o.protective_stop_at, t)) {
      Note(fmt::format("fault: protective stop at t = {:.3f} s", t));
      ur.TriggerProtectiveStop();
      protective = true;
    }
    // lock-step: before a client streams inputs nothing moves; once one does, every cycle waits for it
    const std::uint64_t inputs_before = ur.counters().rtde_inputs_received;
    if (o.lock_step && !streaming && !client_left) {
      if (inputs_before > 0) {
        streaming = true;
        Note(fmt::format("client inputs: lock-step from t = {:.3f} s", t));
        if (!published_first) publish();
        published_first = true;
      }
      if (!connected && ur.counters().rtde_connections > 0) {
        connected = true;
        connected_since = Clock::now();
      }
      if (!streaming && connected &&
          std::chrono::duration<double>(Clock::now() - connected_since).count() > o.lock_step_timeout) {
        Note("a client reads without sending inputs (a dry run): real time");
        client_left = true;  // lock-step no longer applies
        left_at = 1e18;      // ...but it has not left: no linger
        publish();
        published_first = true;
        deadline = Clock::now();
      } else if (!streaming) {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
        continue;
      }
    }
    if (streaming) {
      const bool arrived = ur.WaitForInputs(o.lock_step_timeout);
      if (!arrived || ur.counters().rtde_inputs_received == inputs_at_publish) {
        Note(fmt::format("client inputs stopped at t = {:.3f} s: real time for {:.2f} s more", t, o.linger));
        streaming = false;
        client_left = true;
        left_at = t;
        deadline = Clock::now();
      }
    }
    if (!streaming) {
      deadline += std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(period));
      std::this_thread::sleep_until(deadline);
    }
    // the program's request and the gripper's, then one UR cycle
    const hw::UrProgramStep step = ur.StepProgram();
    const std::uint64_t writes = bank.request_writes();
    const bool gripper_changed = writes != request_writes;
    request_writes = writes;
    const hw::RobotiqGripperRequest request = bank.Request();
    const bool commands = step.motion != hw::UrMotion::kHold ||
                          (gripper_changed && request.r_act == 1 && request.r_gto == 1);
    if (fresh && commands) {
      Note(fmt::format("the client's first command at t = {:.3f} s ({}): the episode's physics starts here", cell->clock(),
                       step.motion != hw::UrMotion::kHold
                           ? std::string(step.motion == hw::UrMotion::kStop ? "stopj" : "servoj")
                           : fmt::format("gripper rPR {} rSP {} rFR {}", request.r_pr, request.r_sp, request.r_fr)));
      fresh->SetClockOffset(cell->clock());
      cell = std::move(fresh);
    }
    if (step.state == hw::UrProgramState::kWatchdogStop) cell->StopArm();
    cell->Tick(step.motion, step.q, gripper_changed, request);
    if (ur.counters().rtde_inputs_received != inputs_at_publish) {
      client_angle = cell->Summary().final_angle;
      client_time = cell->time();
    }
    if (!delayed && Due(o.delay_at, cell->time())) {
      Note(fmt::format("fault: the state package of t = {:.3f} s delayed by {} cycles", cell->time(), o.delay_cycles));
      std::this_thread::sleep_for(std::chrono::duration<double>(o.delay_cycles * period));
      delayed = true;
    }
    publish();
  }
  const hw::UrSimServerCounters counters = ur.counters();
  ur.Stop();
  urcap.Stop();
  modbus.Stop();
  fingertips.Stop();
  const SimCellSummary s = cell->Summary();
  Note(fmt::format("ended at t = {:.3f} s: arm {}, gripper {} (gPO {}), {} motion commands executed, {} watchdog stops{}",
                   s.duration, s.arm_stopped ? "stopped" : "not stopped", s.gripper_closed ? "closed" : "not closed",
                   s.gripper_position, counters.motion_commands_executed, counters.watchdog_stops,
                   s.failed ? ", physics failed: " + s.failure : std::string()));
  if (!o.truth_json.empty()) {
    nlohmann::json j = nlohmann::json::parse(SimCellSummaryJson(s));
    j["scene"] = scene.name;
    j["seed"] = robot.rig.seed;
    j["client_end_s"] = client_time;
    j["client_final_angle_deg"] = client_angle * 180.0 / M_PI;
    j["motion_commands_executed"] = counters.motion_commands_executed;
    j["programs_accepted"] = counters.programs_accepted;
    j["watchdog_stops"] = counters.watchdog_stops;
    j["rtde_inputs_received"] = counters.rtde_inputs_received;
    std::ofstream out(o.truth_json);
    if (!out) throw ConfigError(o.truth_json + ": cannot write the truth summary (does the folder exist?)");
    out << j.dump(2) << "\n";
  }
  if (s.failed) throw CLI::RuntimeError(1);
}

}  // namespace

void AddServeCommand(CLI::App& app) {
  auto o = std::make_shared<ServeOptions>();
  auto* cmd = app.add_subcommand(
      "serve", "The simulator behind the robot's own protocols (RTDE, URScript, dashboard, URCap, Modbus RTU, fingertips)");
  cmd->add_option("scene", o->scene, "Experiment scene (YAML, scenes/stop/ or scenes/dynamic/)")->required();
  cmd->add_option("--set", o->set, "Override a scene key: dotted.key=value");
  cmd->add_option("--bind", o->bind, "Address every server listens on (default 127.0.0.1: this machine only)");
  cmd->add_option("--rtde-port", o->rtde_port, "RTDE port (0 = the OS picks; printed)");
  cmd->add_option("--primary-port", o->primary_port, "Primary URScript port (0 = the OS picks)");
  cmd->add_option("--secondary-port", o->secondary_port, "Secondary URScript port (0 = the OS picks)");
  cmd->add_option("--dashboard-port", o->dashboard_port, "Dashboard port (0 = the OS picks)");
  cmd->add_option("--urcap-port", o->urcap_port, "Robotiq URCap gripper socket (0 = the OS picks)");
  cmd->add_flag("--lock-step", o->lock_step,
                "Advance one UR cycle per client input package (a motion client); otherwise real time");
  cmd->add_option("--lock-step-timeout-s", o->lock_step_timeout,
                  "How long a lock-stepped cycle waits for the client before real time takes over [s]")
      ->check(CLI::Range(0.01, 60.0));
  cmd->add_option("--linger-s", o->linger, "Simulated seconds served after the client stopped, then exit")
      ->check(CLI::Range(0.0, 60.0));
  cmd->add_option("--seed", o->seed, "Override the scene's seed")->check(CLI::NonNegativeNumber);
  cmd->add_option("--duration", o->duration, "End after this much simulated time [s] (default: when the client left)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--truth-json", o->truth_json,
                  "Write the ground truth at exit: final angle, requests, arm stopped, gripper closed");
  cmd->add_option("--fault-drop-rtde-at", o->drop_rtde_at, "Fault: close every RTDE connection at this episode time [s]");
  cmd->add_option("--fault-malformed-at", o->malformed_at, "Fault: send a malformed RTDE package at this time [s]");
  cmd->add_option("--fault-delay-at", o->delay_at, "Fault: hold one state package back by --fault-delay-cycles [s]");
  cmd->add_option("--fault-delay-cycles", o->delay_cycles, "Cycles the delayed package is held back")
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--fault-gripper-gone-at", o->gripper_gone_at,
                  "Fault: close the gripper's serial link (and URCap socket) at this time [s]");
  cmd->add_option("--fault-tactile-stall-at", o->tactile_stall_at, "Fault: the tactile stream stops at this time [s]");
  cmd->add_option("--fault-protective-stop-at", o->protective_stop_at, "Fault: a protective stop at this time [s]");
  AddObjectDefaultsOptions(cmd);
  cmd->callback([o] { RunServe(*o); });
}

}  // namespace slip::cli
