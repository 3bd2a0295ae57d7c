#pragma once
// Writes rendered frames: numbered PNGs, an MP4 (when ffmpeg is installed) and a strip of N frames
// evenly spaced over a time range chosen at the end (e.g. from the slope to the end of a slip),
// each labelled. Keeps a downscaled copy of every frame for the strip, not the frames themselves.
// PNGs are encoded on a writer thread (a few frames queued) while the next frame is simulated.

#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <string>
#include <vector>

#include "engine/render/image.h"
#include "engine/render/video_encoder.h"

namespace slip {

struct FrameRecorderConfig {
  std::string folder;                 // created if missing
  double fps = 30.0;                  // [1/s] of the video
  bool png = true;                    // frame_00000.png, ...
  bool video = true;                  // <video_name>.mp4 when ffmpeg is there
  std::string video_name = "video";
  int png_compression = 1;            // zlib level 1..9 (fast .. small)
  int strip_frames = 0;               // N frames in strip.png; 0 = none
  int strip_width = 2400;             // [px] at most, the strip's frames scaled down to fit
};

struct FrameRecorderSummary {
  int frames = 0;
  std::string first_png, video, strip;   // paths written ("" = none)
  std::string video_note;                // why there is no video, if there is none
  double png_seconds = 0.0;              // [s] writer-thread time spent encoding PNGs
  double video_seconds = 0.0;            // [s] wall time spent piping to ffmpeg
};

class FrameRecorder {
 public:
  explicit FrameRecorder(const FrameRecorderConfig& config);   // throws ConfigError if the folder cannot be made
  ~FrameRecorder();

  /// One frame at simulated time `time` [s]; `strip_label` is written under it in the strip.
  void Add(const Image& frame, double time, const std::string& strip_label);
  /// Composes the strip from the frames nearest to N times evenly spaced over [t0, t1] (the whole
  /// recording when t1 <= t0), closes the video. `label` (optional) replaces the strip labels given
  /// to Add by one made from the frame's time, when that needs the end of the run to be known.
  FrameRecorderSummary Finish(double t0 = 0.0, double t1 = -1.0,
                              const std::function<std::string(double time)>& label = {});

 private:
  struct Thumb {
    double time;
    std::string label;
    Image image;
  };
  void WritePngs();   // the writer thread

  FrameRecorderConfig config_;
  std::thread writer_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::pair<std::string, Image>> queue_;   // (file, frame) to encode
  bool done_ = false;
  std::string write_error_;
  std::unique_ptr<VideoEncoder> video_;
  std::vector<Thumb> thumbs_;
  int strip_factor_ = 0;
  FrameRecorderSummary summary_;
};

}  // namespace slip
