#pragma once
// The model file: a LibTorch archive (torch::serialize) holding the weight tensors and a "metadata"
// string (JSON: format, format_version, architecture, normalization, input layout, window, horizon,
// frame rate, training record). LoadDpmModel (dpm_predictor.h) checks every key.

#include <string>

#include "engine/dpm/dpm_model.h"

namespace slip {

constexpr const char* kDpmModelFormat = "slipsim-dpm-model";

/// Writes `model` (its metadata_json may carry a "training" object, kept as is). Throws ConfigError
/// when the file cannot be written.
void SaveDpmModel(const std::string& path, const DpmModel& model);

/// The metadata JSON of a model (without the weights), as SaveDpmModel writes it.
std::string DpmModelMetadata(const DpmModel& model);

}  // namespace slip
