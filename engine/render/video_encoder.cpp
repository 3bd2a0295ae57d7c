#include "engine/render/video_encoder.h"

#include <sys/wait.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace slip {
namespace {

std::string Quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

bool HasEncoder(const std::string& ffmpeg, const std::string& name) {
  const std::string cmd = Quote(ffmpeg) + " -hide_banner -loglevel error -h encoder=" + name + " 2>/dev/null";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return false;
  char buffer[256];
  bool found = false;
  while (std::fgets(buffer, sizeof(buffer), p)) found |= std::string(buffer).find("Encoder " + name) != std::string::npos;
  pclose(p);
  return found;
}

}  // namespace

std::string FindFfmpeg() {
  if (const char* env = std::getenv("SLIPSIM_FFMPEG")) return std::filesystem::exists(env) ? env : "";
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const std::filesystem::path candidate = std::filesystem::path(dir) / "ffmpeg";
    std::error_code ec;
    if (!dir.empty() && std::filesystem::is_regular_file(candidate, ec)) return candidate.string();
  }
  return "";
}

VideoEncoder::VideoEncoder(const std::string& ffmpeg, const std::string& file, int width, int height, double fps)
    : width_(width), height_(height), file_(file) {
  if (ffmpeg.empty()) {
    error_ = "ffmpeg not found";
    return;
  }
  // yuv420p needs even sizes: crop a last odd row/column
  const std::string codec = HasEncoder(ffmpeg, "libx264") ? "-c:v libx264 -preset veryfast -crf 20"
                                                          : "-c:v mpeg4 -q:v 3";
  std::ostringstream cmd;
  cmd << Quote(ffmpeg) << " -y -hide_banner -loglevel error -f rawvideo -pix_fmt rgba -s " << width << "x" << height
      << " -r " << fps << " -i - -vf 'crop=trunc(iw/2)*2:trunc(ih/2)*2' " << codec << " -pix_fmt yuv420p "
      << "-movflags +faststart " << Quote(file);
  std::signal(SIGPIPE, SIG_IGN);  // a dying ffmpeg makes Write fail instead of killing us
  pipe_ = popen(cmd.str().c_str(), "w");
  if (!pipe_) error_ = "cannot start ffmpeg";
}

VideoEncoder::~VideoEncoder() { Finish(); }

bool VideoEncoder::Write(const Image& frame) {
  if (!pipe_ || frame.width != width_ || frame.height != height_) return false;
  return std::fwrite(frame.rgba.data(), 1, frame.rgba.size(), pipe_) == frame.rgba.size();
}

bool VideoEncoder::Finish() {
  if (!pipe_) return false;
  const int status = pclose(pipe_);
  pipe_ = nullptr;
  const bool ok = status != -1 && WIFEXITED(status) && WEXITSTATUS(status) == 0 && std::filesystem::exists(file_);
  if (!ok) error_ = "ffmpeg failed (exit status " + std::to_string(status) + ")";
  return ok;
}

}  // namespace slip
