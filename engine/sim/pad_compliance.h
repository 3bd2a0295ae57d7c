#pragma once
// The compliance between the 2F-85's finger drive and the object's surface: the silicone pad
// in series with the object's own surface (a soft skin that saturates: delta = d_max (1 -
// exp(-F / F1)); rigid objects: none). The pad stiffens exponentially, softly up to a knee force
// (F = F0 (exp(delta / d_soft) - 1): one unit of opening, 0.187 mm per finger, changes the force
// by 1.3x, up to 1.4x near 1 N) and steeply beyond (F = F_knee exp((delta - d_knee) / d_stiff)). So "full grasp with
// 235 N, then open n units" passes the knee within about 3 units and then lowers the force finely
// (1.3x per unit) to a fraction of a newton by n = 15, as the paper's 0..15 unit openings need.

#include <cmath>

namespace slip {

struct PadComplianceConfig {
  double force_scale = 0.3;          // F0 [N]
  double soft_length = 0.000713;     // d_soft [m]: 0.187 mm multiplies the force by 1.3
  double knee_force = 8.0;           // F_knee [N]
  double stiff_length = 0.000135;    // d_stiff [m]: 0.187 mm multiplies the force by 4
  double max_force = 400.0;          // the law is capped here (the pad bottoms out) [N]

  double knee_compression() const { return soft_length * std::log1p(knee_force / force_scale); }  // [m]
};

struct SurfaceComplianceConfig {
  double max_compression = 0.0;      // d_max [m]; 0 = rigid surface
  double force_scale = 10.0;         // F0 [N]
};

/// Pad alone [N]: the soft then stiff exponential law above, capped at max_force, 0 below.
double PadForce(const PadComplianceConfig& pad, double compression);
/// Its inverse [m].
double PadCompression(const PadComplianceConfig& pad, double force);
/// Compression [m] of pad + surface in series at a normal force [N].
double SeriesCompression(const PadComplianceConfig& pad, const SurfaceComplianceConfig& surface, double force);
/// Normal force [N] of pad + surface in series at a total compression [m] (inverse of the above).
double SeriesForce(const PadComplianceConfig& pad, const SurfaceComplianceConfig& surface, double compression);

}  // namespace slip
