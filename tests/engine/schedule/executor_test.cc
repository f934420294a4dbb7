#include "engine/schedule/executor.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <set>

#include <oneapi/tbb/info.h>

#include "engine/core/errors.h"
#include "engine/schedule/world_setup.h"
#include "tests/engine/schedule/schedule_helpers.h"

namespace ohprl::testing {
namespace {

Schedule schedule_of(const std::vector<SystemSpec>& specs, std::int64_t spin_ns = 0) {
  std::vector<SystemEntry> entries;
  for (const SystemSpec& s : specs) entries.push_back(synthetic_entry(s, spin_ns));
  return Schedule(std::move(entries));
}

std::vector<std::uint64_t> run_and_fingerprint(const Schedule& schedule, ExecutorKind kind,
                                               int workers, int ticks, std::size_t entities) {
  World world(entities, 7);
  populate_world(schedule, world);
  auto executor = make_executor(schedule, {kind, workers, nullptr});
  // half tick by tick, half in one call: both paths must agree
  for (int t = 0; t < ticks / 2; ++t) executor->run_tick(world);
  EXPECT_EQ(executor->run(world, static_cast<std::uint64_t>(ticks - ticks / 2)),
            static_cast<std::uint64_t>(ticks - ticks / 2));
  return synthetic_state(world);
}

TEST(Executors, RandomPipelinesGiveBitIdenticalStateUnderSerialAndTbb) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const Schedule schedule = schedule_of(random_pipeline(seed, 12));
    const auto serial = run_and_fingerprint(schedule, ExecutorKind::serial, 1, 1000, 3);
    const auto tbb1 = run_and_fingerprint(schedule, ExecutorKind::tbb, 1, 1000, 3);
    const auto tbb2 = run_and_fingerprint(schedule, ExecutorKind::tbb, 2, 1000, 3);
    ASSERT_FALSE(serial.empty());
    EXPECT_EQ(serial, tbb1) << "pattern seed " << seed;
    EXPECT_EQ(serial, tbb2) << "pattern seed " << seed;
    // the state is not trivially the initial one
    EXPECT_LT(std::count(serial.begin(), serial.end(), 0u), static_cast<long>(serial.size()));
  }
}

TEST(Executors, TheFingerprintSeesTheOrderOfConflictingSystems) {
  // the determinism test is only meaningful if a reordering would show
  const SystemSpec a = sys("a", Phase::decide, {"Synth1"}, {"Synth0"});
  const SystemSpec b = sys("b", Phase::decide, {"Synth2"}, {"Synth0"});
  const auto ab = run_and_fingerprint(schedule_of({a, b}), ExecutorKind::serial, 1, 10, 2);
  const auto ba = run_and_fingerprint(schedule_of({b, a}), ExecutorKind::serial, 1, 10, 2);
  EXPECT_NE(ab, ba);
}

struct Interval {
  std::size_t system;
  std::uint64_t tick;
  std::uint64_t start;
  std::uint64_t end;
  int worker;
};

std::vector<Interval> traced_run(const Schedule& schedule, int workers, int ticks,
                                 AccessMonitor* monitor) {
  Profiler profiler(schedule.size(), workers);
  TraceRecorder trace(schedule.size() * static_cast<std::size_t>(ticks));
  profiler.attach_trace(&trace);
  World world(2, 1);
  populate_world(schedule, world);
  set_access_monitor(monitor);
  auto executor = make_executor(schedule, {ExecutorKind::tbb, workers, &profiler});
  executor->run(world, static_cast<std::uint64_t>(ticks));
  set_access_monitor(nullptr);
  std::vector<Interval> out;
  for (const TraceEvent& e : trace.events()) {
    out.push_back({e.system, e.tick, e.start_ns, e.end_ns, e.worker});
  }
  return out;
}

bool intersect(const Interval& a, const Interval& b) {
  return a.tick == b.tick && a.start < b.end && b.start < a.end;
}

