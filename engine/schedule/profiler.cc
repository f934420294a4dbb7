#include "engine/schedule/profiler.h"

#include <algorithm>

namespace ohprl {

void RunStats::record(std::uint64_t ns, int worker) noexcept {
  ++count;
  total_ns += ns;
  min_ns = std::min(min_ns, ns);
  max_ns = std::max(max_ns, ns);
  histogram.record(ns);
  if (worker >= 0 && static_cast<std::size_t>(worker) < runs_per_worker.size()) {
    ++runs_per_worker[static_cast<std::size_t>(worker)];
  }
}

double RunStats::quantile_ns(double q) const noexcept {
  if (count == 0) return 0.0;
  const double value = histogram.quantile(q);
  return std::min(std::max(value, static_cast<double>(min_ns)), static_cast<double>(max_ns));
}

std::vector<TraceEvent> TraceRecorder::events() const {
  const std::size_t n = std::min(next_.load(), events_.size());
  return {events_.begin(), events_.begin() + static_cast<std::ptrdiff_t>(n)};
}

Profiler::Profiler(std::size_t systems, int workers, const Clock& clock)
    : clock_(clock), workers_(workers), systems_(systems) {
  for (RunStats& stats : systems_)
    stats.runs_per_worker.assign(static_cast<std::size_t>(workers), 0);
  ticks_.runs_per_worker.assign(1, 0);
}

void Profiler::record_system(std::size_t system, int worker, std::uint64_t tick,
                             std::uint64_t start_ns, std::uint64_t end_ns) noexcept {
  systems_[system].record(end_ns - start_ns, worker);
  if (trace_ != nullptr) {
    trace_->record({static_cast<std::uint32_t>(system), worker, tick, start_ns, end_ns});
  }
}

void Profiler::record_tick(std::uint64_t start_ns, std::uint64_t end_ns) noexcept {
  ticks_.record(end_ns - start_ns, 0);
}

}  // namespace ohprl
