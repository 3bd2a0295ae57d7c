#include "engine/dpm/dpm_predictor.h"

#include <utility>

#include "engine/dpm/dpm_forward.h"
#include "engine/dpm/dpm_model.h"

namespace slip {

struct DpmPredictor::State {
  explicit State(std::shared_ptr<const DpmModel> m) : model(std::move(m)), forward(*model, kMaxPasses) {
    window.setZero(model->features(), kDpmWindow);
    projections.setZero(4 * model->architecture.lstm_hidden, kDpmWindow);
    x.setZero(model->features());
  }
  std::shared_ptr<const DpmModel> model;
  DpmForward forward;
  TactileFrame baseline;
  Eigen::MatrixXf window;            // [features, kDpmWindow] normalized, oldest first
  Eigen::MatrixXf projections;       // [4 hidden, kDpmWindow] W_ih x + b of each frame, oldest first
  Eigen::VectorXf x;                 // the newest frame, normalized
  std::array<float, kDpmMaxFeatures> features{};
  int pushed = 0;
  bool trunk_fresh = false;          // the trunk has run on the current window
  std::array<double, kDpmHorizon> prediction{};
  DpmBelief belief;
};

DpmPredictor::DpmPredictor(std::shared_ptr<const DpmModel> model) {
  if (!model) throw std::invalid_argument("DpmPredictor: no model");
  state_ = std::make_unique<State>(std::move(model));
}

DpmPredictor::~DpmPredictor() = default;

void DpmPredictor::Reset(const TactileFrame& baseline) {
  state_->baseline = baseline;
  state_->window.setZero();
  state_->projections.setZero();
  state_->pushed = 0;
  state_->trunk_fresh = false;
  state_->prediction.fill(0.0);
  state_->belief = DpmBelief{};
}

void DpmPredictor::Push(const TactileFrame& frame) noexcept {
  State& s = *state_;
  // normalize the new frame, project it through the first LSTM layer's input weights once, and
  // shift both windows by one frame
  DpmFrameFeatures(s.model->input, frame, s.baseline, s.features.data());
  const DpmNormalization& n = s.model->normalization;
  const int features = s.model->features();
  for (int i = 0; i < features; ++i) s.x[i] = static_cast<float>((s.features[i] - n.input_mean[i]) / n.input_scale[i]);
  for (int t = 0; t + 1 < kDpmWindow; ++t) {
    s.window.col(t) = s.window.col(t + 1);
    s.projections.col(t) = s.projections.col(t + 1);
  }
  s.window.col(kDpmWindow - 1) = s.x;
  auto last = s.projections.col(kDpmWindow - 1);
  last.noalias() = s.model->lstm[0].w_ih * s.x;
  last += s.model->lstm[0].b;
  if (s.pushed < kDpmWindow) ++s.pushed;
  s.trunk_fresh = false;
}

bool DpmPredictor::Ready() const noexcept { return state_->pushed >= kDpmWindow; }

const std::array<double, kDpmHorizon>& DpmPredictor::Predict() noexcept {
  State& s = *state_;
  if (!Ready()) return s.prediction;
  if (!s.trunk_fresh) s.forward.RunTrunkProjected(s.projections);
  s.trunk_fresh = true;
  s.forward.Deterministic(s.prediction);
  return s.prediction;
}

const DpmBelief& DpmPredictor::Belief(int passes, uint64_t seed) noexcept {
  State& s = *state_;
  if (!Ready()) return s.belief;
  if (!s.trunk_fresh) s.forward.RunTrunkProjected(s.projections);
  s.trunk_fresh = true;
  s.forward.MonteCarlo(passes, seed, s.belief);
  return s.belief;
}

double DpmPredictor::frame_rate_hz() const noexcept { return state_->model->frame_rate_hz; }

}  // namespace slip
