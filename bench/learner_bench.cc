// Learner speed: full OHP-RL iterations per second (2 critic updates, actor, both gates, the
// gate-guided step) on one core, with HIL-SERL's sizes: hidden 256x256 with LayerNorm, batch
// 256 = 128 + 128, an ensemble of 2, a 27-value observation (press_bell's) and 7-value actions.
#include <benchmark/benchmark.h>

#include <string>

#include "components/learner.h"
#include "components/replay.h"
#include "engine/pipeline/pipeline.h"
#include "engine/run/run_loop.h"
#include "systems/register_builtin.h"

namespace ohprl {
namespace {

Pipeline learner(int hidden, int batch) {
  const std::string h = std::to_string(hidden);
  return load_pipeline_text(
      "run: {entities: 0, ticks: 1}\n"
      "systems:\n"
      "  - {name: setup, type: learner_setup, params: {observation_size: 27, action_size: 7,\n"
      "     hidden: [" + h + ", " + h + "]}}\n"
      "  - {name: buffers, type: replay_buffers, params: {observation_size: 27, action_size: 7,\n"
      "     online_capacity: 5000, preference_capacity: 5000}}\n"
      "  - {name: sample, type: replay_sample, params: {batch_size: " + std::to_string(batch) +
          ", batches: 2}}\n"
      "  - {name: base, type: base_rl_update, params: {step_actor: false}}\n"
      "  - {name: online_gate, type: online_gate_update}\n"
      "  - {name: preference_gate, type: preference_gate_update}\n"
      "  - {name: guided, type: gate_guided_actor_update}\n",
      "learner-bench.yaml", builtin_registry());
}

void BM_OhpIteration(benchmark::State& state) {
  const Pipeline p = learner(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  PipelineRun run(p, nullptr);
  RandomStream rng(1);
  for (int i = 0; i < 2000; ++i) {
    double s[27], n[27], a[7], w[7];
    for (double& x : s) x = rng.uniform(-1, 1);
    for (double& x : n) x = rng.uniform(-1, 1);
    for (double& x : a) x = rng.uniform(-1, 1);
    for (double& x : w) x = rng.uniform(-1, 1);
    run.world().resource<OnlineBuffer>().ring.push(s, a, nullptr, rng.uniform(), false, n);
    run.world().resource<PreferenceBuffer>().ring.push(s, a, w, rng.uniform(), false, n);
  }
  for (auto _ : state) run.run(1);
  state.counters["iterations_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

BENCHMARK(BM_OhpIteration)->Args({256, 256})->Args({64, 256})->Unit(benchmark::kMillisecond)
    ->UseRealTime()->MinTime(2.0);

}  // namespace
}  // namespace ohprl

BENCHMARK_MAIN();
