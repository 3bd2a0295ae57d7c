#pragma once
// MP4 output through an ffmpeg process (optional at run time): raw RGBA frames piped to its stdin,
// H.264 (libx264, yuv420p) or MPEG-4 part 2 when libx264 is missing.

#include <cstdio>
#include <string>

#include "engine/render/image.h"

namespace slip {

/// The ffmpeg on PATH (or $SLIPSIM_FFMPEG), empty when there is none.
std::string FindFfmpeg();

class VideoEncoder {
 public:
  /// Starts ffmpeg writing `file`; ok() is false (and error() says why) when it cannot.
  VideoEncoder(const std::string& ffmpeg, const std::string& file, int width, int height, double fps);
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  bool ok() const { return pipe_ != nullptr; }
  const std::string& error() const { return error_; }
  /// Appends a frame (must be width x height); false once ffmpeg has gone.
  bool Write(const Image& frame);
  /// Waits for ffmpeg; true when it wrote the file.
  bool Finish();

 private:
  FILE* pipe_ = nullptr;
  int width_, height_;
  std::string file_, error_;
};

}  // namespace slip
