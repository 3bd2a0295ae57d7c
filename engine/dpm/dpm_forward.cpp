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
  head_cols_.resize(model.architecture.dense2, model.architecture.dense1);
  head_base_.resize(model.architecture.dense2);
  z2n_.resize(model.architecture.dense2, kChunk);
  yn_.resize(kDpmHorizon, kChunk);
  samples_.resize(kDpmHorizon, max_passes_);
  const int keep = max_passes_ / 40 + 2;  // > 2.5 % of the passes
  low_.resize(keep, kDpmHorizon);
  high_.resize(keep, kDpmHorizon);
}

void DpmForward::Lstm(int layer, const Eigen::Ref<const Eigen::MatrixXf>& in) noexcept {
  // input projections of all frames at once, then the recurrence
  gates_x_.noalias() = model_.lstm[layer].w_ih * in;
  gates_x_.colwise() += model_.lstm[layer].b;
  Recur(layer);
}

void DpmForward::Recur(int layer) noexcept {
  // PyTorch's gate order i, f, g, o; vectorized activations (Eigen's logistic and tanh)
  const DpmLstmWeights& w = model_.lstm[layer];
  const int h = hidden_;
  h_.setZero();
  c_.setZero();
  for (int t = 0; t < kDpmWindow; ++t) {
    gates_ = gates_x_.col(t);
    gates_.noalias() += w.w_hh * h_;
    auto g = gates_.array();
    g.head(2 * h) = g.head(2 * h).logistic();
    g.segment(2 * h, h) = g.segment(2 * h, h).tanh();
    g.tail(h) = g.tail(h).logistic();
    c_.array() = g.segment(h, h) * c_.array() + g.head(h) * g.segment(2 * h, h);
    h_.array() = g.tail(h) * c_.array().tanh();
    seq_[layer].col(t) = h_;
  }
}

void DpmForward::RunTrunk(const Eigen::Ref<const Eigen::MatrixXf>& window) noexcept {
  Lstm(0, window);
  Finish();
}

void DpmForward::RunTrunkProjected(const Eigen::Ref<const Eigen::MatrixXf>& projections) noexcept {
  gates_x_ = projections;
  Recur(0);
  Finish();
}

void DpmForward::Finish() noexcept {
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

void DpmForward::MonteCarlo(int passes, uint64_t seed, DpmBelief& belief, double interval_scale) noexcept {
  passes = std::clamp(passes, 1, max_passes_);
  last_passes_ = passes;
  const double p = model_.architecture.dropout;
  const uint32_t drop_below = static_cast<uint32_t>(std::lround(p * 65536.0));
  const float keep_scale = p < 1.0 ? static_cast<float>(1.0 / (1.0 - p)) : 0.0f;
  const DpmNormalization& norm = model_.normalization;
  const float tmean = static_cast<float>(norm.target_mean), tscale = static_cast<float>(norm.target_scale);
  const int d1 = model_.architecture.dense1, d2 = model_.architecture.dense2;
  MaskRng rng(seed);

  // dense2 of a pass, exactly: z2 = b2 + sum over kept units j of s a1_j W2[:, j]
  //                              = (b2 + sum over all j) - sum over dropped j,
  // over the units ReLU left active only (a dropped zero changes nothing): with p = 0.2 a pass
  // subtracts ~p * active columns instead of a full [dense2 x dense1] product
  int active = 0;
  for (int j = 0; j < d1; ++j) {
    if (a1_[j] <= 0.0f) continue;
    head_cols_.col(active) = model_.dense[1].w.col(j) * (a1_[j] * keep_scale);
    ++active;
  }
  head_base_ = model_.dense[1].b;
  for (int q = 0; q < active; ++q) head_base_ += head_cols_.col(q);

  for (int start = 0; start < passes; start += kChunk) {
    const int n = std::min(kChunk, passes - start);
    for (int k = 0; k < n; ++k) {
      auto z = z2n_.col(k);
      z = head_base_;
      for (int q = 0; q < active; q += 4) {
        uint64_t r = rng.Next();
        for (int e = q; e < std::min(q + 4, active); ++e, r >>= 16)
          if (static_cast<uint32_t>(r & 0xffffu) < drop_below) z -= head_cols_.col(e);
      }
      float* col = z.data();
      for (int j = 0; j < d2; ++j) col[j] = std::max(col[j], 0.0f);
      DropoutInto(col, col, d2, drop_below, keep_scale, rng);
    }
    auto y = yn_.leftCols(n);
    y.noalias() = model_.dense[2].w * z2n_.leftCols(n);
    y.colwise() += model_.dense[2].b;
    samples_.middleCols(start, n) = (y.array() * tscale + tmean).matrix();
  }

  // mean, sigma and the empirical 2.5 / 97.5 % quantiles per step in one sweep over the passes: the
  // quantiles as the (lo+1)-th smallest and (passes-hi)-th largest, kept in small sorted buffers
  const int lo = static_cast<int>(std::floor(0.025 * (passes - 1)));
  const int hi = static_cast<int>(std::ceil(0.975 * (passes - 1)));
  const int m_lo = lo + 1, m_hi = passes - hi;
  const double scale = interval_scale < 0.0 ? model_.interval_scale : interval_scale;
  std::fill(sum_.begin(), sum_.end(), 0.0);
  std::fill(sum2_.begin(), sum2_.end(), 0.0);
  for (int pass = 0; pass < passes; ++pass) {
    const float* col = samples_.col(pass).data();
    for (int k = 0; k < kDpmHorizon; ++k) {
      const float v = col[k];
      sum_[k] += v;
      sum2_[k] += static_cast<double>(v) * v;
      InsertSmallest(&low_(0, k), std::min(pass, m_lo), m_lo, v);
      InsertSmallest(&high_(0, k), std::min(pass, m_hi), m_hi, -v);
    }
  }
  for (int k = 0; k < kDpmHorizon; ++k) {
    const double mean = sum_[k] / passes;
    belief.mean[k] = mean;
    belief.sigma[k] = std::sqrt(std::max(0.0, sum2_[k] / passes - mean * mean));
    belief.lower95[k] = mean - scale * (mean - low_(m_lo - 1, k));
    belief.upper95[k] = mean + scale * (-high_(m_hi - 1, k) - mean);
  }
}

void DpmForward::InsertSmallest(float* buffer, int filled, int capacity, float v) noexcept {
  // buffer[0..filled) ascending; keeps the `capacity` smallest values seen
  if (filled == capacity && v >= buffer[capacity - 1]) return;
  int i = std::min(filled, capacity - 1);
  while (i > 0 && buffer[i - 1] > v) {
    buffer[i] = buffer[i - 1];
    --i;
  }
  buffer[i] = v;
}

}  // namespace slip
