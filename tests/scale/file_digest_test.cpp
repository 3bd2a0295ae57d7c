// FileDigest / FilesDigest: contents decide the digest, paths do not; an unreadable file is named.
#include "engine/scale/file_digest.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "engine/core/config_error.h"

namespace slip::scale {
namespace {

class FileDigestTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("slip_digest_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string Write(const std::string& name, const std::string& bytes) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  }
  std::filesystem::path dir_;
};

TEST_F(FileDigestTest, TheEmptyFileIsTheFnvOffsetAndOneByteChangesTheDigest) {
  EXPECT_EQ(FileDigest(Write("empty", "")), "cbf29ce484222325");
  // FNV-1a of "a" (the published test vector)
  EXPECT_EQ(FileDigest(Write("a", "a")), "af63dc4c8601ec8c");
  EXPECT_NE(FileDigest(Write("x1", "lateral_friction: 0.75\n")), FileDigest(Write("x2", "lateral_friction: 0.76\n")));
}

TEST_F(FileDigestTest, SeveralFilesByContentsInOrder) {
  const std::string a = Write("a.urdf", "<robot/>"), b = Write("a.contact.yaml", "format: x\n");
  const std::string a2 = Write("copy.urdf", "<robot/>"), b2 = Write("copy.contact.yaml", "format: x\n");
  EXPECT_EQ(FilesDigest({a, b}), FilesDigest({a2, b2}));  // the same files elsewhere
  EXPECT_NE(FilesDigest({a, b}), FilesDigest({b, a}));
  // bytes moved from one file to the next are another set of files
  EXPECT_NE(FilesDigest({Write("p", "ab"), Write("q", "c")}), FilesDigest({Write("r", "a"), Write("s", "bc")}));
  EXPECT_NE(FilesDigest({a}), FilesDigest({a, b}));
}

TEST_F(FileDigestTest, AnUnreadableFileIsNamed) {
  const std::string missing = (dir_ / "gone.stl").string();
  try {
    FilesDigest({Write("a", "a"), missing});
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("gone.stl: cannot read the file"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace slip::scale
