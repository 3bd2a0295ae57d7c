#include "engine/render/viewer/tactile_heatmap.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace slip::viewer {
namespace {

// black -> red -> yellow -> white
ImU32 Heat(float x) {
  x = std::clamp(x, 0.0f, 1.0f);
  const float r = std::min(1.0f, 3.0f * x), g = std::clamp(3.0f * x - 1.0f, 0.0f, 1.0f),
              b = std::clamp(3.0f * x - 2.0f, 0.0f, 1.0f);
  return ImGui::ColorConvertFloat4ToU32(ImVec4(r, g, b, 1.0f));
}

}  // namespace

void TactileHeatmap(const TactileFrame& frame, const TactileFrame& baseline, int pad, float cell, float full_scale) {
  // rows along the pad (7), columns across it (4); index = pad * 28 + row * 4 + col
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  for (int row = 0; row < 7; ++row)
    for (int col = 0; col < 4; ++col) {
      const int k = pad * kTaxelsPerPad + row * 4 + col;
      const float above = static_cast<float>(frame.s[k]) - static_cast<float>(baseline.s[k]);
      const ImVec2 a(origin.x + static_cast<float>(col) * cell, origin.y + static_cast<float>(row) * cell);
      const ImVec2 b(a.x + cell - 2.0f, a.y + cell - 2.0f);
      draw->AddRectFilled(a, b, Heat(above / full_scale), 2.0f);
      if (cell >= 26.0f) {
        char text[16];
        if (std::abs(above) >= 1000.0f)
          std::snprintf(text, sizeof(text), "%.1fk", above / 1000.0f);
        else
          std::snprintf(text, sizeof(text), "%.0f", above);
        draw->AddText(ImVec2(a.x + 2, a.y + 2), above > 0.6f * full_scale ? IM_COL32(0, 0, 0, 255) : IM_COL32(200, 200, 200, 255), text);
      }
    }
  ImGui::Dummy(ImVec2(4 * cell, 7 * cell));
}

}  // namespace slip::viewer
