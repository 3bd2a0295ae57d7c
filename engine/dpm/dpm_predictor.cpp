#include "engine/dpm/dpm_predictor.h"

#include <utility>

#include "engine/dpm/dpm_forward.h"
#include "engine/dpm/dpm_model.h"

namespace slip {

struct DpmPredictor::State {
  explicit State(std::shared_ptr<const DpmModel> m) : model(std::move(m)), forward(*model, kMaxPasses) {
    window.setZero(kDpmFeatures, kDpmWindow);
  }
  std::shared_ptr<const DpmModel> model;
  DpmForward forward;
  TactileFrame baseline;
  Eigen::MatrixXf window;            // [kDpmFeatures, kDpmWindow] normalized, oldest first
  std::array<float, kDpmFeatures> features{};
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
  state_->pushed = 0;
  state_->trunk_fresh = false;
  state_->prediction.fill(0.0);
  state_->belief = DpmBelief{};
}

void DpmPredictor::Push(const TactileFrame& frame) noexcept {
  State& s = *state_;
  // shift the window by one frame and normalize the new one into the last column
  for (int t = 0; t + 1 < kDpmWindow; ++t) s.window.col(t) = s.window.col(t + 1);
  DpmFrameFeatures(frame, s.baseline, s.features.data());
  const DpmNormalization& n = s.model->normalization;
  for (int i = 0; i < kDpmFeatures; ++i)
    s.window(i, kDpmWindow - 1) =
        static_cast<float>((s.features[i] - n.input_mean[i]) / n.input_scale[i]);
  if (s.pushed < kDpmWindow) ++s.pushed;
  s.trunk_fresh = false;
}

bool DpmPredictor::Ready() const noexcept { return state_->pushed >= kDpmWindow; }

const std::array<double, kDpmHorizon>& DpmPredictor::Predict() noexcept {
  State& s = *state_;
  if (!Ready()) return s.prediction;
  if (!s.trunk_fresh) s.forward.RunTrunk(s.window);
  s.trunk_fresh = true;
  s.forward.Deterministic(s.prediction);
  return s.prediction;
}

const DpmBelief& DpmPredictor::Belief(int passes, uint64_t seed) noexcept {
  State& s = *state_;
  if (!Ready()) return s.belief;
  if (!s.trunk_fresh) s.forward.RunTrunk(s.window);
  s.trunk_fresh = true;
  s.forward.MonteCarlo(passes, seed, s.belief);
  return s.belief;
}

double DpmPredictor::frame_rate_hz() const noexcept { return state_->model->frame_rate_hz; }

}  // namespace slip
