#include "engine/dpm/dpm_demonstration.h"

namespace slip {

TactileFrame DpmDemonstration::Frame(int i) const {
  TactileFrame f;
  f.time = time[i];
  f.s = static_frames[i];
  f.d = dynamic_frames[i];
  return f;
}

TactileFrame DpmDemonstration::BaselineFrame() const {
  TactileFrame f;
  f.s = baseline;
  return f;
}

}  // namespace slip
