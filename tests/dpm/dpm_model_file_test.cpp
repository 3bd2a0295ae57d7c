#include "engine/dpm/dpm_model_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <nlohmann/json.hpp>

#include "engine/core/config_error.h"
#include "engine/dpm/dpm_predictor.h"
#include "tests/dpm/dpm_test_data.h"
#include "tests/support/temp_dir.h"

namespace slip {
namespace {

using ::testing::HasSubstr;
using Json = nlohmann::json;

std::string LoadError(const std::string& file) {
  try {
    LoadDpmModel(file);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(loaded)";
}

// a model file whose metadata went through `edit` (weights as saved)
std::string WriteEdited(const testing::TempDir& dir, const std::function<void(Json&)>& edit,
                        const std::string& drop_tensor = "") {
  const std::string good = dir.Path("good.pt");
  const DpmModel model = testing::RandomModel(DpmArchitecture{});
  SaveDpmModel(good, model);
  torch::serialize::InputArchive in;
  in.load_from(good);
  Json meta = Json::parse(DpmModelMetadata(model));
  edit(meta);
  torch::serialize::OutputArchive out;
  out.write("metadata", c10::IValue(meta.dump()));
  for (const std::string& key : in.keys()) {
    if (key == "metadata" || key == drop_tensor) continue;
    torch::Tensor t;
    in.read(key, t);
    out.write(key, t);
  }
  const std::string file = dir.Path("edited.pt");
  out.save_to(file);
  return file;
}

TEST(DpmModelFile, RoundTripKeepsWeightsNormalizationAndMetadata) {
  testing::TempDir dir;
  DpmArchitecture arch;
  arch.lstm_hidden = 12;
  arch.dense1 = 20;
  arch.dense2 = 10;
  arch.dropout = 0.3;
  const DpmModel model = testing::RandomModel(arch);
  SaveDpmModel(dir.Path("m.pt"), model);
  const auto back = LoadDpmModel(dir.Path("m.pt"));
  EXPECT_EQ(back->architecture.lstm_hidden, 12);
  EXPECT_EQ(back->architecture.dense1, 20);
  EXPECT_DOUBLE_EQ(back->architecture.dropout, 0.3);
  EXPECT_EQ(back->normalization.input_mean, model.normalization.input_mean);
  EXPECT_DOUBLE_EQ(back->normalization.target_scale, model.normalization.target_scale);
  EXPECT_TRUE(back->lstm[1].w_hh.isApprox(model.lstm[1].w_hh));
  EXPECT_TRUE(back->dense[0].b.isApprox(model.dense[0].b));
  EXPECT_EQ(Json::parse(back->metadata_json)["format"], kDpmModelFormat);
}

TEST(DpmModelFile, MissingOrCorruptFilesGiveOneClearLine) {
  testing::TempDir dir;
  EXPECT_THAT(LoadError(dir.Path("none.pt")), HasSubstr("none.pt: cannot open the model file"));
  const std::string junk = dir.Write("junk.pt", "this is not a LibTorch archive");
  EXPECT_THAT(LoadError(junk), HasSubstr("junk.pt: not a DPM model file"));
  // a truncated archive
  SaveDpmModel(dir.Path("m.pt"), testing::RandomModel(DpmArchitecture{}));
  std::ifstream in(dir.Path("m.pt"), std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string cut = dir.Write("cut.pt", bytes.substr(0, bytes.size() / 2));
  EXPECT_THAT(LoadError(cut), HasSubstr("cut.pt: not a DPM model file"));
  for (const std::string& e : {LoadError(junk), LoadError(cut)}) EXPECT_EQ(e.find('\n'), std::string::npos);
}

TEST(DpmModelFile, MismatchesAndMissingKeysAreNamed) {
  testing::TempDir dir;
  EXPECT_THAT(LoadError(WriteEdited(dir, [](Json& j) { j["format_version"] = 99; })),
              HasSubstr("model format version 99"));
  EXPECT_THAT(LoadError(WriteEdited(dir, [](Json& j) { j["format"] = "something-else"; })),
              HasSubstr("model format is not"));
  EXPECT_THAT(LoadError(WriteEdited(dir, [](Json& j) { j["input_layout"] = "raw_s[56]"; })),
              HasSubstr("input layout 'raw_s[56]' does not match"));
  EXPECT_THAT(LoadError(WriteEdited(dir, [](Json& j) { j["window"] = 10; })), HasSubstr("window != 5"));
  EXPECT_THAT(LoadError(WriteEdited(dir, [](Json& j) { j["horizon"] = 30; })), HasSubstr("horizon != 20"));
  EXPECT_THAT(LoadError(WriteEdited(dir, [](Json& j) { j.erase("frame_rate_hz"); })),
              HasSubstr("missing key frame_rate_hz"));
  EXPECT_THAT(LoadError(WriteEdited(dir, [](Json& j) { j["normalization"].erase("input_scale"); })),
              HasSubstr("missing key normalization.input_scale"));
  EXPECT_THAT(LoadError(WriteEdited(dir, [](Json& j) { j["normalization"]["input_mean"] = {1, 2}; })),
              HasSubstr("normalization.input_mean must list 58 numbers"));
  EXPECT_THAT(LoadError(WriteEdited(dir, [](Json& j) { j["architecture"].erase("dense2"); })),
              HasSubstr("missing key architecture.dense2"));
  // architecture says 16 hidden units, the tensors have 64
  EXPECT_THAT(LoadError(WriteEdited(dir, [](Json& j) { j["architecture"]["lstm_hidden"] = 16; })),
              HasSubstr("weight tensor lstm0_w_ih has shape 256, 58, the architecture needs [64, 58]"));
  EXPECT_THAT(LoadError(WriteEdited(dir, [](Json&) {}, "dense3_b")), HasSubstr("missing weight tensor dense3_b"));
  EXPECT_EQ(LoadError(WriteEdited(dir, [](Json&) {})), "(loaded)");
}

}  // namespace
}  // namespace slip
