#pragma once
// What the DPM reads from each tactile frame. A model file names its input layout; the layouts are:
//   taxels         the paper's: the 56 static taxels above their open-gripper baseline, then the 2
//                  dynamic values [counts] (58 features)
//   patch_moments  the 2 dynamic values [counts], then per pad the shape of its pressure image
//                  (PatchMoments: anisotropy cos, sin [-], centroid x, y [mm]) (10 features). Unlike
//                  the raw taxels it does not scale with the grip force or the object's mass, so a
//                  model trained on two objects reads others' angles from the patch's orientation.

#include <optional>
#include <string>

#include "engine/core/tactile_frame.h"

namespace slip {

enum class DpmInput { kTaxels, kPatchMoments };

/// The most features any input has (array capacity).
constexpr int kDpmMaxFeatures = kFrameTaxels + kTactilePads;

/// Features per frame: 58 (taxels) or 10 (patch_moments).
int DpmFeatureCount(DpmInput input) noexcept;
/// The layout string a model file stores and is checked against, e.g.
/// "s_minus_baseline[56],d[2];counts;window=5;horizon=20".
const char* DpmInputLayout(DpmInput input) noexcept;
/// "taxels" or "patch_moments" (CLI and JSON).
const char* DpmInputName(DpmInput input) noexcept;
std::optional<DpmInput> DpmInputFromName(const std::string& name);
std::optional<DpmInput> DpmInputFromLayout(const std::string& layout);

/// The least scale the normalization divides feature `index` by (its resolution): 1 count for taxels
/// and dynamic values, 1 for an anisotropy (its whole range), one taxel pitch (5.5 mm) for a centroid.
double DpmFeatureScaleFloor(DpmInput input, int index) noexcept;

/// The features of one frame, not yet normalized: DpmFeatureCount(input) values into `out`.
void DpmFrameFeatures(DpmInput input, const TactileFrame& frame, const TactileFrame& baseline, float* out) noexcept;

}  // namespace slip
