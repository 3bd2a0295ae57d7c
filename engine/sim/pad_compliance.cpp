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
  // the pad alone: its law, exactly; a skin in series takes part of the compression, so less force
  const double pad_only = PadForce(pad, compression);
  if (surface.max_compression <= 0.0) return pad_only;
  const double f_max = pad.max_force;
  if (compression >= SeriesCompression(pad, surface, f_max)) return f_max;
  // the compression grows monotonically with the force: Newton's steps inside a shrinking bracket
  // [lo, hi], a bisection where a step would leave it, to 1e-9 N
  double lo = 0.0, hi = pad_only, f = pad_only;
  for (int i = 0; i < 100; ++i) {
    const double error = SeriesCompression(pad, surface, f) - compression;  // [m]
    (error < 0.0 ? lo : hi) = f;
    const double pad_slope = f <= pad.knee_force ? pad.soft_length / (pad.force_scale + f) : pad.stiff_length / f;
    const double skin_slope = surface.max_compression / surface.force_scale * std::exp(-f / surface.force_scale);
    double next = f - error / (pad_slope + skin_slope);  // [N]
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - f) < 1e-9 || hi - lo < 1e-9) return next;
    f = next;
  }
  return f;
}

}  // namespace slip
