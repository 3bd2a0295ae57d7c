#include "engine/core/rubber_pad_friction.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace slip {

double SlidingFrictionRatio(const RubberPadFriction& law, double slip_speed) {
  return law.kinetic_ratio + law.rate_strengthening * std::log1p(std::abs(slip_speed) / law.reference_speed);
}

double PadTorsionPerNewton(const RubberPadFriction& law, double static_friction, double patch_mean_radius,
                           const PadPatchLoad& load, bool limit_surface) {
  const double ratio = load.sticking ? 1.0 : SlidingFrictionRatio(law, load.spin_rate * patch_mean_radius);
  const double mu = static_friction * ratio;
  double share = 1.0;  // what the shear leaves of the patch for torsion
  if (limit_surface) {
    const double capacity = mu * load.normal_force;
    const double used = capacity > 0.0 ? std::min(1.0, std::abs(load.tangential_load) / capacity) : 1.0;
    share = std::sqrt(1.0 - used * used);
  }
  return mu * patch_mean_radius * share;
}

void CheckRubberPadFriction(const RubberPadFriction& law) {
  auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("rubber pad friction: ") + what);
  };
  require(std::isfinite(law.kinetic_ratio) && law.kinetic_ratio > 0.0 && law.kinetic_ratio <= 1.0,
          "kinetic_ratio must be in (0, 1]");
  require(std::isfinite(law.rate_strengthening) && law.rate_strengthening >= 0.0, "rate_strengthening must be >= 0");
  require(std::isfinite(law.reference_speed) && law.reference_speed > 0.0, "reference_speed must be > 0 [m/s]");
}

}  // namespace slip
