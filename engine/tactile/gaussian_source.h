#pragma once
// Seeded standard-normal numbers for the tactile noise, the same on every standard library.

#include <cstdint>
#include <random>

namespace slip {

/// Standard normal deviates from std::mt19937_64 by the Box-Muller transform (written out here so the
/// sequence does not depend on the library's std::normal_distribution). No allocation after construction.
class GaussianSource {
 public:
  explicit GaussianSource(uint64_t seed = 0) { Seed(seed); }

  /// Restarts the sequence. The engine is seeded with a mix of `seed` and a tactile stream constant, so
  /// the tactile noise differs from other users of the same scenario seed.
  void Seed(uint64_t seed);

  /// Uniform in the open interval (0, 1), 53-bit resolution.
  double Uniform() noexcept;

  /// Standard normal (mean 0, sigma 1).
  double Normal() noexcept;

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace slip
