#include "engine/schedule/duration_histogram.h"

#include <cmath>

namespace ohprl {

int DurationHistogram::bucket_of(std::uint64_t ns) noexcept {
  if (ns < 128) return static_cast<int>(ns);  // exact below 2^(kSubBits+1)
  const int msb = 63 - __builtin_clzll(ns);
  const int shift = msb - kSubBits;  // >= 1
  return 64 * shift + static_cast<int>(ns >> shift);
}

std::uint64_t DurationHistogram::bucket_low(int bucket) noexcept {
  if (bucket < 128) return static_cast<std::uint64_t>(bucket);
  const int shift = bucket / 64 - 1;
  const std::uint64_t mantissa = static_cast<std::uint64_t>(bucket - 64 * shift);
  return mantissa << shift;
}

std::uint64_t DurationHistogram::bucket_width(int bucket) noexcept {
  if (bucket < 128) return 1;
  return std::uint64_t{1} << (bucket / 64 - 1);
}

void DurationHistogram::record(std::uint64_t ns) noexcept {
  ++counts_[static_cast<std::size_t>(bucket_of(ns))];
  ++count_;
}

void DurationHistogram::clear() noexcept {
  counts_.fill(0);
  count_ = 0;
}

double DurationHistogram::quantile(double q) const noexcept {
  if (count_ == 0) return 0.0;
  const double clamped = q < 0 ? 0 : (q > 1 ? 1 : q);
  std::uint64_t rank = static_cast<std::uint64_t>(std::ceil(clamped * static_cast<double>(count_)));
  if (rank == 0) rank = 1;
  std::uint64_t seen = 0;
  for (int b = 0; b < kBuckets; ++b) {
    seen += counts_[static_cast<std::size_t>(b)];
    if (seen >= rank) {
      return static_cast<double>(bucket_low(b)) +
             (static_cast<double>(bucket_width(b)) - 1.0) / 2.0;
    }
  }
  return 0.0;
}

}  // namespace ohprl
