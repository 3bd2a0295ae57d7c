#pragma once
// This process's peak resident set so far, for the memory figures commands report.

#include <sys/resource.h>

namespace slip::cli {

/// [bytes] getrusage's ru_maxrss (Linux reports KiB).
inline double PeakRssBytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) * 1024.0;
}

}  // namespace slip::cli
