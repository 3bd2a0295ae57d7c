#include "engine/tactile/taxel_forces.h"

#include <cmath>
#include <limits>

namespace slip {

double ElastomerIndentation(const ElastomerSettings& elastomer, double normal_force) {
  if (!(normal_force > 0.0)) return 0.0;
  const double ratio = normal_force / elastomer.stiffness;
  // hertz: F = k delta^(3/2)
  return elastomer.model == IndentationModel::kHertz ? std::cbrt(ratio * ratio) : ratio;
}

bool ComputeTaxelForces(const TaxelLayout& layout, const ElastomerSettings& elastomer, const PadContactInput& in,
                        std::array<double, kTaxelsPerPad>& force) noexcept {
  force.fill(0.0);
  if (!(in.normal_force > 0.0)) return false;

  // closest point of the object's surface
  double min_gap = std::numeric_limits<double>::infinity();
  for (double g : in.gap) min_gap = g < min_gap ? g : min_gap;
  const double delta = ElastomerIndentation(elastomer, in.normal_force);
  if (!(min_gap <= delta + elastomer.contact_reach)) return false;

  // raw pressure: depth of the surface within delta of its closest point
  std::array<double, kTaxelsPerPad> raw;
  for (int i = 0; i < kTaxelsPerPad; ++i) {
    const double w = delta - (in.gap[i] - min_gap);
    raw[i] = w > 0.0 ? w : 0.0;
  }

  // elastomer spread: weighted mean over the 3x3 neighbourhood inside the grid (uniform stays uniform)
  double sum = 0.0;
  for (int r = 0; r < layout.rows; ++r) {
    for (int c = 0; c < layout.cols; ++c) {
      double acc = 0.0;
      double weight = 0.0;
      for (int dr = -1; dr <= 1; ++dr) {
        const int rr = r + dr;
        if (rr < 0 || rr >= layout.rows) continue;
        for (int dc = -1; dc <= 1; ++dc) {
          const int cc = c + dc;
          if (cc < 0 || cc >= layout.cols) continue;
          const double k = elastomer.spread_kernel[(dr + 1) * 3 + (dc + 1)];
          acc += k * raw[layout.Index(rr, cc)];
          weight += k;
        }
      }
      const double f = acc / weight;
      force[layout.Index(r, c)] = f;
      sum += f;
    }
  }
  if (!(sum > 0.0)) {
    force.fill(0.0);
    return false;
  }

  // the frame carries exactly the solver's normal force
  const double scale = in.normal_force / sum;
  for (double& f : force) f *= scale;
  return true;
}

}  // namespace slip
