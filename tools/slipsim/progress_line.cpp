#include "tools/slipsim/progress_line.h"

#include <fmt/format.h>
#include <unistd.h>

namespace slip::cli {

ProgressLine::ProgressLine(bool enabled)
    : ProgressLine(enabled ? stderr : nullptr, isatty(STDERR_FILENO) == 1, 5.0) {}

ProgressLine::ProgressLine(std::FILE* out, bool live, double plain_interval_s)
    : out_(out), live_(live), plain_interval_(plain_interval_s), start_(std::chrono::steady_clock::now()) {}

ProgressLine::~ProgressLine() { Finish(); }

std::string ProgressLine::Text(const std::string& label, int done, int total, const std::string& suffix) const {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (live_) {
    constexpr int kWidth = 30;
    const int filled = total > 0 ? kWidth * std::min(done, total) / total : 0;
    return fmt::format("{:<10} [{}{}] {}/{} {:.1f} s {}", label, std::string(filled, '#'),
                       std::string(kWidth - filled, '.'), done, total, elapsed, suffix);
  }
  const int percent = total > 0 ? 100 * done / total : 0;
  return fmt::format("{}: {}/{} ({}%), {:.1f} s{}{}", label, done, total, percent, elapsed, suffix.empty() ? "" : ", ",
                     suffix);
}

void ProgressLine::Update(const std::string& label, int done, int total, const std::string& suffix) {
  if (out_ == nullptr) return;
  if (label != label_) {
    Finish();
    label_ = label;
    if (live_) last_ = {};
  }
  const auto now = std::chrono::steady_clock::now();
  const bool last = done >= total;
  if (live_) {
    if (!last && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    fmt::print(out_, "\r{}\x1b[K", Text(label, done, total, suffix));
    open_ = true;
  } else {
    pending_ = Text(label, done, total, suffix);
    if (last_ == std::chrono::steady_clock::time_point{}) last_ = start_;
    if (!last && now - last_ < plain_interval_) return;
    last_ = now;
    fmt::print(out_, "{}\n", pending_);
    pending_.clear();
  }
  std::fflush(out_);
}

void ProgressLine::Finish() {
  if (out_ == nullptr) return;
  if (open_) fmt::print(out_, "\n");
  if (!pending_.empty()) fmt::print(out_, "{}\n", pending_);
  open_ = false;
  pending_.clear();
  std::fflush(out_);
}

}  // namespace slip::cli
