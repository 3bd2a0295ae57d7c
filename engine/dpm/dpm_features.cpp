#include "engine/dpm/dpm_model.h"

namespace slip {

void DpmFrameFeatures(const TactileFrame& frame, const TactileFrame& baseline, float* out) noexcept {
  for (int i = 0; i < kFrameTaxels; ++i)
    out[i] = static_cast<float>(static_cast<int>(frame.s[i]) - static_cast<int>(baseline.s[i]));
  for (int p = 0; p < kTactilePads; ++p) out[kFrameTaxels + p] = static_cast<float>(frame.d[p]);
}

}  // namespace slip
