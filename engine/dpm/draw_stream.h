#pragma once
// Uniform draws from a 64-bit seed (splitmix64), the same numbers on every compiler and standard
// library (std::uniform_real_distribution is implementation-defined), so generated objects and
// per-demonstration settings are the same bytes everywhere.

#include <cstdint>

#include "engine/dpm/domain_randomization.h"

namespace slip {

class DrawStream {
 public:
  explicit DrawStream(uint64_t seed) : state_(seed) {}

  /// The next 64 random bits.
  uint64_t Next() {
    uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, 1).
  double Unit() { return static_cast<double>(Next() >> 11) * 0x1.0p-53; }
  /// Uniform in [r.min, r.max] (r.min when the range is a point).
  double In(const DrawRange& r) { return r.min + r.Width() * Unit(); }
  /// Uniform over the integers r.min..r.max.
  int In(const DrawIntRange& r) {
    return r.min + static_cast<int>(Next() % static_cast<uint64_t>(r.max - r.min + 1));
  }

 private:
  uint64_t state_;
};

}  // namespace slip
