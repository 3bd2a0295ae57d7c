#pragma once
// An 8-bit RGBA image (top row first), PNG output, strips of frames and small text labels.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace slip {

struct Image {
  int width = 0, height = 0;          // [px]
  std::vector<uint8_t> rgba;          // width * height * 4, row 0 = top

  Image() = default;
  Image(int w, int h, std::array<uint8_t, 4> fill = {0, 0, 0, 255});
  uint8_t* At(int x, int y) { return rgba.data() + (static_cast<size_t>(y) * width + x) * 4; }
  const uint8_t* At(int x, int y) const { return rgba.data() + (static_cast<size_t>(y) * width + x) * 4; }
};

/// Writes a PNG (zlib level `compression`, 1 fast .. 9 small). Throws ConfigError "file: cannot write PNG".
void WritePng(const Image& image, const std::string& file, int compression = 4);

/// Copies `src` into `dst` with its top-left corner at (x, y), clipped to dst.
void Blit(const Image& src, Image& dst, int x, int y);

/// Box-filter downscale by an integer factor >= 1.
Image Downscale(const Image& src, int factor);

/// Images side by side, each scaled down by `factor`, separated by `gap` pixels of `fill`
/// (all the same size).
Image ComposeStrip(const std::vector<Image>& frames, int factor, int gap = 4,
                   std::array<uint8_t, 4> fill = {255, 255, 255, 255});

/// Draws text (ASCII, stb_easy_font's 6x11 px glyphs times `scale`) with its top-left at (x, y),
/// over a dark box so it reads on any background.
void DrawLabel(Image& image, int x, int y, const std::string& text, int scale = 2,
               std::array<uint8_t, 4> colour = {255, 255, 255, 255});

}  // namespace slip
