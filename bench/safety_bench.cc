// Workspace safety on press_bell, in the task's own pipeline with its scripted expert (short
// episodes: a map rebuilt at every reset, the worst case for the amortised cost): per entity
// and tick, the time of the unsafe check, of the map (OctoMap updates and the unsafe-region
// rebuild, amortised over all ticks), of the depth scans and of posing the Embree scene, next
// to the physics step for scale. Medians over rounds, all measured in this one run.
// Goals (issue 5): unsafe check under 50 us per entity per tick; map update under 1 ms per tick.
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "engine/pipeline/pipeline.h"
#include "engine/run/run_loop.h"
#include "engine/schedule/profiler.h"
#include "systems/register_builtin.h"

namespace ohprl {
namespace {

constexpr int kRounds = 7;
constexpr int kTicksPerRound = 300;
const char* const kSystems[] = {"unsafe_check", "workspace_map", "depth_camera", "ray_scene",
                                "physics"};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

const char* verdict(bool met) {
  return met ? "goal met" : "goal MISSED";
}

}  // namespace
}  // namespace ohprl

int main() {
  using namespace ohprl;
  const Pipeline pipeline = load_pipeline(
      std::string(OHPRL_SOURCE_DIR) + "/pipelines/tasks/press_bell.yaml", builtin_registry(),
      {{"run.executor", "serial", ""}, {"run.entities", "1", ""}, {"run.policy", "expert", ""}});
  std::vector<std::vector<double>> per_tick_us(std::size(kSystems));
  std::vector<double> map_p99_ms;
  for (int round = 0; round < kRounds; ++round) {
    Profiler profiler(pipeline.schedule->size(), 1);
    PipelineRun run(pipeline, &profiler);
    run.run(kTicksPerRound);
    for (std::size_t s = 0; s < std::size(kSystems); ++s) {
      for (std::size_t i = 0; i < pipeline.schedule->size(); ++i) {
        if (pipeline.schedule->entry(i).name != kSystems[s]) continue;
        // every system runs every tick (the map decides itself when to update): mean = per tick
        per_tick_us[s].push_back(profiler.system(i).mean_ns() / 1e3);
        if (s == 1) map_p99_ms.push_back(profiler.system(i).quantile_ns(0.99) / 1e6);
      }
    }
  }
  std::printf(
      "Workspace safety on press_bell (scripted expert, 1 entity, serial), medians of %d "
      "rounds of %d ticks\n\n%-16s %14s\n",
      kRounds, kTicksPerRound, "system", "us per tick");
  for (std::size_t s = 0; s < std::size(kSystems); ++s) {
    std::printf("%-16s %14.1f\n", kSystems[s], median(per_tick_us[s]));
  }
  const double check = median(per_tick_us[0]), map = median(per_tick_us[1]);
  std::printf("\nunsafe check per entity per tick: %.1f us (goal under 50 us)  %s\n", check,
              verdict(check < 50.0));
  std::printf("map update amortised per tick:    %.3f ms (goal under 1 ms)  %s\n", map / 1e3,
              verdict(map < 1000.0));
  std::printf("one map update (p99 of the map system's runs): %.1f ms\n", median(map_p99_ms));
  return 0;
}
