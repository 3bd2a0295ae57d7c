#pragma once
// The plain weight file of a trained DPM, read without LibTorch (format in README "Datasets and the
// DPM"): one JSON object, the model's metadata (format, format_version, architecture, normalization,
// input layout, window, horizon, frame rate, calibration, training record) plus "weights", each tensor
// as {"shape": [rows, cols], "data": [row-major float32 values]}. `slipsim train` writes it next to the
// LibTorch archive (model.pt -> model.weights.json); inference reads only this file.

#include <memory>
#include <string>
#include <vector>

#include "engine/dpm/dpm_model.h"

namespace slip {

constexpr const char* kDpmModelFormat = "slipsim-dpm-model";
/// What the plain weight file's name ends with.
constexpr const char* kDpmWeightFileSuffix = ".weights.json";

/// The plain weight file that belongs to `model_path`: the path itself when it ends in ".weights.json",
/// otherwise the path with its extension replaced (out/model.pt -> out/model.weights.json).
std::string DpmWeightFilePath(const std::string& model_path);

/// One weight tensor: its name in both files and its shape for `architecture` (cols 1 = a vector).
struct DpmTensorShape {
  std::string name;
  int rows = 0;
  int cols = 0;
};
/// Every tensor of a model in file order: lstm{0,1}_{w_ih,w_hh,b}, dense{1,2,3}_{w,b}.
std::vector<DpmTensorShape> DpmTensorShapes(const DpmArchitecture& architecture, int features);
/// The tensor called `name` of `model` (lstm biases and dense biases as [n, 1] columns).
Eigen::MatrixXf DpmTensor(const DpmModel& model, const std::string& name);
/// Stores `value` into the tensor called `name` of `model` (shape already checked).
void SetDpmTensor(DpmModel& model, const std::string& name, const Eigen::MatrixXf& value);

/// The metadata JSON of a model (without the weights); a "training" object of model.metadata_json is
/// kept as is.
std::string DpmModelMetadata(const DpmModel& model);
/// A model with everything but the weights from metadata JSON, every key checked; throws
/// ConfigError("<path>: model metadata: ...") naming the first problem.
DpmModel DpmModelFromMetadata(const std::string& metadata_json, const std::string& path);

/// Writes the plain weight file. Throws ConfigError when the file cannot be written.
void WriteDpmWeightFile(const std::string& path, const DpmModel& model);

/// Reads a model for inference from its plain weight file (`path` is the weight file or the archive
/// it sits next to). Throws ConfigError("<file>: <problem>") for a missing or corrupt file, a metadata
/// mismatch, a missing tensor or a shape the architecture does not give, and for an archive of an
/// older slipsim without a weight file (rerun `slipsim train`).
std::shared_ptr<const DpmModel> LoadDpmModel(const std::string& path);

}  // namespace slip
