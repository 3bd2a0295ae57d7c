#include "engine/dpm/dpm_weight_file.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <utility>

#include "engine/core/config_error.h"

namespace slip {
namespace {

using Json = nlohmann::json;

[[noreturn]] void Fail(const std::string& path, const std::string& problem) { throw ConfigError(path + ": " + problem); }

bool EndsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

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
std::vector<double> Features(const Json& j, const char* key, int count, const std::string& path) {
  const Json& v = Key(j, key, path, "normalization.");
  if (!v.is_array() || v.size() != static_cast<size_t>(count))
    Fail(path, fmt::format("model metadata: normalization.{} must list {} numbers", key, count));
  std::vector<double> out(static_cast<size_t>(count));
  for (int i = 0; i < count; ++i) {
    if (!v[i].is_number()) Fail(path, fmt::format("model metadata: normalization.{}[{}] is not a number", key, i));
    out[i] = v[i].get<double>();
  }
  return out;
}

// the metadata of a parsed file into `model` (everything but the weights)
void ReadMetadata(const Json& j, const std::string& path, DpmModel& model) {
  // format and the contract with the predictor
  if (String(j, "format", path) != kDpmModelFormat) Fail(path, std::string("model format is not ") + kDpmModelFormat);
  const int version = Integer(j, "format_version", path);
  if (version != kDpmModelFormatVersion)
    Fail(path, fmt::format("model format version {}, this slipsim reads {}", version, kDpmModelFormatVersion));
  const std::string layout = String(j, "input_layout", path);
  const std::optional<DpmInput> input = DpmInputFromLayout(layout);
  if (!input)
    Fail(path, fmt::format("input layout '{}' is none this slipsim reads ('{}' or '{}')", layout,
                           DpmInputLayout(DpmInput::kTaxels), DpmInputLayout(DpmInput::kPatchMoments)));
  model.input = *input;
  if (Integer(j, "features", path) != model.features())
    Fail(path, fmt::format("features != {} (input layout {})", model.features(), DpmInputName(model.input)));
  if (Integer(j, "window", path) != kDpmWindow) Fail(path, fmt::format("window != {} frames", kDpmWindow));
  if (Integer(j, "horizon", path) != kDpmHorizon) Fail(path, fmt::format("horizon != {} steps", kDpmHorizon));

  model.frame_rate_hz = Number(j, "frame_rate_hz", path);
  if (!(model.frame_rate_hz > 0.0)) Fail(path, "frame_rate_hz must be > 0");
  model.interval_scale = Number(Key(j, "calibration", path, ""), "interval_scale", path, "calibration.");
  if (!(model.interval_scale >= 0.0)) Fail(path, "calibration.interval_scale must be >= 0");
  const Json& a = Key(j, "architecture", path, "");
  DpmArchitecture& arch = model.architecture;
  arch.lstm_hidden = Integer(a, "lstm_hidden", path, "architecture.");
  arch.lstm_layers = Integer(a, "lstm_layers", path, "architecture.");
  arch.dense1 = Integer(a, "dense1", path, "architecture.");
  arch.dense2 = Integer(a, "dense2", path, "architecture.");
  arch.dropout = Number(a, "dropout", path, "architecture.");
  if (arch.lstm_layers != 2) Fail(path, "architecture.lstm_layers must be 2");
  if (arch.lstm_hidden < 1 || arch.dense1 < 1 || arch.dense2 < 1) Fail(path, "architecture: layer sizes must be >= 1");
  if (!(arch.dropout >= 0.0 && arch.dropout < 1.0)) Fail(path, "architecture.dropout must be in [0, 1)");
  const Json& n = Key(j, "normalization", path, "");
  model.normalization.input_mean = Features(n, "input_mean", model.features(), path);
  model.normalization.input_scale = Features(n, "input_scale", model.features(), path);
  model.normalization.target_mean = Number(n, "target_mean_rad", path, "normalization.");
  model.normalization.target_scale = Number(n, "target_scale_rad", path, "normalization.");
  for (double s : model.normalization.input_scale)
    if (!(s > 0.0)) Fail(path, "normalization.input_scale must be > 0");
  if (!(model.normalization.target_scale > 0.0)) Fail(path, "normalization.target_scale_rad must be > 0");
  model.lstm.assign(arch.lstm_layers, DpmLstmWeights{});
}

// one tensor of the "weights" object, its shape and every value checked
Eigen::MatrixXf ReadTensor(const Json& weights, const DpmTensorShape& s, const std::string& path) {
  if (!weights.contains(s.name)) Fail(path, "missing weight tensor " + s.name);
  const Json& t = weights.at(s.name);
  if (!t.is_object() || !t.contains("shape") || !t.contains("data"))
    Fail(path, "weight tensor " + s.name + " needs \"shape\" and \"data\"");
  const Json& shape = t.at("shape");
  if (!shape.is_array() || shape.size() != 2 || !shape[0].is_number_integer() || !shape[1].is_number_integer())
    Fail(path, "weight tensor " + s.name + ": shape must be [rows, cols]");
  const long rows = shape[0].get<long>(), cols = shape[1].get<long>();
  if (rows != s.rows || cols != s.cols)
    Fail(path, fmt::format("weight tensor {} has shape [{}, {}], the architecture needs [{}, {}]", s.name, rows, cols,
                           s.rows, s.cols));
  const Json& data = t.at("data");
  if (!data.is_array() || data.size() != static_cast<size_t>(rows * cols))
    Fail(path, fmt::format("weight tensor {}: data must list {} numbers", s.name, rows * cols));
  Eigen::MatrixXf m(rows, cols);
  for (long r = 0; r < rows; ++r)
    for (long c = 0; c < cols; ++c) {
      const Json& v = data[static_cast<size_t>(r * cols + c)];
      if (!v.is_number()) Fail(path, fmt::format("weight tensor {}: data[{}] is not a number", s.name, r * cols + c));
      m(r, c) = static_cast<float>(v.get<double>());
    }
  return m;
}

}  // namespace

std::string DpmWeightFilePath(const std::string& model_path) {
  if (EndsWith(model_path, kDpmWeightFileSuffix)) return model_path;
  return std::filesystem::path(model_path).replace_extension(kDpmWeightFileSuffix).string();
}

std::vector<DpmTensorShape> DpmTensorShapes(const DpmArchitecture& a, int features) {
  std::vector<DpmTensorShape> out;
  const int h = a.lstm_hidden;
  for (int l = 0; l < a.lstm_layers; ++l) {
    out.push_back({fmt::format("lstm{}_w_ih", l), 4 * h, l == 0 ? features : h});
    out.push_back({fmt::format("lstm{}_w_hh", l), 4 * h, h});
    out.push_back({fmt::format("lstm{}_b", l), 4 * h, 1});
  }
  const int in[3] = {kDpmWindow * h, a.dense1, a.dense2}, out_units[3] = {a.dense1, a.dense2, kDpmHorizon};
  for (int k = 0; k < 3; ++k) {
    out.push_back({fmt::format("dense{}_w", k + 1), out_units[k], in[k]});
    out.push_back({fmt::format("dense{}_b", k + 1), out_units[k], 1});
  }
  return out;
}

namespace {

// the storage behind a tensor name: a matrix or a vector of `Model` (const or not)
template <class Model>
auto Slot(Model& m, const std::string& name) {
  using Matrix = decltype(&m.lstm[0].w_ih);
  using Vector = decltype(&m.lstm[0].b);
  int index = -1;
  char tail[8] = {};
  if (std::sscanf(name.c_str(), "lstm%d_%7s", &index, tail) == 2 && index >= 0 &&
      index < static_cast<int>(m.lstm.size())) {
    const std::string t = tail;
    if (t == "w_ih") return std::pair<Matrix, Vector>{&m.lstm[index].w_ih, nullptr};
    if (t == "w_hh") return std::pair<Matrix, Vector>{&m.lstm[index].w_hh, nullptr};
    if (t == "b") return std::pair<Matrix, Vector>{nullptr, &m.lstm[index].b};
  }
  if (std::sscanf(name.c_str(), "dense%d_%7s", &index, tail) == 2 && index >= 1 && index <= 3) {
    const std::string t = tail;
    if (t == "w") return std::pair<Matrix, Vector>{&m.dense[index - 1].w, nullptr};
    if (t == "b") return std::pair<Matrix, Vector>{nullptr, &m.dense[index - 1].b};
  }
  throw std::invalid_argument("no DPM weight tensor called " + name);
}

}  // namespace

Eigen::MatrixXf DpmTensor(const DpmModel& model, const std::string& name) {
  const auto [matrix, vector] = Slot(model, name);
  if (matrix) return *matrix;
  return Eigen::MatrixXf(*vector);
}

void SetDpmTensor(DpmModel& model, const std::string& name, const Eigen::MatrixXf& value) {
  const auto [matrix, vector] = Slot(model, name);
  if (matrix)
    *matrix = value;
  else
    *vector = value.col(0);
}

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
         {"input_layout", DpmInputLayout(m.input)},
         {"features", m.features()},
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

DpmModel DpmModelFromMetadata(const std::string& metadata_json, const std::string& path) {
  const Json j = Json::parse(metadata_json, nullptr, false);
  if (j.is_discarded() || !j.is_object()) Fail(path, "model metadata is not valid JSON");
  DpmModel model;
  ReadMetadata(j, path, model);
  model.metadata_json = metadata_json;
  return model;
}

void WriteDpmWeightFile(const std::string& path, const DpmModel& model) {
  // the metadata object with "weights" added; 9 significant digits give every float32 back exactly
  std::string text = DpmModelMetadata(model);
  text.pop_back();
  text += ",\n\"weights\": {";
  const std::vector<DpmTensorShape> shapes = DpmTensorShapes(model.architecture, model.features());
  for (size_t i = 0; i < shapes.size(); ++i) {
    const Eigen::MatrixXf m = DpmTensor(model, shapes[i].name);
    if (m.rows() != shapes[i].rows || m.cols() != shapes[i].cols)
      Fail(path, fmt::format("weight tensor {} has shape [{}, {}], the architecture needs [{}, {}]", shapes[i].name,
                             m.rows(), m.cols(), shapes[i].rows, shapes[i].cols));
    if (!m.allFinite()) Fail(path, "weight tensor " + shapes[i].name + " has a value that is not finite");
    text += fmt::format("{}\n\"{}\": {{\"shape\": [{}, {}], \"data\": [", i == 0 ? "" : ",", shapes[i].name, m.rows(),
                        m.cols());
    for (Eigen::Index r = 0; r < m.rows(); ++r)
      for (Eigen::Index c = 0; c < m.cols(); ++c)
        text += fmt::format("{}{:.9g}", r == 0 && c == 0 ? "" : ",", m(r, c));
    text += "]}";
  }
  text += "\n}}\n";
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.flush();
  if (!out) Fail(path, "cannot write the weight file (does the folder exist?)");
}

std::shared_ptr<const DpmModel> LoadDpmModel(const std::string& path) {
  const std::string file = DpmWeightFilePath(path);
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    if (file != path && std::ifstream(path).good())
      Fail(path, "no plain weight file " + file +
                     " next to this model (a LibTorch archive of an older slipsim): rerun `slipsim train`");
    Fail(path, "cannot open the model file");
  }
  const Json j = Json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object()) Fail(file, "not a DPM weight file (not valid JSON; truncated?)");
  auto model = std::make_shared<DpmModel>();
  ReadMetadata(j, file, *model);
  const Json& weights = Key(j, "weights", file, "");
  if (!weights.is_object()) Fail(file, "weights must be an object of tensors");
  const std::vector<DpmTensorShape> shapes = DpmTensorShapes(model->architecture, model->features());
  for (const DpmTensorShape& s : shapes) SetDpmTensor(*model, s.name, ReadTensor(weights, s, file));
  if (weights.size() != shapes.size())
    for (const auto& item : weights.items())
      if (std::none_of(shapes.begin(), shapes.end(), [&](const DpmTensorShape& s) { return s.name == item.key(); }))
        Fail(file, "unexpected weight tensor " + item.key());
  Json metadata = j;
  metadata.erase("weights");
  model->metadata_json = metadata.dump();
  return model;
}

}  // namespace slip
