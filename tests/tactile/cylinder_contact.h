#pragma once
// Test helpers: pad contacts synthesised from simple object shapes, and moments of a taxel image.

#include <cmath>
#include <limits>

#include "engine/tactile/pad_contact_input.h"
#include "engine/tactile/taxel_layout.h"

namespace slip::testing {

/// A cylinder of radius R [m] lying on the pad with its axis in the pad plane through `offset` [m] at
/// angle phi [rad] from pad +x: gap = R - sqrt(R^2 - u^2) for lateral distance |u| < R, else +inf.
inline PadContactInput CylinderContact(const TaxelLayout& layout, double radius, double phi, double force,
                                       const Eigen::Vector2d& offset = Eigen::Vector2d::Zero()) {
  PadContactInput in = PadContactInput::NoContact();
  const Eigen::Vector2d lateral(-std::sin(phi), std::cos(phi));
  for (int i = 0; i < kTaxelsPerPad; ++i) {
    const double u = lateral.dot(layout.centre[i] - offset);
    if (std::abs(u) < radius) in.gap[i] = radius - std::sqrt(radius * radius - u * u);
  }
  in.normal_force = force;
  return in;
}

/// Principal axis [rad, in (-pi/2, pi/2]] of a taxel image (second moments about its centroid).
template <typename Weights>
double PrincipalAxis(const TaxelLayout& layout, const Weights& w) {
  double sum = 0.0;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (int i = 0; i < kTaxelsPerPad; ++i) {
    sum += w[i];
    mean += w[i] * layout.centre[i];
  }
  mean /= sum;
  double sxx = 0.0, syy = 0.0, sxy = 0.0;
  for (int i = 0; i < kTaxelsPerPad; ++i) {
    const Eigen::Vector2d d = layout.centre[i] - mean;
    sxx += w[i] * d.x() * d.x();
    syy += w[i] * d.y() * d.y();
    sxy += w[i] * d.x() * d.y();
  }
  return 0.5 * std::atan2(2.0 * sxy, sxx - syy);
}

/// a - b folded into [-90, 90) degrees (axes are equal modulo 180 degrees).
inline double AxisDifferenceDeg(double a_rad, double b_rad) {
  double d = std::fmod((a_rad - b_rad) * 180.0 / M_PI, 180.0);
  if (d >= 90.0) d -= 180.0;
  if (d < -90.0) d += 180.0;
  return d;
}

}  // namespace slip::testing
