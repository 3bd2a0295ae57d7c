#pragma once
// The 2F-85 pad's compliance: normal force as a function of how far the finger drive is past
// the object's surface. Silicone pads stiffen as they compress (a cubic term), so "full grasp,
// then open n units" lowers the force gradually down to zero over the paper's n = 0..15.

namespace slip {

struct PadComplianceConfig {
  double linear_stiffness = 2.0e3;   // k1 [N/m]: a soft first contact
  double cubic_stiffness = 9.6e9;    // k3 [N/m^3]: 235 N at 2.9 mm, about 15.5 units of 0.187 mm per finger
  double max_compression = 0.006;    // the pad is this thick where it bottoms out [m]
};

/// F(delta) = k1 delta + k3 delta^3 for delta in [0, max_compression], 0 below [N].
double PadForce(const PadComplianceConfig& c, double compression);
/// The compression [m] at which the pad carries `force` [N] (inverse of PadForce, by Newton).
double PadCompression(const PadComplianceConfig& c, double force);

}  // namespace slip
