#include "engine/dpm/dpm_dataset_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "engine/core/config_error.h"
#include "tests/dpm/dpm_test_data.h"
#include "tests/support/temp_dir.h"
#include "slip_build_info.h"

namespace slip {
namespace {

using ::testing::HasSubstr;

DpmDataset TwoDemos() {
  DpmDataset ds;
  ds.collect_seed = 77;
  ds.demos = {testing::RampDemo("train_a", 30, 0.2, 1.0, 1), testing::RampDemo("train_b", 25, 0.2, 3.2, 2)};
  ds.demos[0].opening_units = 5;
  ds.demos[1].opening_units = 9;
  ds.demos[1].time_to_180 = 0.25;
  ds.demos[1].grasp_offset = 0.001;
  return ds;
}

std::string ReadError(const std::string& file) {
  try {
    ReadDpmDataset(file);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(read)";
}

TEST(DpmDatasetFile, RoundTrip) {
  testing::TempDir dir;
  const DpmDataset ds = TwoDemos();
  WriteDpmDataset(dir.Path("d.h5"), ds);
  const DpmDataset back = ReadDpmDataset(dir.Path("d.h5"));
  EXPECT_EQ(back.collect_seed, 77u);
  EXPECT_DOUBLE_EQ(back.frame_rate_hz, 100.0);
  ASSERT_EQ(back.demos.size(), 2u);
  const DpmDemonstration &a = ds.demos[1], &b = back.demos[1];
  EXPECT_EQ(b.object, "train_b");
  EXPECT_EQ(b.opening_units, 9);
  EXPECT_EQ(b.seed, a.seed);
  EXPECT_DOUBLE_EQ(b.grasp_offset, 0.001);
  EXPECT_DOUBLE_EQ(b.time_to_180, 0.25);
  EXPECT_EQ(b.baseline, a.baseline);
  EXPECT_EQ(b.static_frames, a.static_frames);
  EXPECT_EQ(b.dynamic_frames, a.dynamic_frames);
  EXPECT_EQ(b.label_angle, a.label_angle);
  EXPECT_EQ(b.true_angle, a.true_angle);
  EXPECT_EQ(b.time, a.time);
}

TEST(DpmDatasetFile, BadFilesGiveOneClearLine) {
  testing::TempDir dir;
  EXPECT_THAT(ReadError(dir.Path("none.h5")), HasSubstr("none.h5: cannot open the dataset file"));
  EXPECT_THAT(ReadError(dir.Write("junk.h5", "not hdf5 at all")), HasSubstr("junk.h5: not an HDF5 file"));
  EXPECT_THAT(ReadError(dir.Path("none_dir/x.h5")), HasSubstr("cannot open"));
  try {
    WriteDpmDataset(dir.Path("no/such/dir/x.h5"), TwoDemos());
    ADD_FAILURE() << "wrote into a missing folder";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("cannot create the file"));
  }
}

// the README's h5py example, run on a written file (skipped without Debian's python3-h5py)
TEST(DpmDatasetFile, ReadmePythonExampleReadsTheFile) {
  if (std::system("/usr/bin/python3 -c 'import h5py, numpy' >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "no /usr/bin/python3 with h5py";
  std::ifstream readme(std::string(SLIP_SOURCE_DIR) + "/README.md");
  std::stringstream text;
  text << readme.rdbuf();
  const std::string s = text.str();
  const size_t marker = s.find("<!-- dpm-h5py-example -->");
  ASSERT_NE(marker, std::string::npos) << "README.md has no <!-- dpm-h5py-example --> block";
  const size_t begin = s.find("```python\n", marker);
  ASSERT_NE(begin, std::string::npos);
  const size_t end = s.find("```", begin + 10);
  ASSERT_NE(end, std::string::npos);
  const std::string example = s.substr(begin + 10, end - begin - 10);
  testing::TempDir dir;
  WriteDpmDataset(dir.Path("demos.h5"), TwoDemos());
  const std::string script = dir.Write("example.py", example + "\nassert n_demos == 2 and static.shape == (30, 56)\n");
  const std::string cmd = "cd '" + dir.Path("") + "' && /usr/bin/python3 example.py > out.txt 2>&1";
  const int rc = std::system(cmd.c_str());
  std::ifstream out(dir.Path("out.txt"));
  std::stringstream o;
  o << out.rdbuf();
  EXPECT_EQ(rc, 0) << o.str();
}

}  // namespace
}  // namespace slip
