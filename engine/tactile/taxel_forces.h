#pragma once
// Static array physics: the pad's normal force and contact geometry -> noise-free force on every taxel.

#include <array>

#include "engine/tactile/pad_contact_input.h"
#include "engine/tactile/tactile_settings.h"
#include "engine/tactile/taxel_layout.h"

namespace slip {

/// [m] elastomer indentation for a pad normal force [N] (0 for force <= 0); see IndentationModel.
double ElastomerIndentation(const ElastomerSettings& elastomer, double normal_force);

/// Noise-free force per taxel [N] of one pad, index = row * cols + col:
///  1. delta = ElastomerIndentation(normal_force);
///  2. raw pressure w_i = max(0, delta - (gap_i - min_gap)): the object's surface within delta of its
///     closest point presses the taxels (this keeps the true patch shape, e.g. a line for a cylinder);
///  3. crosstalk: each taxel takes the spread-kernel weighted mean of its 3x3 neighbourhood in the grid;
///  4. scaled so that the sum over the pad equals normal_force.
/// No contact (normal_force <= 0, or min_gap > delta + contact_reach, e.g. every gap +inf) gives all
/// zeros and returns false. Gaps must be finite or +inf. noexcept and allocation-free.
bool ComputeTaxelForces(const TaxelLayout& layout, const ElastomerSettings& elastomer, const PadContactInput& in,
                        std::array<double, kTaxelsPerPad>& force) noexcept;

}  // namespace slip
