#pragma once
// A one-line progress bar on stderr for the DPM commands (collect, train, analyze).

#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <string>

namespace slip::cli {

class ProgressBar {
 public:
  explicit ProgressBar(bool enabled = true) : enabled_(enabled), start_(std::chrono::steady_clock::now()) {}
  ~ProgressBar() { Finish(); }

  /// Redraws at most ~10 times a second (and always at done == total).
  void Update(const std::string& label, int done, int total, const std::string& suffix = "") {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    if (done < total && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    constexpr int kWidth = 30;
    const int filled = total > 0 ? kWidth * done / total : 0;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    fmt::print(stderr, "\r{:<10} [{}{}] {}/{} {:.1f} s {}\x1b[K", label, std::string(filled, '#'),
               std::string(kWidth - filled, '.'), done, total, elapsed, suffix);
    std::fflush(stderr);
    open_ = true;
  }
  /// Ends the line (once).
  void Finish() {
    if (open_) fmt::print(stderr, "\n");
    open_ = false;
  }

 private:
  bool enabled_;
  bool open_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace slip::cli