TEST(Executors, TwoReadersOfTheSameDataRunAtTheSameTimeWithTwoWorkers) {
  if (oneapi::tbb::info::default_concurrency() < 2) {
    GTEST_SKIP() << "this process may use only one CPU: nothing can run at the same time";
  }
  SyntheticSystem::Params writer{{}, {"Synth0"}};
  SyntheticSystem::Params reader_a{{"Synth0"}, {"Synth1"}, 0, true};
  SyntheticSystem::Params reader_b{{"Synth0"}, {"Synth2"}, 0, true};
  std::vector<SystemEntry> entries(3);
  const std::pair<const char*, SyntheticSystem::Params*> made[] = {
      {"writer", &writer}, {"reader_a", &reader_a}, {"reader_b", &reader_b}};
  for (int i = 0; i < 3; ++i) {
    entries[i].name = made[i].first;
    entries[i].type = "synthetic";
    entries[i].system = std::make_shared<SyntheticSystem>(*made[i].second);
    entries[i].system->declare(entries[i].declaration);
  }
  entries[0].declaration.phase = Phase::sense;
  const Schedule schedule(std::move(entries));
  ASSERT_TRUE(schedule.may_overlap(1, 2));

  AccessMonitor monitor;
  const auto intervals = traced_run(schedule, 2, 30, &monitor);
  EXPECT_GT(monitor.reader_overlaps.load(), 0);
  EXPECT_EQ(monitor.violations.load(), 0);
  int overlapping_ticks = 0;
  for (const Interval& a : intervals) {
    for (const Interval& b : intervals) {
      if (a.system == 1 && b.system == 2 && intersect(a, b)) {
        ++overlapping_ticks;
        EXPECT_NE(a.worker, b.worker);
      }
    }
  }
  EXPECT_GT(overlapping_ticks, 0);
}

TEST(Executors, NoWriterEverOverlapsAReaderOrWriterOfTheSameData) {
  int concurrent_pairs = 0;
  // more patterns while nothing has run concurrently yet, with ten times the work each (a
  // loaded machine may serialise short systems: both cores busy with other processes)
  for (std::uint64_t seed = 11; seed <= 14 || (concurrent_pairs == 0 && seed <= 40); ++seed) {
    const Schedule schedule = schedule_of(random_pipeline(seed, 10), seed <= 14 ? 20000 : 200000);
    AccessMonitor monitor;
    const auto intervals = traced_run(schedule, 2, 150, &monitor);
    EXPECT_EQ(monitor.violations.load(), 0) << "pattern seed " << seed;
    // the same from the timeline: only pairs the graph leaves unordered ever intersect
    for (std::size_t i = 0; i < intervals.size(); ++i) {
      for (std::size_t j = i + 1; j < intervals.size(); ++j) {
        if (!intersect(intervals[i], intervals[j])) continue;
        ++concurrent_pairs;
        EXPECT_TRUE(schedule.may_overlap(intervals[i].system, intervals[j].system))
            << schedule.entry(intervals[i].system).name << " and "
            << schedule.entry(intervals[j].system).name << " overlapped";
      }
    }
  }
  EXPECT_GT(concurrent_pairs, 0) << "nothing ran concurrently: the check proved nothing";
}

TEST(AccessMonitor, DetectsAWriterOverlappingAReader) {
  AccessMonitor monitor;
  Declaration writer, reader;
  writer.write(synthetic_data_id("Synth0"));
  reader.read(synthetic_data_id("Synth0"));
  monitor.enter(reader);
  monitor.enter(writer);
  EXPECT_EQ(monitor.violations.load(), 1);
  monitor.exit(writer);
  monitor.exit(reader);
  monitor.enter(reader);
  monitor.enter(reader);
  EXPECT_EQ(monitor.reader_overlaps.load(), 1);
  EXPECT_EQ(monitor.violations.load(), 1);
}

