#pragma once
// The compliance between the 2F-85's finger drive and the object's surface: the silicone pad,
// stiffening exponentially as it compresses (F = F0 (exp(delta / delta0) - 1), foam-like), in
// series with the object's own surface (a soft skin that saturates: delta = d_max (1 - exp(-F /
// F1)); rigid objects: none). Each unit of opening (0.187 mm per finger) then lowers the force by
// the same ratio (about 1.5x), so "full grasp, then open n units" goes gradually from the full
// 235 N to a fraction of a newton over the paper's n = 0..15.

namespace slip {

struct PadComplianceConfig {
  double force_scale = 1.0;          // F0 [N]
  double length_scale = 0.00046;     // delta0 [m]: 0.187 mm (one unit) multiplies the force by 1.5
  double max_force = 400.0;          // the law is capped here (the pad bottoms out) [N]
};

struct SurfaceComplianceConfig {
  double max_compression = 0.0;      // d_max [m]; 0 = rigid surface
  double force_scale = 10.0;         // F0 [N]
};

/// Pad alone: F(delta) = F0 (exp(delta / delta0) - 1), capped at max_force, 0 below [N].
double PadForce(const PadComplianceConfig& pad, double compression);
/// Its inverse [m].
double PadCompression(const PadComplianceConfig& pad, double force);
/// Compression [m] of pad + surface in series at a normal force [N].
double SeriesCompression(const PadComplianceConfig& pad, const SurfaceComplianceConfig& surface, double force);
/// Normal force [N] of pad + surface in series at a total compression [m] (inverse of the above).
double SeriesForce(const PadComplianceConfig& pad, const SurfaceComplianceConfig& surface, double compression);

}  // namespace slip
