#pragma once
// A bit-exact fingerprint of a slip run (the cross-build determinism check of slip scenes, like the
// trajectory hash of plain scene runs in scene_run.h): FNV-1a over the raw bytes of every recorded
// 100 Hz sample (time, true and label angle, pad forces, slip distance, all tactile counts).

#include <cstdint>

#include "engine/scenario/slip_procedure.h"

namespace slip {

/// The same samples give the same value on every build that computes them bit for bit alike; one
/// differing bit in any sample changes it.
std::uint64_t SlipTrajectoryHash(const SlipResult& result);

}  // namespace slip
