#pragma once
// The loaded Deep Predictive Model (weights as Eigen matrices, normalization, metadata), immutable once
// loaded. Shared by the predictor, the analysis, the plain weight file and the archive; no LibTorch types.

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "engine/core/tactile_frame.h"
#include "engine/dpm/dpm_input.h"
#include "engine/dpm/dpm_predictor.h"

namespace slip {

constexpr int kDpmModelFormatVersion = 1;

/// Network sizes: 2 LSTM layers -> flatten (window x hidden) -> dense -> ReLU -> dropout -> dense ->
/// ReLU -> dropout -> dense (kDpmHorizon outputs).
struct DpmArchitecture {
  int lstm_hidden = 64;        // units per LSTM layer
  int lstm_layers = 2;         // fixed at 2 by the paper (checked on load)
  int dense1 = 128;            // units of the first dense layer
  int dense2 = 64;             // units of the second dense layer
  double dropout = 0.2;        // probability of dropping a unit after dense1 and dense2 [-]
};

/// x_norm = (x - mean) / scale per feature; angle = target_mean + target_scale * y.
struct DpmNormalization {
  std::vector<double> input_mean;                  // one per feature [the feature's unit]
  std::vector<double> input_scale;                 // one per feature [the feature's unit], > 0
  double target_mean = 0.0;                        // [rad]
  double target_scale = 1.0;                       // [rad], > 0
};

/// One LSTM layer in PyTorch's layout: gates stacked (input, forget, cell, output).
struct DpmLstmWeights {
  Eigen::MatrixXf w_ih;  // [4H, in]
  Eigen::MatrixXf w_hh;  // [4H, H]
  Eigen::VectorXf b;     // [4H] = b_ih + b_hh
};

struct DpmDenseWeights {
  Eigen::MatrixXf w;     // [out, in]
  Eigen::VectorXf b;     // [out]
};

class DpmModel {
 public:
  DpmInput input = DpmInput::kTaxels;             // what it reads from each frame
  DpmArchitecture architecture;
  DpmNormalization normalization;
  double frame_rate_hz = 100.0;                    // [Hz] the rate of the training data
  std::vector<DpmLstmWeights> lstm;                // lstm_layers entries
  std::array<DpmDenseWeights, 3> dense;            // dense1, dense2, output
  /// [-] >= 0: the belief's 95 % interval is the MC passes' 2.5..97.5 % quantiles widened about the
  /// mean by this factor, fitted on the validation split after training (split-conformal); 1 = raw.
  double interval_scale = 1.0;
  std::string metadata_json;                       // the file's metadata, as stored

  int features() const { return DpmFeatureCount(input); }
};

}  // namespace slip
