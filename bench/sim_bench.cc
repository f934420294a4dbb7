// Simulation speed per task on one core (the serial executor, one entity, the scripted expert):
// control steps per second of the whole pipeline, and the ratio of a pipeline tick to the bare
// mj_step substeps it contains, from the same states. Goal: all of ohprl's overhead (sensors,
// policy, arbiter, controller, the impedance law in every substep, judge, reset, log) under 15%
// of the physics time on press_bell.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "components/sim.h"
#include "engine/pipeline/pipeline.h"
#include "engine/run/run_loop.h"
#include "systems/register_builtin.h"

namespace ohprl {
namespace {

constexpr double kGoalOverhead = 0.15;
const char* const kTasks[] = {"press_bell", "push_ball", "move_sandbag"};

// The safety systems (depth scans, map, unsafe check) are real work beside the simulation, not
// the pipeline's overhead: they are off here and timed by safety_bench.
Pipeline task_pipeline(const std::string& task) {
  std::vector<ConfigOverride> overrides = {{"run.executor", "serial", ""},
                                           {"run.workers", "1", ""},
                                           {"run.entities", "1", ""},
                                           {"run.policy", "expert", ""}};
  for (const char* system : {"ray_scene", "depth_camera", "workspace_map", "unsafe_check"}) {
    overrides.push_back({std::string("systems.") + system + ".enabled", "false", ""});
  }
  return load_pipeline(std::string(OHPRL_SOURCE_DIR) + "/pipelines/tasks/" + task + ".yaml",
                       builtin_registry(), overrides);
}

// Each iteration: from the live state, time the bare mj_step substeps on a copy (with that
// state's controls held), then time the pipeline's tick on the real one. Both totals start from
// the same sequence of states.
void BM_TickVsBare(benchmark::State& state) {
  const std::string task = kTasks[state.range(0)];
  const Pipeline pipeline = task_pipeline(task);
  PipelineRun run(pipeline, nullptr);
  const MujocoScene& scene = run.world().resource<MujocoScene>();
  const mjModel* m = scene.model.get();
  MjDataPtr scratch(mj_makeData(m));
  double bare_s = 0, tick_s = 0;
  for (auto _ : state) {
    mj_copyData(scratch.get(), m, run.world().components<SimState>()[0].data.get());
    const auto t0 = std::chrono::steady_clock::now();
    for (int s = 0; s < scene.substeps; ++s) mj_step(m, scratch.get());
    const auto t1 = std::chrono::steady_clock::now();
    run.run(1);
    const auto t2 = std::chrono::steady_clock::now();
    bare_s += std::chrono::duration<double>(t1 - t0).count();
    tick_s += std::chrono::duration<double>(t2 - t1).count();
    state.SetIterationTime(std::chrono::duration<double>(t2 - t1).count());
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["tick_us"] = 1e6 * tick_s / n;
  state.counters["bare_us"] = 1e6 * bare_s / n;
  state.counters["steps_per_s"] = n / tick_s;
  state.SetLabel(task);
}

BENCHMARK(BM_TickVsBare)
    ->DenseRange(0, 2)
    ->Unit(benchmark::kMicrosecond)
    ->UseManualTime()
    ->MinTime(2.0);

class SummaryReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.run_type == Run::RT_Iteration && !run.error_occurred) {
        results_[run.report_label] = {run.counters.at("tick_us"), run.counters.at("bare_us")};
      }
    }
    ConsoleReporter::ReportRuns(runs);
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    std::printf("\nSimulation speed, one core, one entity, scripted expert\n");
    std::printf("%-14s %14s %14s %14s %10s  %s\n", "task", "tick us", "bare mj_step us", "steps/s",
                "overhead", "goal (press_bell < 15%)");
    for (const char* task : kTasks) {
      if (results_.count(task) == 0) continue;
      const auto [tick, bare] = results_[task];
      const double overhead = tick / bare - 1.0;
      const bool goal = std::string(task) == "press_bell";
      std::printf("%-14s %14.1f %14.1f %14.0f %9.1f%%  %s\n", task, tick, bare, 1e6 / tick,
                  100.0 * overhead, goal ? (overhead < kGoalOverhead ? "met" : "MISSED") : "-");
    }
  }

 private:
  std::map<std::string, std::pair<double, double>> results_;  // tick us, bare us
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
