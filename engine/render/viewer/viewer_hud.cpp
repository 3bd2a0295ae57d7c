// The viewer's HUD: simulation controls, scene/object/target/controller choice, the keyboard
// mode, the tactile heat maps and dynamic channels, the angle plot and the results table.

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "engine/core/config_error.h"
#include "engine/render/viewer/angle_plot.h"
#include "engine/render/viewer/tactile_heatmap.h"
#include "engine/render/viewer/viewer_state.h"

namespace slip::viewer {
namespace {

constexpr double kDeg = 180.0 / M_PI;

bool StringCombo(const char* label, int* index, const std::vector<std::string>& items,
                 const std::function<std::string(const std::string&)>& name = {}) {
  bool changed = false;
  const std::string preview = *index >= 0 && *index < static_cast<int>(items.size())
                                  ? (name ? name(items[*index]) : items[*index])
                                  : std::string("(scene's own)");
  if (ImGui::BeginCombo(label, preview.c_str())) {
    for (int i = 0; i < static_cast<int>(items.size()); ++i) {
      const bool selected = i == *index;
      if (ImGui::Selectable((name ? name(items[i]) : items[i]).c_str(), selected)) {
        changed = i != *index;
        *index = i;
      }
      if (selected) ImGui::SetItemDefaultFocus();
    }
    ImGui::EndCombo();
  }
  return changed;
}

void SimulationPanel(ViewerState& s) {
  ScenePlayer& p = *s.player;
  ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(380, 0), ImGuiCond_FirstUseEver);
  ImGui::Begin("Simulation");
  ImGui::PushItemWidth(230.0f);
  // play, pause, step, speed, reset
  if (ImGui::Button(s.paused ? "Play (space)" : "Pause (space)")) s.paused = !s.paused;
  ImGui::SameLine();
  if (ImGui::Button("Step (.)")) s.step_once = true;
  ImGui::SameLine();
  if (ImGui::Button("Reset (R)")) {
    p.Reset();
    s.recorded_episode = false;
  }
  ImGui::SliderFloat("speed", &s.speed, 0.1f, 1.0f, "x%.2f");
  ImGui::Text("t %.2f / %.1f s   %.2fx real time   %.0f frames/s%s", p.time(), p.duration(), s.real_time_factor,
              ImGui::GetIO().Framerate, p.finished() ? "\nepisode over: R restarts" : "");

  // scene, object, target, controller: each restarts the episode
  ImGui::Separator();
  try {
    if (StringCombo("scene", &s.scene_index, s.scenes,
                    [](const std::string& f) { return std::filesystem::path(f).stem().string(); }))
      OpenScene(s, s.scenes[s.scene_index]);
    if (StringCombo("object", &s.object_index, s.objects)) OpenScene(s, s.scene_file);
    if (p.experiment()) {
      ImGui::SliderFloat("target", &s.target_deg, 20.0f, 170.0f, "%.0f deg");
      if (ImGui::IsItemDeactivatedAfterEdit()) {
        s.player->SetTarget(s.target_deg / kDeg);
        s.recorded_episode = false;
      }
      if (StringCombo("controller", &s.controller_index, s.controllers))
        ChooseController(s, s.controllers[s.controller_index]);
      ImGui::SameLine();
      ImGui::Checkbox("live", &s.swap_live);
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip("swap the controller between two ticks instead of restarting the episode\n"
                          "(a stopper swapped in mid-slip starts its grasp procedure from its first phase)");
    }
  } catch (const ConfigError& e) {
    s.message = e.what();
  }
  ImGui::Text("object %s%s", s.object.c_str(), s.player->free_slip() ? "   free slip (pick a controller to stop it)" : "");

  // camera
  ImGui::Separator();
  const char* framings[] = {"grasp", "side", "overview"};
  for (int i = 0; i < 3; ++i) {
    if (i) ImGui::SameLine();
    if (ImGui::RadioButton(framings[i], s.framing == framings[i])) {
      s.framing = framings[i];
      ResetCamera(s);
    }
  }
  ImGui::SameLine();
  ImGui::Checkbox("follow (F)", &s.follow);
  ImGui::TextDisabled("drag: orbit, right/shift drag: pan, wheel: zoom, P: screenshot, H: HUD");

