#include "engine/render/image.h"

#include <algorithm>

#include "engine/core/config_error.h"

#include <stb_image_write.h>  // libstb (Debian) carries the implementation
#include <stb_easy_font.h>

namespace slip {

Image::Image(int w, int h, std::array<uint8_t, 4> fill) : width(w), height(h), rgba(static_cast<size_t>(w) * h * 4) {
  for (size_t i = 0; i < rgba.size(); i += 4) std::copy(fill.begin(), fill.end(), rgba.begin() + i);
}

void WritePng(const Image& image, const std::string& file, int compression) {
  stbi_write_png_compression_level = std::clamp(compression, 1, 9);
  if (image.width <= 0 || image.height <= 0 ||
      !stbi_write_png(file.c_str(), image.width, image.height, 4, image.rgba.data(), image.width * 4))
    ThrowConfigError({file, 0, "", ""}, "cannot write PNG", "check that the folder exists and is writable");
}

void Blit(const Image& src, Image& dst, int x, int y) {
  const int x0 = std::max(0, x), x1 = std::min(dst.width, x + src.width);
  if (x1 <= x0) return;
  for (int row = std::max(0, y); row < std::min(dst.height, y + src.height); ++row)
    std::copy(src.At(x0 - x, row - y), src.At(x1 - x - 1, row - y) + 4, dst.At(x0, row));
}

Image Downscale(const Image& src, int factor) {
  factor = std::max(1, factor);
  if (factor == 1) return src;
  Image out(src.width / factor, src.height / factor);
  const int n = factor * factor;
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x)
      for (int c = 0; c < 4; ++c) {
        int sum = 0;
        for (int j = 0; j < factor; ++j)
          for (int i = 0; i < factor; ++i) sum += src.At(x * factor + i, y * factor + j)[c];
        out.At(x, y)[c] = static_cast<uint8_t>((sum + n / 2) / n);
      }
  return out;
}

Image ComposeStrip(const std::vector<Image>& frames, int factor, int gap, std::array<uint8_t, 4> fill) {
  if (frames.empty()) return Image();
  std::vector<Image> small;
  for (const Image& f : frames) small.push_back(Downscale(f, factor));
  const int w = small[0].width, h = small[0].height, n = static_cast<int>(small.size());
  Image strip(n * w + (n + 1) * gap, h + 2 * gap, fill);
  for (int i = 0; i < n; ++i) Blit(small[i], strip, gap + i * (w + gap), gap);
  return strip;
}

void DrawLabel(Image& image, int x, int y, const std::string& text, int scale, std::array<uint8_t, 4> colour) {
  // stb_easy_font emits quads (4 vertices of x, y, z, colour = 16 bytes each) in 1x pixels
  thread_local char buffer[64 * 1024];
  const int quads = stb_easy_font_print(0, 0, const_cast<char*>(text.c_str()), nullptr, buffer, sizeof(buffer));
  const int w = stb_easy_font_width(const_cast<char*>(text.c_str())) * scale;
  const int h = stb_easy_font_height(const_cast<char*>(text.c_str())) * scale;
  auto fill_rect = [&](int rx0, int ry0, int rx1, int ry1, std::array<uint8_t, 4> c, float alpha) {
    for (int py = std::max(0, ry0); py < std::min(image.height, ry1); ++py)
      for (int px = std::max(0, rx0); px < std::min(image.width, rx1); ++px) {
        uint8_t* p = image.At(px, py);
        for (int k = 0; k < 3; ++k) p[k] = static_cast<uint8_t>(p[k] + alpha * (c[k] - p[k]));
      }
  };
  const int pad = 2 * scale;
  fill_rect(x - pad, y - pad, x + w + pad, y + h, {0, 0, 0, 255}, 0.55f);
  for (int q = 0; q < quads; ++q) {
    const float* v = reinterpret_cast<const float*>(buffer + q * 64);
    const float k = static_cast<float>(scale);
    fill_rect(x + static_cast<int>(v[0] * k), y + static_cast<int>(v[1] * k), x + static_cast<int>(v[8] * k),
              y + static_cast<int>(v[9] * k), colour, 1.0f);
  }
}

}  // namespace slip
