#include "engine/scenario/slip_trajectory_hash.h"

#include <cstring>

namespace slip {
namespace {

constexpr std::uint64_t kFnvOffset = 1469598103934665603ull;
constexpr std::uint64_t kFnvPrime = 1099511628211ull;

// FNV-1a over one value's object representation
template <typename T>
void Mix(std::uint64_t& hash, const T& value) {
  unsigned char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  for (unsigned char b : bytes) {
    hash ^= b;
    hash *= kFnvPrime;
  }
}

}  // namespace

std::uint64_t SlipTrajectoryHash(const SlipResult& result) {
  std::uint64_t hash = kFnvOffset;
  for (const SlipSample& s : result.samples) {
    Mix(hash, s.time);
    Mix(hash, s.angle);
    Mix(hash, s.label_angle);
    Mix(hash, s.normal_force[0]);
    Mix(hash, s.normal_force[1]);
    Mix(hash, s.slip_distance);
    Mix(hash, s.frame.time);
    for (std::uint16_t v : s.frame.s) Mix(hash, v);
    for (std::int16_t v : s.frame.d) Mix(hash, v);
  }
  return hash;
}

}  // namespace slip
