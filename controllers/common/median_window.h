#pragma once
// The median of the latest n values (n <= kMax): the controllers' guard against the DPM's
// single-frame outliers. noexcept and allocation-free.

#include <algorithm>
#include <array>

namespace slip {

class MedianWindow {
 public:
  static constexpr int kMax = 15;

  /// `size` values (clamped to 1..kMax); empty.
  explicit MedianWindow(int size = 1) noexcept : size_(std::clamp(size, 1, kMax)) {}
  void Reset() noexcept { count_ = next_ = 0; }
  void Push(double value) noexcept {
    values_[next_] = value;
    next_ = (next_ + 1) % size_;
    count_ = std::min(count_ + 1, size_);
  }
  bool empty() const noexcept { return count_ == 0; }
  int size() const noexcept { return size_; }
  /// The median of the values pushed since Reset, at most the latest `size` (the upper one of an even
  /// count); 0 when empty.
  double Median() const noexcept {
    if (count_ == 0) return 0.0;
    std::array<double, kMax> v = values_;
    const int mid = count_ / 2;
    std::nth_element(v.begin(), v.begin() + mid, v.begin() + count_);
    return v[mid];
  }

 private:
  std::array<double, kMax> values_{};
  int size_;
  int count_ = 0, next_ = 0;
};

}  // namespace slip
