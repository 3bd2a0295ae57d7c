#include "engine/dpm/dpm_model_archive.h"

#include <fmt/format.h>
#include <torch/torch.h>

#include <fstream>

#include "engine/core/config_error.h"
#include "engine/dpm/dpm_weight_file.h"

namespace slip {
namespace {

[[noreturn]] void Fail(const std::string& path, const std::string& problem) { throw ConfigError(path + ": " + problem); }

torch::Tensor ToTorch(const Eigen::MatrixXf& m) {
  Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> r = m;
  return torch::from_blob(r.data(), {r.rows(), r.cols()}, torch::kFloat32).clone();
}

Eigen::MatrixXf ToEigen(const torch::Tensor& t) {
  const torch::Tensor c = t.to(torch::kFloat32).contiguous();
  Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> m(c.data_ptr<float>(), c.size(0),
                                                                                          c.size(1));
  return m;
}

}  // namespace

void SaveDpmModel(const std::string& path, const DpmModel& model) {
  torch::serialize::OutputArchive archive;
  archive.write("metadata", c10::IValue(DpmModelMetadata(model)));
  for (const DpmTensorShape& s : DpmTensorShapes(model.architecture, model.features()))
    archive.write(s.name, ToTorch(DpmTensor(model, s.name)));
  try {
    archive.save_to(path);
  } catch (const c10::Error&) {
    Fail(path, "cannot write the model file (does the folder exist?)");
  }
  WriteDpmWeightFile(DpmWeightFilePath(path), model);
}

DpmModel LoadDpmArchive(const std::string& path) {
  if (!std::ifstream(path).good()) Fail(path, "cannot open the model file");
  torch::serialize::InputArchive archive;
  try {
    archive.load_from(path);
  } catch (const c10::Error&) {
    Fail(path, "not a DPM model file (corrupt, truncated or not a LibTorch archive)");
  }
  c10::IValue meta;
  if (!archive.try_read("metadata", meta) || !meta.isString()) Fail(path, "not a DPM model file (no metadata)");
  DpmModel model = DpmModelFromMetadata(meta.toStringRef(), path);

  // the weights, each checked against the architecture's shape
  for (const DpmTensorShape& s : DpmTensorShapes(model.architecture, model.features())) {
    torch::Tensor t;
    try {
      if (!archive.try_read(s.name, t)) Fail(path, "missing weight tensor " + s.name);
    } catch (const c10::Error&) {
      Fail(path, "unreadable weight tensor " + s.name);
    }
    const bool vector_ok = s.cols == 1 && t.dim() == 1 && t.size(0) == s.rows;
    const bool matrix_ok = t.dim() == 2 && t.size(0) == s.rows && t.size(1) == s.cols;
    if (!vector_ok && !matrix_ok)
      Fail(path, fmt::format("weight tensor {} has shape [{}], the architecture needs [{}, {}]", s.name,
                             fmt::join(t.sizes(), ", "), s.rows, s.cols));
    SetDpmTensor(model, s.name, ToEigen(t.dim() == 1 ? t.unsqueeze(1) : t));
  }
  return model;
}

}  // namespace slip
