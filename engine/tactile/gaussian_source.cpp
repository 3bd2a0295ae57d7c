#include "engine/tactile/gaussian_source.h"

#include <cmath>

namespace slip {
namespace {

constexpr uint64_t kTactileStream = 0x74616374696c6531ULL;  // "tactile1"
constexpr double kTwoPi = 6.283185307179586476925286766559;

// splitmix64 finaliser: spreads nearby seeds over the whole state
uint64_t Mix(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

}  // namespace

void GaussianSource::Seed(uint64_t seed) {
  engine_.seed(Mix(seed ^ kTactileStream));
  has_spare_ = false;
  spare_ = 0.0;
}

double GaussianSource::Uniform() noexcept {
  // top 53 bits, shifted half a step off zero
  return (static_cast<double>(engine_() >> 11) + 0.5) * (1.0 / 9007199254740992.0);
}

double GaussianSource::Normal() noexcept {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  // box-muller: two uniforms give two independent normals
  const double radius = std::sqrt(-2.0 * std::log(Uniform()));
  const double angle = kTwoPi * Uniform();
  spare_ = radius * std::sin(angle);
  has_spare_ = true;
  return radius * std::cos(angle);
}

}  // namespace slip