  // the robot as the controller sees it
  if (const Experiment* e = p.experiment()) {
    ImGui::Separator();
    const Observation& obs = e->observation();
    const ControllerTelemetry& tel = e->controller().Telemetry();
    ImGui::Text("%s  phase %s", e->config().controller.c_str(), ControllerPhaseName(tel.phase));
    ImGui::Text("gripper gPO %d  gOBJ %d   tool rotation %.1f deg", obs.gripper.g_po, obs.gripper.g_obj,
                obs.tool_rotation * kDeg);
    const SlipRigTruth& truth = e->rig().truth();
    ImGui::Text("pad forces %.2f / %.2f N", truth.normal_force[0], truth.normal_force[1]);
  }
  if (!s.message.empty()) {
    ImGui::Separator();
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(ImVec4(1, 0.6f, 0.4f, 1), "%s", s.message.c_str());
    ImGui::PopTextWrapPos();
  }
  ImGui::PopItemWidth();
  ImGui::End();
}

void KeyboardPanel(ViewerState& s) {
  const Experiment* e = s.player->experiment();
  if (!e || e->config().controller != "keyboard") return;
  ImGui::SetNextWindowPos(ImVec2(10, 430), ImGuiCond_FirstUseEver);
  ImGui::Begin("Keyboard mode");
  ImGui::TextWrapped("You are the controller: grasp (G), open a few units (Down), give the slope (S), then close "
                     "(Up, or G) when you think the object will come to rest at the target.");
  if (ImGui::Button("grasp (G)")) KeyboardKey(s, GLFW_KEY_G);
  ImGui::SameLine();
  if (ImGui::Button("open 1 (Down)")) KeyboardKey(s, GLFW_KEY_DOWN);
  ImGui::SameLine();
  if (ImGui::Button("close 1 (Up)")) KeyboardKey(s, GLFW_KEY_UP);
  if (ImGui::Button("wrist - (Left)")) KeyboardKey(s, GLFW_KEY_LEFT);
  ImGui::SameLine();
  if (ImGui::Button("wrist + (Right)")) KeyboardKey(s, GLFW_KEY_RIGHT);
  ImGui::SameLine();
  if (ImGui::Button("slope (S)")) KeyboardKey(s, GLFW_KEY_S);
  ImGui::End();
}

void TactilePanel(ViewerState& s) {
  const Experiment* e = s.player->experiment();
  if (!e) return;
  const Observation& obs = e->observation();
  ImGui::SetNextWindowPos(ImVec2(ImGui::GetIO().DisplaySize.x - 330, 10), ImGuiCond_FirstUseEver);
  ImGui::Begin("Tactile");
  static float full_scale = 200.0f;
  for (int pad = 0; pad < 2; ++pad) {
    if (pad) ImGui::SameLine(0, 30);
    ImGui::BeginGroup();
    ImGui::Text("pad %d", pad);
    TactileHeatmap(obs.tactile, obs.tactile_baseline, pad, 28.0f, full_scale);
    ImGui::EndGroup();
  }
  ImGui::SliderFloat("full scale", &full_scale, 50.0f, 3000.0f, "%.0f counts");
  // the dynamic channels: the latest values and their history (one value per tick)
  static std::vector<float> history[2];
  static double last_time = -1.0;
  if (obs.time != last_time) {
    for (int pad = 0; pad < 2; ++pad) {
      history[pad].push_back(static_cast<float>(obs.tactile.d[pad]));
      if (history[pad].size() > 300) history[pad].erase(history[pad].begin());
    }
    last_time = obs.time;
  }
  for (int pad = 0; pad < 2; ++pad) {
    char label[48];
    std::snprintf(label, sizeof(label), "d%d %6d", pad, obs.tactile.d[pad]);
    ImGui::PlotLines(label, history[pad].data(), static_cast<int>(history[pad].size()), 0, nullptr, -2000.0f, 2000.0f,
                     ImVec2(230, 45));
  }
  ImGui::End();
}

void AnglePanel(ViewerState& s) {
  const Experiment* e = s.player->experiment();
  if (!e) return;
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(display.x - 550, display.y - 320), ImGuiCond_FirstUseEver);
  ImGui::Begin("Angle");
  const double target = s.player->free_slip() ? NAN : s.player->experiment_config()->target;
  AnglePlot(e->record(), e->controller().Telemetry(), target, s.player->tick());
  ImGui::End();
}

void ResultsPanel(ViewerState& s) {
  if (s.results.empty()) return;
  ImGui::SetNextWindowPos(ImVec2(400, 10), ImGuiCond_FirstUseEver);
  ImGui::Begin("Results");
  if (ImGui::BeginTable("results", 5, ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg)) {
    for (const char* h : {"object", "controller", "target", "final", "offset"}) ImGui::TableSetupColumn(h);
    ImGui::TableHeadersRow();
    for (auto it = s.results.rbegin(); it != s.results.rend(); ++it) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(it->object.c_str());
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(it->controller.c_str());
      ImGui::TableNextColumn();
      ImGui::Text("%.0f", it->target * kDeg);
      ImGui::TableNextColumn();
      ImGui::Text("%.1f", it->final_angle * kDeg);
      ImGui::TableNextColumn();
      ImGui::TextColored(std::abs(it->offset * kDeg) < 8.0 ? ImVec4(0.5f, 1, 0.5f, 1) : ImVec4(1, 0.6f, 0.4f, 1),
                         "%+.1f deg%s", it->offset * kDeg, it->stopped ? "" : " (no stop)");
    }
    ImGui::EndTable();
  }
  if (ImGui::Button("clear")) s.results.clear();
  ImGui::End();
}

}  // namespace

void DrawHud(ViewerState& s) {
  SimulationPanel(s);
  KeyboardPanel(s);
  TactilePanel(s);
  AnglePanel(s);
  ResultsPanel(s);
}

}  // namespace slip::viewer
