#pragma once
// First-order discrete filters with the pole placed at exp(-2 pi f dt).

#include <cmath>

namespace slip {

/// Pole of a first-order section with corner frequency f [Hz] sampled every dt [s].
inline double FirstOrderPole(double f_hz, double dt) {
  constexpr double kTwoPi = 6.283185307179586476925286766559;
  return std::exp(-kTwoPi * f_hz * dt);
}

/// High-pass: y[n] = a (y[n-1] + x[n] - x[n-1]). Zero gain at DC, so a constant input decays to 0.
struct HighPass1 {
  double a = 0.0;       ///< pole, FirstOrderPole(f, dt)
  double x_prev = 0.0;
  double y = 0.0;
  double Step(double x) noexcept {
    y = a * (y + x - x_prev);
    x_prev = x;
    return y;
  }
};

/// Low-pass: y[n] = a y[n-1] + (1 - a) x[n]. Unit gain at DC.
struct LowPass1 {
  double a = 0.0;       ///< pole, FirstOrderPole(f, dt)
  double y = 0.0;
  double Step(double x) noexcept {
    y = a * y + (1.0 - a) * x;
    return y;
  }
};

}  // namespace slip
