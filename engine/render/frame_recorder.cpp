#include "engine/render/frame_recorder.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "engine/core/config_error.h"

namespace slip {
namespace {

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace

FrameRecorder::FrameRecorder(const FrameRecorderConfig& config) : config_(config) {
  std::error_code ec;
  std::filesystem::create_directories(config_.folder, ec);
  if (ec || !std::filesystem::is_directory(config_.folder))
    ThrowConfigError({config_.folder, 0, "", ""}, "cannot create the output folder", "check the path and permissions");
}

FrameRecorder::~FrameRecorder() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    done_ = true;
  }
  changed_.notify_all();
  if (writer_.joinable()) writer_.join();
}

void FrameRecorder::WritePngs() {
  // encode queued frames until told to stop and the queue is empty
  for (;;) {
    std::pair<std::string, Image> job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      changed_.wait(lock, [this] { return done_ || !queue_.empty(); });
      if (queue_.empty()) return;
      job = std::move(queue_.front());
      queue_.pop_front();
    }
    changed_.notify_all();
    const auto t = std::chrono::steady_clock::now();
    try {
      WritePng(job.second, job.first, config_.png_compression);
    } catch (const ConfigError& e) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (write_error_.empty()) write_error_ = e.what();
    }
    std::lock_guard<std::mutex> lock(mutex_);
    summary_.png_seconds += Seconds(t);
  }
}

void FrameRecorder::Add(const Image& frame, double time, const std::string& strip_label) {
  const int index = summary_.frames++;
  if (config_.png) {
    char name[32];
    std::snprintf(name, sizeof(name), "frame_%05d.png", index);
    const std::string file = (std::filesystem::path(config_.folder) / name).string();
    if (index == 0) {
      WritePng(frame, file, config_.png_compression);  // a bad folder shows here, on this thread
      summary_.first_png = file;
      writer_ = std::thread([this] { WritePngs(); });
    } else {
      std::unique_lock<std::mutex> lock(mutex_);
      changed_.wait(lock, [this] { return queue_.size() < 4; });
      if (!write_error_.empty()) ThrowConfigError({config_.folder, 0, "", ""}, write_error_, "check the disk");
      queue_.emplace_back(file, frame);
      lock.unlock();
      changed_.notify_all();
    }
  }
  if (config_.video && index == 0) {
    const std::string ffmpeg = FindFfmpeg();
    const std::string file = (std::filesystem::path(config_.folder) / (config_.video_name + ".mp4")).string();
    video_ = std::make_unique<VideoEncoder>(ffmpeg, file, frame.width, frame.height, config_.fps);
    if (!video_->ok()) {
      summary_.video_note = video_->error() + ": no MP4 (install ffmpeg for one)";
      video_.reset();
    } else {
      summary_.video = file;
    }
  }
  if (video_) {
    const auto t = std::chrono::steady_clock::now();
    if (!video_->Write(frame)) {
      summary_.video_note = "ffmpeg stopped taking frames: no MP4";
      summary_.video.clear();
      video_.reset();
    }
    summary_.video_seconds += Seconds(t);
  }
  if (config_.strip_frames > 0) {
    if (strip_factor_ == 0)
      strip_factor_ = std::max(1, static_cast<int>(std::ceil(static_cast<double>(frame.width) * config_.strip_frames /
                                                              config_.strip_width)));
    thumbs_.push_back({time, strip_label, Downscale(frame, strip_factor_)});
  }
}

FrameRecorderSummary FrameRecorder::Finish(double t0, double t1, const std::function<std::string(double)>& label) {
  // the queued PNGs first
  {
    std::lock_guard<std::mutex> lock(mutex_);
    done_ = true;
  }
  changed_.notify_all();
  if (writer_.joinable()) writer_.join();
  if (!write_error_.empty()) ThrowConfigError({config_.folder, 0, "", ""}, write_error_, "check the disk");
  if (video_) {
    const auto t = std::chrono::steady_clock::now();
    if (!video_->Finish()) {
      summary_.video_note = video_->error() + ": no MP4";
      summary_.video.clear();
    }
    video_.reset();
    summary_.video_seconds += Seconds(t);
  }
  if (config_.strip_frames > 0 && !thumbs_.empty()) {
    // the thumbnail nearest to each of N evenly spaced times
    if (t1 <= t0) {
      t0 = thumbs_.front().time;
      t1 = thumbs_.back().time;
    }
    const int n = config_.strip_frames;
    std::vector<Image> picked;
    for (int i = 0; i < n; ++i) {
      const double t = n == 1 ? t1 : t0 + (t1 - t0) * i / (n - 1);
      const auto best = std::min_element(thumbs_.begin(), thumbs_.end(), [t](const Thumb& a, const Thumb& b) {
        return std::abs(a.time - t) < std::abs(b.time - t);
      });
      Image image = best->image;
      const int scale = image.height >= 300 ? 2 : 1;
      DrawLabel(image, 6 * scale, image.height - 14 * scale, label ? label(best->time) : best->label, scale);
      picked.push_back(std::move(image));
    }
    summary_.strip = (std::filesystem::path(config_.folder) / "strip.png").string();
    WritePng(ComposeStrip(picked, 1, 4), summary_.strip, 6);
    thumbs_.clear();
  }
  return summary_;
}

}  // namespace slip
