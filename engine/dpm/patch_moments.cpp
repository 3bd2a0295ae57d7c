#include "engine/dpm/patch_moments.h"

#include <algorithm>

#include "engine/tactile/taxel_layout.h"

namespace slip {

namespace {

const TaxelLayout& Layout() noexcept {
  static const TaxelLayout layout = RobotiqTaxelLayout();
  return layout;
}

}  // namespace

double PatchTaxelPitchMm() noexcept { return (Layout().centre[1].x() - Layout().centre[0].x()) * 1e3; }

PatchMoments ComputePatchMoments(const float* counts) noexcept {
  const TaxelLayout& layout = Layout();
  double total = 0.0, sx = 0.0, sy = 0.0, sxx = 0.0, syy = 0.0, sxy = 0.0;
  for (int i = 0; i < kTaxelsPerPad; ++i) {
    const double w = std::max(0.0f, counts[i]);
    const double x = layout.centre[i].x() * 1e3, y = layout.centre[i].y() * 1e3;  // [mm]
    total += w;
    sx += w * x;
    sy += w * y;
    sxx += w * x * x;
    syy += w * y * y;
    sxy += w * x * y;
  }
  PatchMoments m;
  m.total = total;
  if (total < kPatchMomentsMinTotal) return m;
  m.centroid_x = sx / total;
  m.centroid_y = sy / total;
  // central moments [mm^2]
  const double mxx = sxx / total - m.centroid_x * m.centroid_x;
  const double myy = syy / total - m.centroid_y * m.centroid_y;
  const double mxy = sxy / total - m.centroid_x * m.centroid_y;
  const double trace = mxx + myy;
  if (trace <= 1e-12) return m;
  m.anisotropy_cos = (mxx - myy) / trace;
  m.anisotropy_sin = 2.0 * mxy / trace;
  return m;
}

}  // namespace slip
