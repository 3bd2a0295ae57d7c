#include "engine/sim/pad_compliance.h"

#include <algorithm>
#include <cmath>

namespace slip {

double PadForce(const PadComplianceConfig& c, double compression) {
  const double d = std::clamp(compression, 0.0, c.max_compression);
  return c.linear_stiffness * d + c.cubic_stiffness * d * d * d;
}

double PadCompression(const PadComplianceConfig& c, double force) {
  if (force <= 0.0) return 0.0;
  if (force >= PadForce(c, c.max_compression)) return c.max_compression;
  // the force is monotonic in the compression: Newton from the cubic estimate converges fast
  double d = std::cbrt(force / c.cubic_stiffness);
  for (int i = 0; i < 50; ++i) {
    const double f = PadForce(c, d) - force;
    const double df = c.linear_stiffness + 3.0 * c.cubic_stiffness * d * d;
    const double step = f / df;
    d = std::clamp(d - step, 0.0, c.max_compression);
    if (std::abs(step) < 1e-15) break;
  }
  return d;
}

}  // namespace slip
