// The files a model's fingerprint digests: the URDF, its sidecar when there is one, its meshes once each.
#include "engine/sim/model_source_files.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "engine/core/config_error.h"
#include "tests/support/temp_dir.h"

namespace slip {
namespace {

std::string Name(const std::string& path) { return std::filesystem::path(path).filename().string(); }

TEST(ModelSourceFilesTest, ABundledObjectIsItsUrdfSidecarAndMeshes) {
  const std::string urdf = ResolveObjectUrdf("train_b");
  const std::vector<std::string> files = ModelSourceFiles(urdf);
  ASSERT_EQ(files.size(), 4u);
  EXPECT_EQ(files[0], urdf);
  EXPECT_EQ(Name(files[1]), "train_b.contact.yaml");
  EXPECT_EQ(Name(files[2]), "train_b_collision.stl");
  EXPECT_EQ(Name(files[3]), "train_b_visual.obj");
  for (const std::string& f : files) EXPECT_TRUE(std::filesystem::exists(f)) << f;
}

TEST(ModelSourceFilesTest, APlainUrdfWithoutSidecarIsItselfAndAMeshUsedTwiceIsListedOnce) {
  testing::TempDir dir;
  dir.Write("m.stl", "solid m\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\n"
                     "endfacet\nendsolid m\n");
  const std::string mesh = "<geometry><mesh filename=\"m.stl\"/></geometry>";
  const std::string urdf = dir.Write("can.urdf",
      "<robot name=\"can\"><link name=\"body\"><inertial><mass value=\"0.1\"/><inertia ixx=\"1e-4\" iyy=\"1e-4\" "
      "izz=\"1e-4\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial><visual>" + mesh + "</visual><collision>" + mesh +
      "</collision></link></robot>\n");
  const std::vector<std::string> files = ModelSourceFiles(urdf);
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[0], urdf);
  EXPECT_EQ(Name(files[1]), "m.stl");
}

TEST(ModelSourceFilesTest, TheRigAddsTheArmAndGripperFirst) {
  const std::vector<std::string> files = SlipRigSourceFiles(SlipRigConfig{}, {ResolveObjectUrdf("train_b")});
  ASSERT_GT(files.size(), 6u);
  EXPECT_EQ(Name(files[0]), "ur5.urdf");
  EXPECT_EQ(Name(files.back()), "train_b_visual.obj");
  bool gripper_sidecar = false;
  for (const std::string& f : files) gripper_sidecar |= Name(f) == "robotiq_2f85_tactile.contact.yaml";
  EXPECT_TRUE(gripper_sidecar);  // the pads' rubber law lives there
}

TEST(ModelSourceFilesTest, AUrdfThatDoesNotLoadIsAConfigError) {
  testing::TempDir dir;
  EXPECT_THROW(ModelSourceFiles(dir.Write("broken.urdf", "<robot name=\"x\"><link name=\"a\">")), ConfigError);
  EXPECT_THROW(ModelSourceFiles(dir.Path("missing.urdf")), ConfigError);
}

}  // namespace
}  // namespace slip
