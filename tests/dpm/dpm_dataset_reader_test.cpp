#include "engine/dpm/dpm_dataset_reader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "engine/core/config_error.h"
#include "tests/dpm/dpm_test_data.h"
#include "tests/support/temp_dir.h"

namespace slip {
namespace {

using ::testing::HasSubstr;

DpmDataset ThreeDemos() {
  DpmDataset ds;
  ds.collect_seed = 41;
  ds.frame_rate_hz = 100.0;
  ds.demos = {testing::RampDemo("train_a", 30, 0.2, 1.0, 1), testing::RampDemo("train_b", 45, 0.2, 3.2, 2),
              testing::RampDemo("train_a", 12, 0.1, 0.4, 3)};
  ds.demos[1].opening_units = 9;
  ds.demos[1].time_to_180 = 0.25;
  ds.demos[2].friction_scale = 1.01;
  return ds;
}

void ExpectSameDemo(const DpmDemonstration& a, const DpmDemonstration& b) {
  EXPECT_EQ(a.object, b.object);
  EXPECT_EQ(a.opening_units, b.opening_units);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.grasp_offset, b.grasp_offset);
  EXPECT_EQ(a.object_tilt, b.object_tilt);
  EXPECT_EQ(a.friction_scale, b.friction_scale);
  EXPECT_EQ(a.baseline_spread, b.baseline_spread);
  EXPECT_EQ(a.time_to_180, b.time_to_180);
  EXPECT_EQ(a.baseline, b.baseline);
  EXPECT_EQ(a.static_frames, b.static_frames);
  EXPECT_EQ(a.dynamic_frames, b.dynamic_frames);
  EXPECT_EQ(a.label_angle, b.label_angle);
  EXPECT_EQ(a.true_angle, b.true_angle);
  EXPECT_EQ(a.time, b.time);
}

std::string OpenError(const std::string& file) {
  try {
    DpmDatasetReader reader(file);
    for (int k = 0; k < static_cast<int>(reader.index().demos.size()); ++k) reader.Demo(k);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(read)";
}

TEST(DpmDatasetReader, IndexHoldsObjectsAndLabels) {
  testing::TempDir dir;
  const DpmDataset ds = ThreeDemos();
  WriteDpmDataset(dir.Path("d.h5"), ds);
  const DpmDatasetReader reader(dir.Path("d.h5"));
  const DpmDatasetIndex& index = reader.index();
  EXPECT_EQ(index.collect_seed, 41u);
  EXPECT_EQ(index.frame_rate_hz, 100.0);
  ASSERT_EQ(index.demos.size(), 3u);
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(index.demos[k].object, ds.demos[k].object);
    EXPECT_EQ(index.demos[k].label_angle, ds.demos[k].label_angle);
  }
  EXPECT_EQ(index.demos[2].frames(), 12);
  // the in-memory index is the same
  const DpmDatasetIndex mem = DpmIndexOf(ds);
  EXPECT_EQ(mem.demos[1].label_angle, index.demos[1].label_angle);
}

TEST(DpmDatasetReader, DemosOnDemandEqualTheWholeRead) {
  testing::TempDir dir;
  const DpmDataset ds = ThreeDemos();
  WriteDpmDataset(dir.Path("d.h5"), ds);
  DpmDatasetReader reader(dir.Path("d.h5"));
  // any order, repeated
  ExpectSameDemo(reader.Demo(2), ds.demos[2]);
  ExpectSameDemo(reader.Demo(0), ds.demos[0]);
  ExpectSameDemo(reader.Demo(1), ds.demos[1]);
  ExpectSameDemo(reader.Demo(2), ds.demos[2]);
  const DpmDataset all = reader.ReadAll();
  const DpmDataset whole = ReadDpmDataset(dir.Path("d.h5"));
  ASSERT_EQ(all.demos.size(), whole.demos.size());
  EXPECT_EQ(all.collect_seed, whole.collect_seed);
  for (size_t k = 0; k < all.demos.size(); ++k) ExpectSameDemo(all.demos[k], whole.demos[k]);
  EXPECT_THAT(OpenError(dir.Path("d.h5")), "(read)");
  try {
    reader.Demo(3);
    ADD_FAILURE() << "read a demo past the end";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("d.h5: no demonstration 3"));
  }
}

TEST(DpmDatasetReader, BadFilesGiveOneLineNamingTheFile) {
  testing::TempDir dir;
  EXPECT_THAT(OpenError(dir.Path("none.h5")), HasSubstr("none.h5: cannot open the dataset file"));
  EXPECT_THAT(OpenError(dir.Write("junk.h5", "not hdf5 at all")), HasSubstr("junk.h5: not an HDF5 file"));
  // a truncated copy: fails when opened or when a demo is read, never crashes
  WriteDpmDataset(dir.Path("full.h5"), ThreeDemos());
  const auto size = std::filesystem::file_size(dir.Path("full.h5"));
  for (const double share : {0.9, 0.5, 0.1}) {
    const std::string cut = dir.Path("cut.h5");
    std::filesystem::copy_file(dir.Path("full.h5"), cut, std::filesystem::copy_options::overwrite_existing);
    std::filesystem::resize_file(cut, static_cast<uintmax_t>(share * static_cast<double>(size)));
    EXPECT_THAT(OpenError(cut), HasSubstr("cut.h5: ")) << share;
  }
}

}  // namespace
}  // namespace slip
