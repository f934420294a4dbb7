// The time source of the profiler. Injectable so that tests can use a fake clock.
#pragma once

#include <chrono>
#include <cstdint>

namespace ohprl {

class Clock {
 public:
  virtual ~Clock() = default;
  /// Nanoseconds from an arbitrary, fixed origin; never decreases.
  [[nodiscard]] virtual std::uint64_t now_ns() const = 0;
};

class SteadyClock final : public Clock {
 public:
  [[nodiscard]] std::uint64_t now_ns() const override {
    return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                          std::chrono::steady_clock::now().time_since_epoch())
                                          .count());
  }
  static const SteadyClock& instance() {
    static const SteadyClock clock;
    return clock;
  }
};

}  // namespace ohprl
