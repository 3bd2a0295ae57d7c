#include "engine/tactile/tactile_settings.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace slip {
namespace {

void Require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("tactile settings: ") + what);
}

bool Finite(double v) { return std::isfinite(v); }

}  // namespace

void CheckTactileSettings(const TactileSettings& s) {
  // layout
  Require(s.layout.rows >= 1 && s.layout.cols >= 1 && s.layout.rows * s.layout.cols == kTaxelsPerPad,
          "layout rows * cols must be 28");
  for (const auto& c : s.layout.centre) Require(c.allFinite(), "taxel centres must be finite");

  // elastomer
  Require(Finite(s.elastomer.stiffness) && s.elastomer.stiffness > 0.0, "elastomer stiffness must be > 0");
  Require(Finite(s.elastomer.contact_reach) && s.elastomer.contact_reach >= 0.0, "contact reach must be >= 0");
  for (double k : s.elastomer.spread_kernel) Require(Finite(k) && k >= 0.0, "spread kernel weights must be >= 0");
  Require(s.elastomer.spread_kernel[4] > 0.0, "spread kernel centre must be > 0");

  // static counts
  Require(Finite(s.counts.baseline) && s.counts.baseline >= 0.0 && s.counts.baseline <= 65535.0,
          "baseline must lie in [0, 65535] counts");
  Require(Finite(s.counts.baseline_spread) && s.counts.baseline_spread >= 0.0, "baseline spread must be >= 0");
  Require(Finite(s.counts.gain) && s.counts.gain > 0.0, "static gain must be > 0");
  Require(Finite(s.counts.noise_sigma) && s.counts.noise_sigma >= 0.0, "static noise sigma must be >= 0");

  // dynamic channel
  const DynamicSettings& d = s.dynamic;
  Require(Finite(d.force_highpass_hz) && d.force_highpass_hz > 0.0, "force high-pass must be > 0 Hz");
  Require(Finite(d.force_gain) && d.force_gain >= 0.0, "dynamic force gain must be >= 0");
  Require(Finite(d.slip_gain) && d.slip_gain >= 0.0, "dynamic slip gain must be >= 0");
  Require(Finite(d.patch_radius) && d.patch_radius >= 0.0, "patch radius must be >= 0");
  Require(Finite(d.texture_low_hz) && d.texture_low_hz > 0.0, "texture band low edge must be > 0 Hz");
  Require(Finite(d.texture_high_hz) && d.texture_high_hz > d.texture_low_hz,
          "texture band high edge must exceed the low edge");
  Require(Finite(d.noise_sigma) && d.noise_sigma >= 0.0, "dynamic noise sigma must be >= 0");

  // rates
  Require(Finite(s.input_rate_hz) && s.input_rate_hz > 0.0, "input rate must be > 0 Hz");
  Require(Finite(s.frame_rate_hz) && s.frame_rate_hz > 0.0 && s.frame_rate_hz <= s.input_rate_hz,
          "frame rate must lie in (0, input rate]");
  Require(Finite(s.static_refresh_hz) && s.static_refresh_hz > 0.0 && s.static_refresh_hz <= s.input_rate_hz,
          "static refresh rate must lie in (0, input rate]");
}

}  // namespace slip
