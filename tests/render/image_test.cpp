#include "engine/render/image.h"

#include <gtest/gtest.h>
#include <stb_image.h>

#include "engine/core/config_error.h"
#include "tests/support/temp_dir.h"

namespace slip {
namespace {

TEST(Image, BlitClipsAtTheBorders) {
  Image dst(4, 3, {0, 0, 0, 255});
  const Image src(3, 3, {9, 8, 7, 255});
  Blit(src, dst, 2, -1);
  EXPECT_EQ(dst.At(2, 0)[0], 9);
  EXPECT_EQ(dst.At(3, 1)[1], 8);
  EXPECT_EQ(dst.At(3, 2)[0], 0);  // src row 3 does not exist
  EXPECT_EQ(dst.At(1, 0)[0], 0);
}

TEST(Image, DownscaleAveragesBlocks) {
  Image src(4, 2, {0, 0, 0, 255});
  src.At(0, 0)[0] = 200;
  src.At(1, 1)[0] = 100;
  const Image out = Downscale(src, 2);
  ASSERT_EQ(out.width, 2);
  ASSERT_EQ(out.height, 1);
  EXPECT_EQ(out.At(0, 0)[0], 75);
  EXPECT_EQ(out.At(1, 0)[0], 0);
}

TEST(Image, StripPlacesFramesSideBySide) {
  std::vector<Image> frames{Image(8, 6, {255, 0, 0, 255}), Image(8, 6, {0, 255, 0, 255}), Image(8, 6, {0, 0, 255, 255})};
  const Image strip = ComposeStrip(frames, 2, 1);
  EXPECT_EQ(strip.width, 3 * 4 + 4 * 1);
  EXPECT_EQ(strip.height, 3 + 2);
  EXPECT_EQ(strip.At(1, 1)[0], 255);
  EXPECT_EQ(strip.At(1 + 5, 1)[1], 255);
  EXPECT_EQ(strip.At(1 + 10, 1)[2], 255);
  EXPECT_EQ(strip.At(0, 0)[1], 255);  // the white gap
}

TEST(Image, LabelsDrawLightTextOnADarkBox) {
  Image image(200, 40, {128, 128, 128, 255});
  DrawLabel(image, 10, 10, "t = 1.25 s  90 deg", 2);
  int white = 0, dark = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      white += image.At(x, y)[0] == 255;
      dark += image.At(x, y)[0] < 100;
    }
  EXPECT_GT(white, 50);
  EXPECT_GT(dark, 200);
}

TEST(Image, PngRoundTrips) {
  testing::TempDir dir;
  Image image(5, 4, {10, 20, 30, 255});
  image.At(4, 3)[0] = 250;
  const std::string file = dir.Path("a.png");
  WritePng(image, file);
  int w = 0, h = 0, n = 0;
  unsigned char* data = stbi_load(file.c_str(), &w, &h, &n, 4);
  ASSERT_NE(data, nullptr);
  EXPECT_EQ(w, 5);
  EXPECT_EQ(h, 4);
  EXPECT_EQ(data[0], 10);
  EXPECT_EQ(data[(3 * 5 + 4) * 4], 250);
  stbi_image_free(data);
  EXPECT_THROW(WritePng(image, dir.Path("missing/b.png")), ConfigError);
}

}  // namespace
}  // namespace slip
