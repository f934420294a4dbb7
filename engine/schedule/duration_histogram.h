// A fixed-size log-linear histogram of durations: 64 linear buckets per power of two, so a
// percentile read from it is within 1.6% of the true value, with no allocation while recording.
#pragma once

#include <array>
#include <cstdint>

namespace ohprl {

class DurationHistogram {
 public:
  static constexpr int kSubBits = 6;
  static constexpr int kBuckets = 64 * 58 + 64;  // covers every uint64_t

  void record(std::uint64_t ns) noexcept;
  void clear() noexcept;
  [[nodiscard]] std::uint64_t count() const noexcept { return count_; }
  /// The value at quantile q in [0, 1]: the midpoint of the bucket holding that rank.
  [[nodiscard]] double quantile(double q) const noexcept;

  static int bucket_of(std::uint64_t ns) noexcept;
  static std::uint64_t bucket_low(int bucket) noexcept;
  static std::uint64_t bucket_width(int bucket) noexcept;

 private:
  std::array<std::uint64_t, kBuckets> counts_{};
  std::uint64_t count_ = 0;
};

}  // namespace ohprl
