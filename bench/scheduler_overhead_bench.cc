// Scheduler overhead per tick: 10 empty systems (they declare access and do nothing), so all the
// time measured is the executor's own. Goal: under 10 us per tick with 1 and 2 workers.
//
// Two shapes: "actor", shaped like one actor tick (fan-out and fan-in across phases), and
// "independent" (no shared data: the widest graph). Each runs with and without the profiler.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "engine/schedule/executor.h"
#include "engine/schedule/world_setup.h"
#include "engine/testing/synthetic_systems.h"

namespace ohprl {
namespace {

constexpr double kGoalMicroseconds = 10.0;

struct Shape {
  const char* name;
  std::vector<std::tuple<const char*, Phase, std::vector<std::string>, std::vector<std::string>>>
      systems;
};

const Shape& shape(int which) {
  static const Shape actor{"actor",
                           {{"camera", Phase::sense, {}, {"Synth0"}},
                            {"joints", Phase::sense, {}, {"Synth1"}},
                            {"policy", Phase::decide, {"Synth0", "Synth1"}, {"Synth2"}},
                            {"operator", Phase::decide, {"Synth0", "Synth1"}, {"Synth3"}},
                            {"arbiter", Phase::arbitrate, {"Synth2", "Synth3"}, {"Synth4"}},
                            {"controller", Phase::act, {"Synth4"}, {"Synth5"}},
                            {"success", Phase::judge, {"Synth5"}, {"Synth6"}},
                            {"safety", Phase::judge, {"Synth5"}, {"Synth7"}},
                            {"buffer", Phase::record, {"Synth6", "Synth7"}, {"SynthResource0"}},
                            {"metrics", Phase::record, {"Synth6"}, {"SynthResource1"}}}};
  static const Shape independent = [] {
    Shape s{"independent", {}};
    static const char* names[] = {"e0", "e1", "e2", "e3", "e4", "e5", "e6", "e7", "e8", "e9"};
    for (int i = 0; i < 10; ++i) {
      s.systems.push_back({names[i], Phase::decide, {}, {testing::kSynthComponentNames[i]}});
    }
    return s;
  }();
  return which == 0 ? actor : independent;
}

std::unique_ptr<Schedule> make_schedule(const Shape& s) {
  std::vector<SystemEntry> entries;
  for (const auto& [name, phase, reads, writes] : s.systems) {
    SystemEntry e;
    e.name = name;
    e.type = "empty";
    e.system = std::make_shared<testing::EmptySystem>(testing::EmptySystem::Params{reads, writes});
    e.system->declare(e.declaration);
    e.declaration.phase = phase;
    entries.push_back(std::move(e));
  }
  return std::make_unique<Schedule>(std::move(entries));
}

// args: shape, executor (0 serial, 1 tbb), workers, profiler on
void BM_Tick(benchmark::State& state) {
  const Shape& s = shape(static_cast<int>(state.range(0)));
  const auto kind = state.range(1) == 0 ? ExecutorKind::serial : ExecutorKind::tbb;
  const int workers = static_cast<int>(state.range(2));
  const bool profiled = state.range(3) != 0;
  const auto schedule = make_schedule(s);
  World world(1, 0);
  populate_world(*schedule, world);
  Profiler profiler(schedule->size(), workers);
  auto executor = make_executor(*schedule, {kind, workers, profiled ? &profiler : nullptr});
  while (state.KeepRunningBatch(1000)) executor->run(world, 1000);
  state.SetLabel(std::string(s.name) + "/" + to_string(kind) + "/" + std::to_string(workers) + "w" +
                 (profiled ? "/profiled" : ""));
}

BENCHMARK(BM_Tick)
    ->ArgNames({"shape", "tbb", "workers", "profiled"})
    ->ArgsProduct({{0, 1}, {0}, {1}, {0, 1}})
    ->ArgsProduct({{0, 1}, {1}, {1, 2}, {0, 1}})
    ->UseRealTime()
    ->MinTime(0.3);

// Parallel speedup: 4 independent systems of 100 us busy work each. Ideal on 2 workers: 0.5x.
void BM_Speedup(benchmark::State& state) {
  const auto kind = state.range(0) == 0 ? ExecutorKind::serial : ExecutorKind::tbb;
  const int workers = static_cast<int>(state.range(1));
  std::vector<SystemEntry> entries;
  for (int i = 0; i < 4; ++i) {
    SystemEntry e;
    e.name = "work" + std::to_string(i);
    e.type = "synthetic";
    e.system = std::make_shared<testing::SyntheticSystem>(
        testing::SyntheticSystem::Params{{}, {testing::kSynthComponentNames[i]}, 100000, false});
    e.system->declare(e.declaration);
    entries.push_back(std::move(e));
  }
  const Schedule schedule(std::move(entries));
  World world(1, 0);
  populate_world(schedule, world);
  auto executor = make_executor(schedule, {kind, workers, nullptr});
  while (state.KeepRunningBatch(20)) executor->run(world, 20);
  state.SetLabel(std::string("speedup/") + to_string(kind) + "/" + std::to_string(workers) + "w");
}

BENCHMARK(BM_Speedup)->Args({0, 1})->Args({1, 1})->Args({1, 2})->UseRealTime()->MinTime(0.5);

// Collects each run's time per tick and prints the summary after the usual table.
class SummaryReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.run_type == Run::RT_Iteration && !run.error_occurred) {
        results_[run.report_label] = run.GetAdjustedRealTime() / 1e3;  // ns -> us
      }
    }
    ConsoleReporter::ReportRuns(runs);
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    std::printf("\nScheduler overhead per tick, 10 empty systems (goal: < %.0f us)\n",
                kGoalMicroseconds);
    const auto speedup_serial = results_.find("speedup/serial/1w");
    std::printf("%-34s %10s %12s  %s\n", "configuration", "us/tick", "vs serial", "goal");
    bool all_met = true;
    for (const auto& [label, us] : results_) {
      if (label.rfind("speedup/", 0) == 0) continue;
      const std::string shape_name = label.substr(0, label.find('/'));
      const bool profiled = label.find("/profiled") != std::string::npos;
      const std::string serial_label = shape_name + "/serial/1w" + (profiled ? "/profiled" : "");
      const auto serial = results_.find(serial_label);
      const double ratio = serial == results_.end() ? 0.0 : us / serial->second;
      const bool met = us < kGoalMicroseconds;
      all_met = all_met && met;
      std::printf("%-34s %10.2f %11.2fx  %s\n", label.c_str(), us, ratio, met ? "met" : "MISSED");
    }
    std::printf("%s\n",
                all_met ? "all configurations meet the goal" : "some configurations miss the goal");
    std::printf(
        "\nParallel speedup, 4 independent systems of 100 us (ideal on 2 workers: 0.50x)\n");
    for (const auto& [label, us] : results_) {
      if (label.rfind("speedup/", 0) != 0 || speedup_serial == results_.end()) continue;
      std::printf("%-34s %10.1f %11.2fx\n", label.c_str(), us, us / speedup_serial->second);
    }
  }

 private:
  std::map<std::string, double> results_;
};

}  // namespace
}  // namespace ohprl

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  ohprl::SummaryReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
