#include "engine/sim/pad_compliance.h"

#include <algorithm>
#include <cmath>

namespace slip {
double PadForce(const PadComplianceConfig& c, double compression) {
  if (compression <= 0.0) return 0.0;
  const double knee = c.knee_compression();
  const double f = compression <= knee ? c.force_scale * std::expm1(compression / c.soft_length)
                                       : c.knee_force * std::exp((compression - knee) / c.stiff_length);
  return std::min(c.max_force, f);
}

double PadCompression(const PadComplianceConfig& c, double force) {
  if (force <= 0.0) return 0.0;
  const double f = std::min(force, c.max_force);
  if (f <= c.knee_force) return c.soft_length * std::log1p(f / c.force_scale);
  return c.knee_compression() + c.stiff_length * std::log(f / c.knee_force);
}

double SeriesCompression(const PadComplianceConfig& pad, const SurfaceComplianceConfig& surface, double force) {
  if (force <= 0.0) return 0.0;
  const double skin = surface.max_compression > 0.0
                          ? surface.max_compression * (1.0 - std::exp(-force / surface.force_scale))
                          : 0.0;
  return PadCompression(pad, force) + skin;
}

double SeriesForce(const PadComplianceConfig& pad, const SurfaceComplianceConfig& surface, double compression) {
  if (compression <= 0.0) return 0.0;
  const double f_max = pad.max_force;
  if (compression >= SeriesCompression(pad, surface, f_max)) return f_max;
  // the compression grows monotonically with the force: bisection to 1e-9 N
  double lo = 0.0, hi = f_max;
  for (int i = 0; i < 60 && hi - lo > 1e-9; ++i) {
    const double mid = 0.5 * (lo + hi);
    (SeriesCompression(pad, surface, mid) < compression ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace slip
