// Per-system timing, recorded by the executors around every system run: count, total, min, max,
// a histogram for percentiles, and how many runs each worker did. Recording allocates nothing.
// Optionally every run also goes to a TraceRecorder for a Chrome/Perfetto timeline.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "engine/schedule/clock.h"
#include "engine/schedule/duration_histogram.h"

namespace ohprl {

struct RunStats {
  std::uint64_t count = 0;
  std::uint64_t total_ns = 0;
  std::uint64_t min_ns = std::numeric_limits<std::uint64_t>::max();
  std::uint64_t max_ns = 0;
  DurationHistogram histogram;
  std::vector<std::uint64_t> runs_per_worker;

  void record(std::uint64_t ns, int worker) noexcept;
  [[nodiscard]] double mean_ns() const noexcept {
    return count == 0 ? 0.0 : static_cast<double>(total_ns) / static_cast<double>(count);
  }
  /// The histogram's quantile, kept within the exact [min, max] seen.
  [[nodiscard]] double quantile_ns(double q) const noexcept;
};

/// One system run on the timeline.
struct TraceEvent {
  std::uint32_t system = 0;
  std::int32_t worker = 0;
  std::uint64_t tick = 0;
  std::uint64_t start_ns = 0;
  std::uint64_t end_ns = 0;
};

/// A preallocated buffer of trace events that several workers append to.
class TraceRecorder {
 public:
  explicit TraceRecorder(std::size_t capacity) : events_(capacity) {}

  void record(const TraceEvent& event) noexcept {
    const std::size_t slot = next_.fetch_add(1, std::memory_order_relaxed);
    if (slot < events_.size()) {
      events_[slot] = event;
    } else {
      dropped_.fetch_add(1, std::memory_order_relaxed);
    }
  }
  /// The recorded events (call when no tick is running).
  [[nodiscard]] std::vector<TraceEvent> events() const;
  [[nodiscard]] std::size_t dropped() const noexcept { return dropped_.load(); }

 private:
  std::vector<TraceEvent> events_;
  std::atomic<std::size_t> next_{0};
  std::atomic<std::size_t> dropped_{0};
};

class Profiler {
 public:
  Profiler(std::size_t systems, int workers, const Clock& clock = SteadyClock::instance());

  [[nodiscard]] const Clock& clock() const noexcept { return clock_; }
  [[nodiscard]] int workers() const noexcept { return workers_; }
  void attach_trace(TraceRecorder* trace) noexcept { trace_ = trace; }

  /// Called by the executor after system `system` ran; one call per system at a time.
  void record_system(std::size_t system, int worker, std::uint64_t tick, std::uint64_t start_ns,
                     std::uint64_t end_ns) noexcept;
  /// Called once per tick with the wall time of the whole tick.
  void record_tick(std::uint64_t start_ns, std::uint64_t end_ns) noexcept;

  [[nodiscard]] const RunStats& system(std::size_t i) const { return systems_[i]; }
  [[nodiscard]] std::size_t systems() const noexcept { return systems_.size(); }
  [[nodiscard]] const RunStats& ticks() const noexcept { return ticks_; }
  /// Ticks in which systems i and j ran at overlapping times on different workers: the pairs
  /// the schedule let run side by side, as they did.
  [[nodiscard]] std::uint64_t side_by_side(std::size_t i, std::size_t j) const noexcept {
    return i < j ? overlaps_[i * systems_.size() + j] : overlaps_[j * systems_.size() + i];
  }

 private:
  struct Run {
    std::uint64_t start_ns = 0, end_ns = 0;
    int worker = 0;
  };
  const Clock& clock_;
  int workers_;
  std::vector<RunStats> systems_;
  RunStats ticks_;
  TraceRecorder* trace_ = nullptr;
  // this tick's runs (slots taken atomically: several workers record at once), and the counts
  std::vector<Run> tick_runs_;
  std::vector<std::uint32_t> tick_systems_;
  std::atomic<std::size_t> tick_count_{0};
  std::vector<std::uint64_t> overlaps_;  // systems x systems, upper triangle used
};

}  // namespace ohprl
