#pragma once
// One tactile frame of both fingertips, as the DPM and the hardware bridge see it.

#include <array>
#include <cstdint>

namespace slip {

/// Taxels per pad, fixed by the Robotiq frame format (7 rows x 4 columns).
constexpr int kTaxelsPerPad = 28;

constexpr int kTactilePads = 2;                                  ///< pad 0 = left finger, pad 1 = right
constexpr int kFrameTaxels = kTactilePads * kTaxelsPerPad;       ///< 56 static values per frame

/// Both pads at one frame time (100 Hz by default).
struct TactileFrame {
  double time = 0.0;                          ///< [s] time of the physics step that published the frame
  /// [counts] raw static values, index = pad * 28 + row * 4 + col; baseline included (not subtracted),
  /// zero-order hold of the latest static refresh.
  std::array<uint16_t, kFrameTaxels> s{};
  /// [counts] dynamic channel [pad 0, pad 1]: the 1 kHz sample of largest magnitude since the previous
  /// frame, sign kept (positive = pressing, negative = releasing).
  std::array<int16_t, kTactilePads> d{};
};

}  // namespace slip
