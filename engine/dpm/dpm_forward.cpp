#include "engine/dpm/dpm_forward.h"

#include <algorithm>
#include <cmath>

namespace slip {
namespace {

// passes per GEMM chunk: keeps Eigen's packing buffers on the stack (no heap allocation)
constexpr int kChunk = 64;

// xoshiro256** seeded by splitmix64: fast, seeded, allocation-free
class MaskRng {
 public:
  explicit MaskRng(uint64_t seed) {
    for (uint64_t& s : s_) {
      seed += 0x9e3779b97f4a7c15ULL;
      uint64_t z = seed;
      z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
      z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
      s = z ^ (z >> 31);
    }
  }
  uint64_t Next() {
    const uint64_t result = Rotl(s_[1] * 5, 7) * 9;
    const uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = Rotl(s_[3], 45);
    return result;
  }

 private:
  static uint64_t Rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  uint64_t s_[4];
};

inline float Sigmoid(float x) { return 1.0f / (1.0f + std::exp(-x)); }

// dst = src with each entry kept (scaled by `keep_scale`) with probability 1 - p (16-bit draws)
void DropoutInto(const float* src, float* dst, int n, uint32_t drop_below, float keep_scale,
                 MaskRng& rng) {
  for (int i = 0; i < n; i += 4) {
    uint64_t r = rng.Next();
    for (int k = 0; k < 4 && i + k < n; ++k, r >>= 16)
      dst[i + k] = (static_cast<uint32_t>(r & 0xffffu) < drop_below) ? 0.0f : src[i + k] * keep_scale;
  }
}

}  // namespace

DpmForward::DpmForward(const DpmModel& model, int max_passes)
    : model_(model), max_passes_(std::max(1, max_passes)), hidden_(model.architecture.lstm_hidden) {
  const int h = hidden_;
  gates_x_.resize(4 * h, kDpmWindow);
  gates_.resize(4 * h);
  h_.resize(h);
  c_.resize(h);
  for (auto& s : seq_) s.resize(h, kDpmWindow);
  a1_.resize(model.architecture.dense1);
  a2_.resize(model.architecture.dense2);
  y_.resize(kDpmHorizon);
  a1n_.resize(model.architecture.dense1, kChunk);
  z2n_.resize(model.architecture.dense2, kChunk);
  yn_.resize(kDpmHorizon, kChunk);
  samples_.resize(kDpmHorizon, max_passes_);
  sort_.resize(max_passes_);
}

void DpmForward::Lstm(int layer, const Eigen::Ref<const Eigen::MatrixXf>& in) noexcept {
  const DpmLstmWeights& w = model_.lstm[layer];
  const int h = hidden_;
  // input projections of all frames at once, then the recurrence (PyTorch gate order i, f, g, o)
  gates_x_.noalias() = w.w_ih * in;
  gates_x_.colwise() += w.b;
  h_.setZero();
  c_.setZero();
  for (int t = 0; t < kDpmWindow; ++t) {
    gates_ = gates_x_.col(t);
    gates_.noalias() += w.w_hh * h_;
    for (int j = 0; j < h; ++j) {
      const float i = Sigmoid(gates_[j]);
      const float f = Sigmoid(gates_[h + j]);
      const float g = std::tanh(gates_[2 * h + j]);
      const float o = Sigmoid(gates_[3 * h + j]);
      c_[j] = f * c_[j] + i * g;
      h_[j] = o * std::tanh(c_[j]);
    }
    seq_[layer].col(t) = h_;
  }
}

void DpmForward::RunTrunk(const Eigen::Ref<const Eigen::MatrixXf>& window) noexcept {
  Lstm(0, window);
  Lstm(1, seq_[0]);
  // flatten (frame-major, as torch flattens [T, H]) and the first dense layer
  const Eigen::Map<const Eigen::VectorXf> flat(seq_[1].data(), hidden_ * kDpmWindow);
  a1_.noalias() = model_.dense[0].w * flat;
  a1_ += model_.dense[0].b;
  a1_ = a1_.cwiseMax(0.0f);
}

void DpmForward::Deterministic(std::array<double, kDpmHorizon>& angles) noexcept {
  a2_.noalias() = model_.dense[1].w * a1_;
  a2_ += model_.dense[1].b;
  a2_ = a2_.cwiseMax(0.0f);
  y_.noalias() = model_.dense[2].w * a2_;
  y_ += model_.dense[2].b;
  const DpmNormalization& n = model_.normalization;
  for (int k = 0; k < kDpmHorizon; ++k) angles[k] = n.target_mean + n.target_scale * y_[k];
}

void DpmForward::MonteCarlo(int passes, uint64_t seed, DpmBelief& belief) noexcept {
  passes = std::clamp(passes, 1, max_passes_);
  last_passes_ = passes;
  const double p = model_.architecture.dropout;
  const uint32_t drop_below = static_cast<uint32_t>(std::lround(p * 65536.0));
  const float keep_scale = p < 1.0 ? static_cast<float>(1.0 / (1.0 - p)) : 0.0f;
  const DpmNormalization& norm = model_.normalization;
  const float tmean = static_cast<float>(norm.target_mean), tscale = static_cast<float>(norm.target_scale);
  const int d1 = model_.architecture.dense1, d2 = model_.architecture.dense2;
  MaskRng rng(seed);

  // the head on chunks of passes: mask a1, dense2 + ReLU, mask, output layer
  for (int start = 0; start < passes; start += kChunk) {
    const int n = std::min(kChunk, passes - start);
    for (int k = 0; k < n; ++k) DropoutInto(a1_.data(), a1n_.col(k).data(), d1, drop_below, keep_scale, rng);
    auto z2 = z2n_.leftCols(n);
    z2.noalias() = model_.dense[1].w * a1n_.leftCols(n);
    z2.colwise() += model_.dense[1].b;
    for (int k = 0; k < n; ++k) {
      float* col = z2n_.col(k).data();
      for (int j = 0; j < d2; ++j) col[j] = std::max(col[j], 0.0f);
      DropoutInto(col, col, d2, drop_below, keep_scale, rng);
    }
    auto y = yn_.leftCols(n);
    y.noalias() = model_.dense[2].w * z2;
    y.colwise() += model_.dense[2].b;
    samples_.middleCols(start, n) = (y.array() * tscale + tmean).matrix();
  }

  // mean, sigma and the empirical 2.5 / 97.5 % quantiles per step
  const int lo = static_cast<int>(std::floor(0.025 * (passes - 1)));
  const int hi = static_cast<int>(std::ceil(0.975 * (passes - 1)));
  for (int k = 0; k < kDpmHorizon; ++k) {
    const auto row = samples_.row(k).head(passes);
    const double mean = row.cast<double>().mean();
    const double var = (row.cast<double>().array() - mean).square().sum() / passes;
    belief.mean[k] = mean;
    belief.sigma[k] = std::sqrt(var);
    auto s = sort_.head(passes);
    s = row.transpose();
    std::nth_element(s.data(), s.data() + lo, s.data() + passes);
    belief.lower95[k] = s[lo];
    std::nth_element(s.data(), s.data() + hi, s.data() + passes);
    belief.upper95[k] = s[hi];
  }
}

}  // namespace slip
