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
    : clock_(clock),
      workers_(workers),
      systems_(systems),
      tick_runs_(systems),
      tick_systems_(systems),
      overlaps_(systems * systems, 0) {
  for (RunStats& stats : systems_)
    stats.runs_per_worker.assign(static_cast<std::size_t>(workers), 0);
  ticks_.runs_per_worker.assign(1, 0);
}

void Profiler::record_system(std::size_t system, int worker, std::uint64_t tick,
                             std::uint64_t start_ns, std::uint64_t end_ns) noexcept {
  systems_[system].record(end_ns - start_ns, worker);
  const std::size_t slot = tick_count_.fetch_add(1, std::memory_order_relaxed);
  if (slot < tick_runs_.size()) {
    tick_runs_[slot] = {start_ns, end_ns, worker};
    tick_systems_[slot] = static_cast<std::uint32_t>(system);
  }
  if (trace_ != nullptr) {
    trace_->record({static_cast<std::uint32_t>(system), worker, tick, start_ns, end_ns});
  }
}

void Profiler::record_tick(std::uint64_t start_ns, std::uint64_t end_ns) noexcept {
  ticks_.record(end_ns - start_ns, 0);
  const std::size_t n = std::min(tick_count_.exchange(0), tick_runs_.size());
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = a + 1; b < n; ++b) {
      const Run& x = tick_runs_[a];
      const Run& y = tick_runs_[b];
      if (x.worker == y.worker || x.end_ns <= y.start_ns || y.end_ns <= x.start_ns) continue;
      const std::size_t i = std::min(tick_systems_[a], tick_systems_[b]);
      const std::size_t j = std::max(tick_systems_[a], tick_systems_[b]);
      ++overlaps_[i * systems_.size() + j];
    }
  }
}

}  // namespace ohprl
