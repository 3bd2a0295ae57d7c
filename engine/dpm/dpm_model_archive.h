#pragma once
// The LibTorch archive of a trained model (torch::serialize): the weight tensors under the names of
// DpmTensorShapes and a "metadata" string (the same JSON as the plain weight file's, without the
// weights). Written by training for LibTorch users; inference reads the plain weight file
// (dpm_weight_file.h) that SaveDpmModel writes beside it.

#include <string>

#include "engine/dpm/dpm_model.h"

namespace slip {

/// Writes `model` as the archive `path` and its plain weight file (DpmWeightFilePath(path)); its
/// metadata_json may carry a "training" object, kept as is. Throws ConfigError when a file cannot be
/// written.
void SaveDpmModel(const std::string& path, const DpmModel& model);

/// Reads an archive with LibTorch, every key and shape checked like the plain weight file; throws
/// ConfigError("<path>: <problem>").
DpmModel LoadDpmArchive(const std::string& path);

}  // namespace slip
