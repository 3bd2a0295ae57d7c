#include "engine/dpm/dpm_weight_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>

#include "engine/core/config_error.h"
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

std::string Read(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// a weight file of a random model whose JSON went through `edit`
std::string WriteEdited(const testing::TempDir& dir, const std::function<void(Json&)>& edit) {
  const std::string good = dir.Path("good.weights.json");
  WriteDpmWeightFile(good, testing::RandomModel(DpmArchitecture{}));
  Json j = Json::parse(Read(good));
  edit(j);
  return dir.Write("edited.weights.json", j.dump());
}

TEST(DpmWeightFile, APatchMomentModelKeepsItsInputAndTenFeatures) {
  testing::TempDir dir;
  const DpmModel model = testing::RandomModel(DpmArchitecture{}, 4, DpmInput::kPatchMoments);
  WriteDpmWeightFile(dir.Path("m.weights.json"), model);
  const auto back = LoadDpmModel(dir.Path("m.weights.json"));
  EXPECT_EQ(back->input, DpmInput::kPatchMoments);
  EXPECT_EQ(back->features(), 10);
  EXPECT_EQ(back->normalization.input_scale, model.normalization.input_scale);
  EXPECT_EQ(back->lstm[0].w_ih.cols(), 10);
  const Json meta = Json::parse(Read(dir.Path("m.weights.json")));
  EXPECT_EQ(meta["input_layout"], DpmInputLayout(DpmInput::kPatchMoments));
  EXPECT_EQ(meta["features"], 10);
  // the layout decides the feature count: a patch-moment layout on a taxel model's file is refused
  const std::string swapped = WriteEdited(dir, [](Json& j) { j["input_layout"] = DpmInputLayout(DpmInput::kPatchMoments); });
  EXPECT_THAT(LoadError(swapped), HasSubstr("features != 10 (input layout patch_moments)"));
}

TEST(DpmWeightFile, SitsNextToTheArchive) {
  EXPECT_EQ(DpmWeightFilePath("out/reproduce/model.pt"), "out/reproduce/model.weights.json");
  EXPECT_EQ(DpmWeightFilePath("out/model.weights.json"), "out/model.weights.json");
  EXPECT_EQ(DpmWeightFilePath("dpm"), "dpm.weights.json");
}

TEST(DpmWeightFile, RoundTripGivesEveryWeightBackExactly) {
  testing::TempDir dir;
  DpmArchitecture arch;
  arch.lstm_hidden = 12;
  arch.dense1 = 20;
  arch.dense2 = 10;
  arch.dropout = 0.3;
  DpmModel model = testing::RandomModel(arch);
  model.interval_scale = 1.7;
  model.metadata_json = R"({"training": {"seed": 5}})";
  WriteDpmWeightFile(dir.Path("m.weights.json"), model);
  // the archive's name finds the weight file next to it
  const auto back = LoadDpmModel(dir.Path("m.pt"));
  EXPECT_EQ(back->architecture.lstm_hidden, 12);
  EXPECT_EQ(back->architecture.dense1, 20);
  EXPECT_DOUBLE_EQ(back->architecture.dropout, 0.3);
  EXPECT_DOUBLE_EQ(back->interval_scale, 1.7);
  EXPECT_EQ(back->normalization.input_mean, model.normalization.input_mean);
  EXPECT_EQ(back->normalization.input_scale, model.normalization.input_scale);
  EXPECT_DOUBLE_EQ(back->normalization.target_scale, model.normalization.target_scale);
  for (const DpmTensorShape& s : DpmTensorShapes(arch, kDpmMaxFeatures)) {
    const Eigen::MatrixXf a = DpmTensor(model, s.name), b = DpmTensor(*back, s.name);
    ASSERT_EQ(b.rows(), s.rows) << s.name;
    ASSERT_EQ(b.cols(), s.cols) << s.name;
    EXPECT_TRUE((a.array() == b.array()).all()) << s.name << " differs";
  }
  const Json meta = Json::parse(back->metadata_json);
  EXPECT_EQ(meta["format"], kDpmModelFormat);
  EXPECT_EQ(meta["training"]["seed"], 5);
  EXPECT_FALSE(meta.contains("weights"));
}

TEST(DpmWeightFile, MissingCorruptAndOlderFilesGiveOneClearLine) {
  testing::TempDir dir;
  EXPECT_THAT(LoadError(dir.Path("none.pt")), HasSubstr("none.pt: cannot open the model file"));
  EXPECT_THAT(LoadError(dir.Path("none.weights.json")), HasSubstr("none.weights.json: cannot open the model file"));
  const std::string junk = dir.Write("junk.weights.json", "this is not JSON");
  EXPECT_THAT(LoadError(junk), HasSubstr("junk.weights.json: not a DPM weight file"));
  WriteDpmWeightFile(dir.Path("m.weights.json"), testing::RandomModel(DpmArchitecture{}));
  const std::string bytes = Read(dir.Path("m.weights.json"));
  const std::string cut = dir.Write("cut.weights.json", bytes.substr(0, bytes.size() / 2));
  EXPECT_THAT(LoadError(cut), HasSubstr("cut.weights.json: not a DPM weight file"));
  // a model file of an older slipsim: the LibTorch archive alone
  const std::string old = dir.Write("old.pt", "PK\x03\x04 an archive");
  EXPECT_THAT(LoadError(old), HasSubstr("old.pt: no plain weight file " + dir.Path("old.weights.json")));
  EXPECT_THAT(LoadError(old), HasSubstr("rerun `slipsim train`"));
  for (const std::string& e : {LoadError(junk), LoadError(cut), LoadError(old)})
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
}

TEST(DpmWeightFile, MismatchesAndMissingKeysAreNamed) {
  testing::TempDir dir;
  auto error = [&](const std::function<void(Json&)>& edit) { return LoadError(WriteEdited(dir, edit)); };
  EXPECT_THAT(error([](Json& j) { j["format_version"] = 99; }), HasSubstr("model format version 99"));
  EXPECT_THAT(error([](Json& j) { j["format"] = "something-else"; }), HasSubstr("model format is not"));
  EXPECT_THAT(error([](Json& j) { j["input_layout"] = "raw_s[56]"; }),
              HasSubstr("input layout 'raw_s[56]' is none this slipsim reads"));
  EXPECT_THAT(error([](Json& j) { j["window"] = 10; }), HasSubstr("window != 5"));
  EXPECT_THAT(error([](Json& j) { j["horizon"] = 30; }), HasSubstr("horizon != 20"));
  EXPECT_THAT(error([](Json& j) { j.erase("frame_rate_hz"); }), HasSubstr("missing key frame_rate_hz"));
  EXPECT_THAT(error([](Json& j) { j["normalization"].erase("input_scale"); }),
              HasSubstr("missing key normalization.input_scale"));
  EXPECT_THAT(error([](Json& j) { j["normalization"]["input_mean"] = {1, 2}; }),
              HasSubstr("normalization.input_mean must list 58 numbers"));
  EXPECT_THAT(error([](Json& j) { j["architecture"].erase("dense2"); }), HasSubstr("missing key architecture.dense2"));
  EXPECT_THAT(error([](Json& j) { j.erase("weights"); }), HasSubstr("missing key weights"));
  // architecture says 16 hidden units, the tensors have 64
  EXPECT_THAT(error([](Json& j) { j["architecture"]["lstm_hidden"] = 16; }),
              HasSubstr("weight tensor lstm0_w_ih has shape [256, 58], the architecture needs [64, 58]"));
  EXPECT_THAT(error([](Json& j) { j["weights"].erase("dense3_b"); }), HasSubstr("missing weight tensor dense3_b"));
  EXPECT_THAT(error([](Json& j) { j["weights"]["dense4_w"] = j["weights"]["dense3_w"]; }),
              HasSubstr("unexpected weight tensor dense4_w"));
  EXPECT_THAT(error([](Json& j) { j["weights"]["dense1_b"]["data"].erase(0); }),
              HasSubstr("weight tensor dense1_b: data must list 128 numbers"));
  EXPECT_THAT(error([](Json& j) { j["weights"]["dense2_w"]["data"][7] = "x"; }),
              HasSubstr("weight tensor dense2_w: data[7] is not a number"));
  EXPECT_THAT(error([](Json& j) { j["weights"]["lstm1_b"].erase("shape"); }),
              HasSubstr("weight tensor lstm1_b needs \"shape\" and \"data\""));
  EXPECT_EQ(error([](Json&) {}), "(loaded)");
}

TEST(DpmWeightFile, UnwritableFileIsAnError) {
  testing::TempDir dir;
  EXPECT_THROW(WriteDpmWeightFile(dir.Path("no/such/folder/m.weights.json"), testing::RandomModel(DpmArchitecture{})),
               ConfigError);
}

}  // namespace
}  // namespace slip
