#pragma once
// Progress of a long command on stderr, for people and for logs: on a terminal one live line
// redrawn in place (at most 10 times a second); into a file or a pipe plain lines, at most one
// every 5 s plus the last state of each label (phase), so a log reads line by line. One helper for collect,
// train, analyze, evaluate, render and gridsearch.

#include <chrono>
#include <cstdio>
#include <string>

namespace slip::cli {

class ProgressLine {
 public:
  /// On stderr, live when stderr is a terminal; `enabled` false prints nothing.
  explicit ProgressLine(bool enabled = true);
  /// On `out`, live or plain as told, plain lines at most every `plain_interval_s` [s].
  ProgressLine(std::FILE* out, bool live, double plain_interval_s);
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  /// `label` done/total, elapsed time since construction and `suffix`. Always shown at
  /// done == total; a new label ends the previous one's line.
  void Update(const std::string& label, int done, int total, const std::string& suffix = "");
  /// Ends the live line, or writes the last plain state not yet shown (once).
  void Finish();

 private:
  std::string Text(const std::string& label, int done, int total, const std::string& suffix) const;

  std::FILE* out_ = nullptr;
  bool live_ = false;
  std::chrono::duration<double> plain_interval_{5.0};
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_{};
  std::string label_;
  std::string pending_;    // plain mode: the latest state not yet written
  bool open_ = false;      // live mode: a line is drawn and not ended
};

}  // namespace slip::cli
