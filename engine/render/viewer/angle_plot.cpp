#include "engine/render/viewer/angle_plot.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace slip::viewer {
namespace {
constexpr double kDeg = 180.0 / M_PI;
constexpr ImU32 kTruth = IM_COL32(240, 240, 240, 255), kEstimate = IM_COL32(90, 200, 255, 255),
                kPrediction = IM_COL32(255, 170, 40, 255), kBand = IM_COL32(255, 170, 40, 70),
                kTarget = IM_COL32(120, 255, 120, 200), kGrid = IM_COL32(255, 255, 255, 30);
}  // namespace

void AnglePlot(const std::vector<ExperimentSample>& record, const ControllerTelemetry& telemetry, double target,
               double tick, const AnglePlotStyle& style) {
  // axes: the last `window` seconds up to now on the left 80 %, the prediction's horizon (0.2 s)
  // magnified on the right 20 %
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 o = ImGui::GetCursorScreenPos();
  const float w = style.width, h = style.height;
  const double now = record.empty() ? 0.0 : record.back().time;
  const double ahead = kPredictionHorizon * 0.01;
  const double t0 = now - style.window;
  auto X = [&](double t) {
    if (t <= now) return o.x + static_cast<float>((t - t0) / style.window) * 0.8f * w;
    return o.x + 0.8f * w + static_cast<float>((t - now) / ahead) * 0.2f * w;
  };
  auto Y = [&](double rad) {
    const double d = std::clamp(rad * kDeg, style.min_deg, style.max_deg);
    return o.y + h - static_cast<float>((d - style.min_deg) / (style.max_deg - style.min_deg)) * h;
  };
  draw->AddRectFilled(o, ImVec2(o.x + w, o.y + h), IM_COL32(20, 22, 26, 255));
  for (int deg = 0; deg <= 180; deg += 30) {
    const float y = Y(deg / kDeg);
    draw->AddLine(ImVec2(o.x, y), ImVec2(o.x + w, y), kGrid);
    char text[8];
    std::snprintf(text, sizeof(text), "%d", deg);
    draw->AddText(ImVec2(o.x + 2, y - 13), IM_COL32(160, 160, 160, 255), text);
  }
  if (!std::isnan(target)) draw->AddLine(ImVec2(o.x, Y(target)), ImVec2(o.x + w, Y(target)), kTarget, 1.5f);
  draw->AddLine(ImVec2(X(now), o.y), ImVec2(X(now), o.y + h), kGrid);

  // history: truth and estimate
  std::vector<ImVec2> truth, estimate;
  const int stride = std::max(1, static_cast<int>(record.size() / 1500));
  for (size_t i = 0; i < record.size(); i += stride) {
    const ExperimentSample& s = record[i];
    if (s.time < t0) continue;
    truth.emplace_back(X(s.time), Y(s.angle));
    if (!std::isnan(s.estimate)) estimate.emplace_back(X(s.time), Y(s.estimate));
  }
  if (estimate.size() > 1) draw->AddPolyline(estimate.data(), static_cast<int>(estimate.size()), kEstimate, 0, 1.5f);
  if (truth.size() > 1) draw->AddPolyline(truth.data(), static_cast<int>(truth.size()), kTruth, 0, 2.0f);

  // the prediction v[0..19] ahead of now (10 ms per step) and its band, in the angle the
  // controller compares with the target (the plotted one)
  if (telemetry.has_prediction && !record.empty()) {
    const double shift = 0.0;
    if (telemetry.has_band)
      for (int k = 0; k + 1 < kPredictionHorizon; ++k) {
        const double ta = now + 0.01 * (k + 1), tb = now + 0.01 * (k + 2);
        const ImVec2 quad[4] = {ImVec2(X(ta), Y(telemetry.lower95[k] + shift)), ImVec2(X(tb), Y(telemetry.lower95[k + 1] + shift)),
                                ImVec2(X(tb), Y(telemetry.upper95[k + 1] + shift)), ImVec2(X(ta), Y(telemetry.upper95[k] + shift))};
        draw->AddConvexPolyFilled(quad, 4, kBand);
      }
    std::vector<ImVec2> pred;
    for (int k = 0; k < kPredictionHorizon; ++k) pred.emplace_back(X(now + 0.01 * (k + 1)), Y(telemetry.prediction[k] + shift));
    draw->AddPolyline(pred.data(), static_cast<int>(pred.size()), kPrediction, 0, 2.0f);
  }
  (void)tick;
  ImGui::Dummy(ImVec2(w, h));

  // legend and numbers
  const double angle = record.empty() ? NAN : record.back().angle;
  ImGui::TextColored(ImVec4(0.94f, 0.94f, 0.94f, 1), "truth %.1f deg", angle * kDeg);
  ImGui::SameLine();
  ImGui::TextColored(ImVec4(0.35f, 0.78f, 1, 1), " estimate");
  ImGui::SameLine();
  ImGui::TextColored(ImVec4(1, 0.67f, 0.16f, 1), " prediction v[0..19], 95%% band");
  if (!std::isnan(target))
    ImGui::TextColored(ImVec4(0.47f, 1, 0.47f, 1), "target %.0f deg, offset %+.1f deg", target * kDeg,
                       (angle - target) * kDeg);
}

}  // namespace slip::viewer
