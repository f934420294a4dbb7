// Turning a profiler's numbers into something to read: a table sorted by total time, a CSV,
// and Chrome trace-event JSON (opens in Perfetto and chrome://tracing).
#pragma once

#include <string>

#include "engine/schedule/profiler.h"
#include "engine/schedule/schedule.h"

namespace ohprl {

/// Systems sorted by total time, with share, mean, p50, p99, max and runs per worker, then a
/// line for whole ticks.
[[nodiscard]] std::string format_profile_table(const Schedule& schedule, const Profiler& profiler);

/// One row per system, the same columns as the table, times in microseconds.
[[nodiscard]] std::string profile_csv(const Schedule& schedule, const Profiler& profiler);

/// Trace-event JSON: one complete ("X") event per system run, one track per worker.
[[nodiscard]] std::string chrome_trace_json(const Schedule& schedule, const TraceRecorder& trace,
                                            int workers, const std::string& process_name);

}  // namespace ohprl