TEST(Executors, PeriodSelectsTheTicksASystemRunsOn) {
  for (ExecutorKind kind : {ExecutorKind::serial, ExecutorKind::tbb}) {
    SystemSpec every3 = sys("every3", Phase::decide, {}, {"Synth0"});
    every3.period = 3;
    const Schedule schedule = schedule_of({every3, sys("always", Phase::decide, {}, {"Synth1"})});
    Profiler profiler(2, 2);
    World world(1, 0);
    populate_world(schedule, world);
    auto executor = make_executor(schedule, {kind, 2, &profiler});
    for (int t = 0; t < 10; ++t) executor->run_tick(world);
    EXPECT_EQ(profiler.system(schedule.find("every3")).count, 4u);  // ticks 0, 3, 6, 9
    EXPECT_EQ(profiler.system(schedule.find("always")).count, 10u);
  }
}

// A schedule of hand-written systems, in the given order.
Schedule schedule_with(std::vector<std::pair<std::string, std::shared_ptr<const System>>> systems) {
  std::vector<SystemEntry> entries;
  for (auto& [name, system] : systems) {
    SystemEntry e;
    e.name = name;
    e.type = name;
    e.system = std::move(system);
    e.system->declare(e.declaration);
    entries.push_back(std::move(e));
  }
  return Schedule(std::move(entries));
}

struct Flag {
  OHPRL_COMPONENT(Flag);
  int value = 0;
};

class Thrower final : public System {
 public:
  void declare(Declaration& d) const override { d.write<Flag>(); }
  void run(SystemContext& c) const override {
    if (c.tick() == 2) throw std::runtime_error("boom");
  }
};

class Trespasser final : public System {
 public:
  void declare(Declaration& d) const override { d.read<Flag>(); }
  void run(SystemContext& c) const override { (void)c.write<Flag>(); }
};

TEST(Executors, ASystemFailureNamesTheSystemAndTickAndDoesNotAdvanceTheTick) {
  for (ExecutorKind kind : {ExecutorKind::serial, ExecutorKind::tbb}) {
    const Schedule schedule = schedule_with({{"fragile", std::make_shared<Thrower>()}});
    World world(1, 0);
    populate_world(schedule, world);
    auto executor = make_executor(schedule, {kind, 2, nullptr});
    executor->run_tick(world);
    executor->run_tick(world);
    try {
      executor->run_tick(world);
      FAIL() << "expected a failure";
    } catch (const RuntimeError& e) {
      EXPECT_NE(std::string(e.what()).find("system 'fragile'"), std::string::npos);
      EXPECT_NE(std::string(e.what()).find("at tick 2: boom"), std::string::npos) << e.what();
    }
    EXPECT_EQ(world.tick(), 2u);
  }
}

TEST(Executors, AccessErrorsKeepTheirTypeUnderTbb) {
  const Schedule schedule = schedule_with(
      {{"owner", std::make_shared<Thrower>()}, {"trespasser", std::make_shared<Trespasser>()}});
  World world(1, 0);
  populate_world(schedule, world);
  auto executor = make_executor(schedule, {ExecutorKind::tbb, 2, nullptr});
  EXPECT_THROW(executor->run_tick(world), AccessError);
}

struct Slot {
  OHPRL_COMPONENT(Slot);
  std::int64_t value = 0;
};

class Filler final : public System {
 public:
  void declare(Declaration& d) const override { d.write<Slot>(); }
  void run(SystemContext& c) const override {
    const auto slots = c.write<Slot>();
    c.for_each_entity([&](Entity e) { slots[e].value += static_cast<std::int64_t>(e) + 1; }, 16);
  }
};

TEST(Executors, ForEachEntityVisitsEveryEntityOnceUnderEachExecutor) {
  for (int workers : {1, 2}) {
    const Schedule schedule = schedule_with({{"filler", std::make_shared<Filler>()}});
    World world(1000, 0);
    populate_world(schedule, world);
    auto executor = make_executor(schedule, {ExecutorKind::tbb, workers, nullptr});
    executor->run_tick(world);
    executor->run_tick(world);
    const auto slots = world.components<Slot>();
    for (std::size_t e = 0; e < slots.size(); ++e) {
      ASSERT_EQ(slots[e].value, 2 * (static_cast<std::int64_t>(e) + 1)) << "entity " << e;
    }
  }
}

}  // namespace
}  // namespace ohprl::testing
