#include "engine/dpm/dpm_model_archive.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "engine/core/config_error.h"
#include "engine/dpm/dpm_forward.h"
#include "engine/dpm/dpm_torch_net.h"
#include "engine/dpm/dpm_weight_file.h"
#include "tests/dpm/dpm_test_data.h"
#include "tests/support/temp_dir.h"

namespace slip {
namespace {

using ::testing::HasSubstr;
using Json = nlohmann::json;

std::string ArchiveError(const std::string& file) {
  try {
    LoadDpmArchive(file);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(loaded)";
}

// an archive whose metadata went through `edit` and which lacks `drop_tensor` (weights as saved)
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

TEST(DpmModelArchive, SavesTheArchiveAndThePlainWeightFileWithTheSameModel) {
  testing::TempDir dir;
  DpmArchitecture arch;
  arch.lstm_hidden = 12;
  arch.dense1 = 20;
  arch.dense2 = 10;
  const DpmModel model = testing::RandomModel(arch);
  SaveDpmModel(dir.Path("m.pt"), model);
  ASSERT_TRUE(std::filesystem::exists(dir.Path("m.weights.json")));
  const DpmModel archive = LoadDpmArchive(dir.Path("m.pt"));
  const auto plain = LoadDpmModel(dir.Path("m.pt"));
  EXPECT_EQ(archive.architecture.lstm_hidden, 12);
  EXPECT_EQ(archive.normalization.input_mean, plain->normalization.input_mean);
  for (const DpmTensorShape& s : DpmTensorShapes(arch, kDpmMaxFeatures)) {
    EXPECT_TRUE((DpmTensor(archive, s.name).array() == DpmTensor(*plain, s.name).array()).all()) << s.name;
    EXPECT_TRUE((DpmTensor(archive, s.name).array() == DpmTensor(model, s.name).array()).all()) << s.name;
  }
}

TEST(DpmModelArchive, ThePlainWeightFileReproducesTheArchivesPredictions) {
  // LibTorch on the archive's weights against the Eigen forward pass on the plain file's
  testing::TempDir dir;
  SaveDpmModel(dir.Path("m.pt"), testing::RandomModel(DpmArchitecture{}, 11));
  DpmNet net = MakeDpmNet(LoadDpmArchive(dir.Path("m.pt")));
  net->eval();
  const auto plain = LoadDpmModel(dir.Path("m.pt"));
  DpmForward forward(*plain, 1);
  double worst = 0.0;
  for (unsigned seed : {1u, 2u, 3u, 4u}) {
    std::srand(seed);
    const Eigen::MatrixXf w = Eigen::MatrixXf::Random(kDpmMaxFeatures, kDpmWindow) * 2.0f;
    torch::Tensor x = torch::empty({1, kDpmWindow, kDpmMaxFeatures});
    for (int t = 0; t < kDpmWindow; ++t)
      for (int f = 0; f < kDpmMaxFeatures; ++f) x[0][t][f] = w(f, t);
    torch::NoGradGuard no_grad;
    const torch::Tensor y = net->forward(x);
    forward.RunTrunk(w);
    std::array<double, kDpmHorizon> angles{};
    forward.Deterministic(angles);
    for (int k = 0; k < kDpmHorizon; ++k) {
      const double expected = plain->normalization.target_mean + plain->normalization.target_scale * y[0][k].item<double>();
      worst = std::max(worst, std::abs(angles[k] - expected));
    }
  }
  EXPECT_LT(worst, 1e-5) << "largest difference [rad]";
}

TEST(DpmModelArchive, MissingCorruptAndMismatchedArchivesAreNamed) {
  testing::TempDir dir;
  EXPECT_THAT(ArchiveError(dir.Path("none.pt")), HasSubstr("none.pt: cannot open the model file"));
  const std::string junk = dir.Write("junk.pt", "this is not a LibTorch archive");
  EXPECT_THAT(ArchiveError(junk), HasSubstr("junk.pt: not a DPM model file"));
  SaveDpmModel(dir.Path("m.pt"), testing::RandomModel(DpmArchitecture{}));
  std::ifstream in(dir.Path("m.pt"), std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string cut = dir.Write("cut.pt", bytes.substr(0, bytes.size() / 2));
  EXPECT_THAT(ArchiveError(cut), HasSubstr("cut.pt: not a DPM model file"));
  for (const std::string& e : {ArchiveError(junk), ArchiveError(cut)}) EXPECT_EQ(e.find('\n'), std::string::npos);
  EXPECT_THAT(ArchiveError(WriteEdited(dir, [](Json& j) { j["format_version"] = 99; })),
              HasSubstr("model format version 99"));
  EXPECT_THAT(ArchiveError(WriteEdited(dir, [](Json& j) { j["architecture"]["lstm_hidden"] = 16; })),
              HasSubstr("weight tensor lstm0_w_ih has shape [256, 58], the architecture needs [64, 58]"));
  EXPECT_THAT(ArchiveError(WriteEdited(dir, [](Json&) {}, "dense3_b")), HasSubstr("missing weight tensor dense3_b"));
  EXPECT_EQ(ArchiveError(WriteEdited(dir, [](Json&) {})), "(loaded)");
}

}  // namespace
}  // namespace slip
