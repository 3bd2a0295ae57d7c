#pragma once
// The shape of one pad's pressure image, independent of how hard the object presses: the second
// moments of the taxel counts about their centroid, normalized by their trace, and the centroid.
// A contact patch elongated along the object's surface turns with the object in the grasp, so the
// moments read its in-hand angle (modulo 180 deg) whatever its mass, radius or grip force.

#include <array>

#include "engine/core/tactile_frame.h"

namespace slip {

struct PatchMoments {
  double anisotropy_cos = 0.0;   // (m_xx - m_yy) / (m_xx + m_yy) [-], in -1..1
  double anisotropy_sin = 0.0;   // 2 m_xy / (m_xx + m_yy) [-], in -1..1
  double centroid_x = 0.0;       // pressure centroid in the pad frame, across the pad [mm]
  double centroid_y = 0.0;       // along the pad [mm]
  double total = 0.0;            // sum of the counts above baseline [counts]
};

/// Below this many counts above baseline in all a pad reads no contact: every moment is 0 [counts].
constexpr double kPatchMomentsMinTotal = 1.0;

/// The Robotiq fingertip's taxel pitch across the pad (22 mm / 4 columns) [mm]: a centroid's resolution.
double PatchTaxelPitchMm() noexcept;

/// The moments of one pad's image: `counts` are its 28 static values above baseline (negative ones
/// count as 0), laid out as the Robotiq fingertip (7 rows along the pad's y x 4 columns along its x).
PatchMoments ComputePatchMoments(const float* counts) noexcept;

}  // namespace slip
