#include "engine/dpm/dpm_model_file.h"

#include <fmt/format.h>
#include <torch/torch.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "engine/core/config_error.h"
#include "engine/dpm/dpm_predictor.h"

namespace slip {
namespace {

using Json = nlohmann::json;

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

std::vector<std::pair<std::string, const Eigen::MatrixXf*>> Tensors(const DpmModel& m, std::vector<Eigen::MatrixXf>& tmp) {
  std::vector<std::pair<std::string, const Eigen::MatrixXf*>> out;
  tmp.reserve(m.lstm.size() + 3);
  for (size_t l = 0; l < m.lstm.size(); ++l) {
    out.push_back({fmt::format("lstm{}_w_ih", l), &m.lstm[l].w_ih});
    out.push_back({fmt::format("lstm{}_w_hh", l), &m.lstm[l].w_hh});
    tmp.push_back(m.lstm[l].b);
    out.push_back({fmt::format("lstm{}_b", l), &tmp.back()});
  }
  for (int k = 0; k < 3; ++k) {
    out.push_back({fmt::format("dense{}_w", k + 1), &m.dense[k].w});
    tmp.push_back(m.dense[k].b);
    out.push_back({fmt::format("dense{}_b", k + 1), &tmp.back()});
  }
  return out;
}

[[noreturn]] void Fail(const std::string& path, const std::string& problem) { throw ConfigError(path + ": " + problem); }

// a required key of an object, with a clear message when missing or of the wrong type
const Json& Key(const Json& j, const char* key, const std::string& path, const std::string& where) {
  if (!j.is_object() || !j.contains(key)) Fail(path, "model metadata: missing key " + where + key);
  return j.at(key);
}
double Number(const Json& j, const char* key, const std::string& path, const std::string& where = "") {
  const Json& v = Key(j, key, path, where);
  if (!v.is_number()) Fail(path, "model metadata: " + where + key + " is not a number");
  return v.get<double>();
}
int Integer(const Json& j, const char* key, const std::string& path, const std::string& where = "") {
  const Json& v = Key(j, key, path, where);
  if (!v.is_number_integer()) Fail(path, "model metadata: " + where + key + " is not an integer");
  return v.get<int>();
}
std::string String(const Json& j, const char* key, const std::string& path) {
  const Json& v = Key(j, key, path, "");
  if (!v.is_string()) Fail(path, std::string("model metadata: ") + key + " is not a string");
  return v.get<std::string>();
}
std::array<double, kDpmFeatures> Features(const Json& j, const char* key, const std::string& path) {
  const Json& v = Key(j, key, path, "normalization.");
  if (!v.is_array() || v.size() != kDpmFeatures)
    Fail(path, fmt::format("model metadata: normalization.{} must list {} numbers", key, kDpmFeatures));
  std::array<double, kDpmFeatures> out{};
  for (int i = 0; i < kDpmFeatures; ++i) {
    if (!v[i].is_number()) Fail(path, fmt::format("model metadata: normalization.{}[{}] is not a number", key, i));
    out[i] = v[i].get<double>();
  }
  return out;
}

}  // namespace

std::string DpmModelMetadata(const DpmModel& m) {
  const DpmArchitecture& a = m.architecture;
  const DpmNormalization& n = m.normalization;
  Json j{{"format", kDpmModelFormat},
         {"format_version", kDpmModelFormatVersion},
         {"architecture",
          {{"lstm_hidden", a.lstm_hidden}, {"lstm_layers", a.lstm_layers}, {"dense1", a.dense1}, {"dense2", a.dense2},
           {"dropout", a.dropout}}},
         {"normalization",
          {{"input_mean", n.input_mean}, {"input_scale", n.input_scale}, {"target_mean_rad", n.target_mean},
           {"target_scale_rad", n.target_scale}}},
         {"input_layout", kDpmInputLayout},
         {"features", kDpmFeatures},
         {"window", kDpmWindow},
         {"horizon", kDpmHorizon},
         {"frame_rate_hz", m.frame_rate_hz},
         {"calibration", {{"interval_scale", m.interval_scale}}}};
  if (!m.metadata_json.empty()) {
    const Json old = Json::parse(m.metadata_json, nullptr, false);
    if (old.is_object() && old.contains("training")) j["training"] = old["training"];
  }
  return j.dump();
}

void SaveDpmModel(const std::string& path, const DpmModel& model) {
  torch::serialize::OutputArchive archive;
  archive.write("metadata", c10::IValue(DpmModelMetadata(model)));
  std::vector<Eigen::MatrixXf> tmp;
  for (const auto& [name, m] : Tensors(model, tmp)) archive.write(name, ToTorch(*m));
  try {
    archive.save_to(path);
  } catch (const c10::Error&) {
    Fail(path, "cannot write the model file (does the folder exist?)");
  }
}

std::shared_ptr<const DpmModel> LoadDpmModel(const std::string& path) {
  if (!std::ifstream(path).good()) Fail(path, "cannot open the model file");
  torch::serialize::InputArchive archive;
  try {
    archive.load_from(path);
  } catch (const c10::Error&) {
    Fail(path, "not a DPM model file (corrupt, truncated or not a LibTorch archive)");
  }
  c10::IValue meta;
  if (!archive.try_read("metadata", meta) || !meta.isString()) Fail(path, "not a DPM model file (no metadata)");
  const Json j = Json::parse(meta.toStringRef(), nullptr, false);
  if (j.is_discarded() || !j.is_object()) Fail(path, "model metadata is not valid JSON");

  // format and the contract with the predictor
  if (String(j, "format", path) != kDpmModelFormat) Fail(path, std::string("model format is not ") + kDpmModelFormat);
  const int version = Integer(j, "format_version", path);
  if (version != kDpmModelFormatVersion)
    Fail(path, fmt::format("model format version {}, this slipsim reads {}", version, kDpmModelFormatVersion));
  const std::string layout = String(j, "input_layout", path);
  if (layout != kDpmInputLayout)
    Fail(path, fmt::format("input layout '{}' does not match this slipsim's '{}'", layout, kDpmInputLayout));
  if (Integer(j, "features", path) != kDpmFeatures) Fail(path, fmt::format("features != {}", kDpmFeatures));
  if (Integer(j, "window", path) != kDpmWindow) Fail(path, fmt::format("window != {} frames", kDpmWindow));
  if (Integer(j, "horizon", path) != kDpmHorizon) Fail(path, fmt::format("horizon != {} steps", kDpmHorizon));

  auto model = std::make_shared<DpmModel>();
  model->metadata_json = meta.toStringRef();
  model->frame_rate_hz = Number(j, "frame_rate_hz", path);
  if (!(model->frame_rate_hz > 0.0)) Fail(path, "frame_rate_hz must be > 0");
  model->interval_scale = Number(Key(j, "calibration", path, ""), "interval_scale", path, "calibration.");
  if (!(model->interval_scale >= 0.0)) Fail(path, "calibration.interval_scale must be >= 0");
  const Json& a = Key(j, "architecture", path, "");
  DpmArchitecture& arch = model->architecture;
  arch.lstm_hidden = Integer(a, "lstm_hidden", path, "architecture.");
  arch.lstm_layers = Integer(a, "lstm_layers", path, "architecture.");
  arch.dense1 = Integer(a, "dense1", path, "architecture.");
  arch.dense2 = Integer(a, "dense2", path, "architecture.");
  arch.dropout = Number(a, "dropout", path, "architecture.");
  if (arch.lstm_layers != 2) Fail(path, "architecture.lstm_layers must be 2");
  if (arch.lstm_hidden < 1 || arch.dense1 < 1 || arch.dense2 < 1) Fail(path, "architecture: layer sizes must be >= 1");
  if (!(arch.dropout >= 0.0 && arch.dropout < 1.0)) Fail(path, "architecture.dropout must be in [0, 1)");
  const Json& n = Key(j, "normalization", path, "");
  model->normalization.input_mean = Features(n, "input_mean", path);
  model->normalization.input_scale = Features(n, "input_scale", path);
  model->normalization.target_mean = Number(n, "target_mean_rad", path, "normalization.");
  model->normalization.target_scale = Number(n, "target_scale_rad", path, "normalization.");
  for (double s : model->normalization.input_scale)
    if (!(s > 0.0)) Fail(path, "normalization.input_scale must be > 0");
  if (!(model->normalization.target_scale > 0.0)) Fail(path, "normalization.target_scale_rad must be > 0");

  // the weights, each checked against the architecture's shape
  const int h = arch.lstm_hidden;
  model->lstm.resize(arch.lstm_layers);
  auto read = [&](const std::string& name, int64_t rows, int64_t cols) {
    torch::Tensor t;
    try {
      if (!archive.try_read(name, t)) Fail(path, "missing weight tensor " + name);
    } catch (const c10::Error&) {
      Fail(path, "unreadable weight tensor " + name);
    }
    const bool vector_ok = cols == 1 && t.dim() == 1 && t.size(0) == rows;
    const bool matrix_ok = t.dim() == 2 && t.size(0) == rows && t.size(1) == cols;
    if (!vector_ok && !matrix_ok)
      Fail(path, fmt::format("weight tensor {} has shape {}, the architecture needs [{}, {}]", name,
                             fmt::format("{}", fmt::join(t.sizes(), ", ")), rows, cols));
    return ToEigen(t.dim() == 1 ? t.unsqueeze(1) : t);
  };
  for (int l = 0; l < arch.lstm_layers; ++l) {
    model->lstm[l].w_ih = read(fmt::format("lstm{}_w_ih", l), 4 * h, l == 0 ? kDpmFeatures : h);
    model->lstm[l].w_hh = read(fmt::format("lstm{}_w_hh", l), 4 * h, h);
    model->lstm[l].b = read(fmt::format("lstm{}_b", l), 4 * h, 1);
  }
  const int in[3] = {kDpmWindow * h, arch.dense1, arch.dense2}, out[3] = {arch.dense1, arch.dense2, kDpmHorizon};
  for (int k = 0; k < 3; ++k) {
    model->dense[k].w = read(fmt::format("dense{}_w", k + 1), out[k], in[k]);
    model->dense[k].b = read(fmt::format("dense{}_b", k + 1), out[k], 1);
  }
  return model;
}

}  // namespace slip
