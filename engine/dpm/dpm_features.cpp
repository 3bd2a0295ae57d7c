#include "engine/dpm/dpm_input.h"

#include <array>

#include "engine/dpm/patch_moments.h"

namespace slip {

int DpmFeatureCount(DpmInput input) noexcept {
  return input == DpmInput::kTaxels ? kFrameTaxels + kTactilePads : kTactilePads + 4 * kTactilePads;
}

const char* DpmInputLayout(DpmInput input) noexcept {
  return input == DpmInput::kTaxels ? "s_minus_baseline[56],d[2];counts;window=5;horizon=20"
                                    : "d[2],patch_moments[2x(cos,sin,cx_mm,cy_mm)];window=5;horizon=20";
}

const char* DpmInputName(DpmInput input) noexcept {
  return input == DpmInput::kTaxels ? "taxels" : "patch_moments";
}

std::optional<DpmInput> DpmInputFromName(const std::string& name) {
  for (DpmInput input : {DpmInput::kTaxels, DpmInput::kPatchMoments})
    if (name == DpmInputName(input)) return input;
  return std::nullopt;
}

std::optional<DpmInput> DpmInputFromLayout(const std::string& layout) {
  for (DpmInput input : {DpmInput::kTaxels, DpmInput::kPatchMoments})
    if (layout == DpmInputLayout(input)) return input;
  return std::nullopt;
}

double DpmFeatureScaleFloor(DpmInput input, int index) noexcept {
  if (input == DpmInput::kTaxels || index < kTactilePads) return 1.0;
  return (index - kTactilePads) % 4 < 2 ? 1.0 : PatchTaxelPitchMm();
}

void DpmFrameFeatures(DpmInput input, const TactileFrame& frame, const TactileFrame& baseline, float* out) noexcept {
  std::array<float, kFrameTaxels> counts;
  for (int i = 0; i < kFrameTaxels; ++i)
    counts[i] = static_cast<float>(static_cast<int>(frame.s[i]) - static_cast<int>(baseline.s[i]));
  if (input == DpmInput::kTaxels) {
    for (int i = 0; i < kFrameTaxels; ++i) out[i] = counts[i];
    for (int p = 0; p < kTactilePads; ++p) out[kFrameTaxels + p] = static_cast<float>(frame.d[p]);
    return;
  }
  for (int p = 0; p < kTactilePads; ++p) out[p] = static_cast<float>(frame.d[p]);
  for (int p = 0; p < kTactilePads; ++p) {
    const PatchMoments m = ComputePatchMoments(&counts[static_cast<size_t>(p) * kTaxelsPerPad]);
    float* f = out + kTactilePads + 4 * p;
    f[0] = static_cast<float>(m.anisotropy_cos);
    f[1] = static_cast<float>(m.anisotropy_sin);
    f[2] = static_cast<float>(m.centroid_x);
    f[3] = static_cast<float>(m.centroid_y);
  }
}

}  // namespace slip
