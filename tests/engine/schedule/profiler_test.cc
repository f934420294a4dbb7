#include "engine/schedule/profiler.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>

#include "engine/schedule/executor.h"
#include "engine/schedule/profile_report.h"
#include "engine/schedule/world_setup.h"
#include "tests/engine/schedule/schedule_helpers.h"

namespace ohprl::testing {
namespace {

// Every reading advances by `step` ns: a system run spans exactly one step.
class FakeClock final : public Clock {
 public:
  explicit FakeClock(std::uint64_t step) : step_(step) {}
  std::uint64_t now_ns() const override { return now_ += step_; }

 private:
  std::uint64_t step_;
  mutable std::uint64_t now_ = 0;
};

TEST(DurationHistogram, IsExactBelow128AndWithinOnePointSixPercentAbove) {
  for (std::uint64_t v = 0; v < 128; ++v) {
    EXPECT_EQ(DurationHistogram::bucket_low(DurationHistogram::bucket_of(v)), v);
  }
  for (std::uint64_t v : {128ull, 1000ull, 12345ull, 999999ull, 1ull << 40, ~0ull}) {
    const int b = DurationHistogram::bucket_of(v);
    ASSERT_LT(b, DurationHistogram::kBuckets);
    const std::uint64_t lo = DurationHistogram::bucket_low(b);
    const std::uint64_t width = DurationHistogram::bucket_width(b);
    EXPECT_LE(lo, v);
    EXPECT_LT(v - lo, width);
    EXPECT_LE(static_cast<double>(width) / static_cast<double>(lo), 1.0 / 64 + 1e-12);
  }
  // consecutive buckets tile the line
  for (int b = 0; b + 1 < DurationHistogram::kBuckets; ++b) {
    ASSERT_EQ(DurationHistogram::bucket_low(b) + DurationHistogram::bucket_width(b),
              DurationHistogram::bucket_low(b + 1))
        << b;
  }
}

TEST(DurationHistogram, QuantilesOfAKnownSample) {
  DurationHistogram h;
  for (std::uint64_t v = 1; v <= 10000; ++v) h.record(v * 100);  // 100 ns .. 1 ms
  EXPECT_NEAR(h.quantile(0.5), 500000, 500000 * 0.016);
  EXPECT_NEAR(h.quantile(0.99), 990000, 990000 * 0.016);
  EXPECT_EQ(h.count(), 10000u);
}

TEST(Profiler, RecordsEverySystemRunWithAnInjectedClock) {
  const Schedule schedule = make_schedule(
      {sys("a", Phase::sense, {}, {"Synth0"}), sys("b", Phase::decide, {"Synth0"}, {"Synth1"})});
  FakeClock clock(250);
  Profiler profiler(schedule.size(), 1, clock);
  World world(1, 0);
  populate_world(schedule, world);
  auto executor = make_executor(schedule, {ExecutorKind::serial, 1, &profiler});
  for (int t = 0; t < 40; ++t) executor->run_tick(world);
  for (std::size_t i = 0; i < 2; ++i) {
    const RunStats& s = profiler.system(i);
    EXPECT_EQ(s.count, 40u);
    EXPECT_EQ(s.total_ns, 40u * 250u);
    EXPECT_EQ(s.min_ns, 250u);
    EXPECT_EQ(s.max_ns, 250u);
    EXPECT_DOUBLE_EQ(s.mean_ns(), 250.0);
    EXPECT_NEAR(s.histogram.quantile(0.99), 250.0, 250 * 0.016);
    EXPECT_EQ(s.runs_per_worker[0], 40u);
  }
  // a tick reads the clock before and after, and each system reads it twice in between
  EXPECT_EQ(profiler.ticks().count, 40u);
  EXPECT_EQ(profiler.ticks().min_ns, 5u * 250u);
}

TEST(ProfileReport, TableIsSortedByTotalTimeWithShares) {
  const Schedule schedule = make_schedule(
      {sys("fast", Phase::sense, {}, {"Synth0"}), sys("slow", Phase::decide, {}, {"Synth1"})});
  Profiler profiler(2, 1);
  profiler.record_system(0, 0, 0, 0, 1000);
  profiler.record_system(1, 0, 0, 0, 3000);
  profiler.record_tick(0, 4000);
  const std::string table = format_profile_table(schedule, profiler);
  const auto slow = table.find("slow"), fast = table.find("fast");
  ASSERT_NE(slow, std::string::npos);
  ASSERT_NE(fast, std::string::npos);
  EXPECT_LT(slow, fast) << table;
  EXPECT_NE(table.find("75.0%"), std::string::npos) << table;
  EXPECT_NE(table.find("25.0%"), std::string::npos) << table;
  const std::string csv = profile_csv(schedule, profiler);
  EXPECT_EQ(csv.rfind("system,type,phase,runs,total_us", 0), 0u) << csv;
  EXPECT_NE(csv.find("slow,synthetic,decide,1,3.00,3.00"), std::string::npos) << csv;
}

TEST(ProfileReport, ChromeTraceHasOneCompleteEventPerRunOnWorkerTracks) {
  const Schedule schedule = make_schedule({sys("a", Phase::sense, {}, {"Synth0"}),
                                           sys("b", Phase::decide, {"Synth0"}, {"Synth1"}),
                                           sys("c", Phase::decide, {"Synth0"}, {"Synth2"})});
  Profiler profiler(schedule.size(), 2);
  TraceRecorder trace(100);
  profiler.attach_trace(&trace);
  World world(1, 0);
  populate_world(schedule, world);
  auto executor = make_executor(schedule, {ExecutorKind::tbb, 2, &profiler});
  for (int t = 0; t < 5; ++t) executor->run_tick(world);

  // trace-event JSON is YAML too: parse it back
  const YAML::Node root = YAML::Load(chrome_trace_json(schedule, trace, 2, "test"));
  const YAML::Node events = root["traceEvents"];
  ASSERT_TRUE(events.IsSequence());
  int complete = 0, thread_names = 0;
  for (const YAML::Node& e : events) {
    const std::string ph = e["ph"].as<std::string>();
    if (ph == "M" && e["name"].as<std::string>() == "thread_name") ++thread_names;
    if (ph != "X") continue;
    ++complete;
    EXPECT_GE(e["dur"].as<double>(), 0.0);
    EXPECT_GE(e["ts"].as<double>(), 0.0);
    const int tid = e["tid"].as<int>();
    EXPECT_TRUE(tid == 0 || tid == 1);
    EXPECT_LT(e["args"]["tick"].as<int>(), 5);
  }
  EXPECT_EQ(complete, 15);
  EXPECT_EQ(thread_names, 2);
}

TEST(TraceRecorder, CountsWhatDoesNotFit) {
  TraceRecorder trace(2);
  for (int i = 0; i < 5; ++i) trace.record({0, 0, 0, 0, 1});
  EXPECT_EQ(trace.events().size(), 2u);
  EXPECT_EQ(trace.dropped(), 3u);
}

}  // namespace
}  // namespace ohprl::testing
