// A learner iteration allocates nothing once it has run: the whole OHP-RL learner of
// pipelines/learn/ohp_learner.yaml (sampling, two critic steps, the actor's terms, both gates, the
// actor's step, the publication), 100 iterations after a warm-up, every heap allocation counted.
#include <gtest/gtest.h>

#include "components/replay.h"
#include "engine/pipeline/pipeline.h"
#include "engine/run/run_loop.h"
#include "systems/register_builtin.h"
#include "tests/support/allocation_counter.h"

namespace ohprl {
namespace {

Pipeline learner(const std::string& executor, int workers) {
  return load_pipeline(std::string(OHPRL_SOURCE_DIR) + "/pipelines/learn/ohp_learner.yaml",
                       builtin_registry(),
                       {{"run.executor", executor, ""},
                        {"run.workers", std::to_string(workers), ""},
                        {"systems.learner.params.observation_size", "12", ""},
                        {"systems.learner.params.action_size", "3", ""},
                        {"systems.learner.params.hidden", "[32, 32]", ""},
                        {"systems.buffers.params.observation_size", "12", ""},
                        {"systems.buffers.params.action_size", "3", ""},
                        {"systems.buffers.params.online_capacity", "1000", ""},
                        {"systems.buffers.params.preference_capacity", "1000", ""}});
}

void fill(World& world) {
  RandomStream rng(1);
  for (int i = 0; i < 1000; ++i) {
    double s[12], n[12], a[3], w[3];
    for (double& x : s) x = rng.uniform(-1, 1);
    for (double& x : n) x = rng.uniform(-1, 1);
    for (double& x : a) x = rng.uniform(-1, 1);
    for (double& x : w) x = rng.uniform(-1, 1);
    world.resource<OnlineBuffer>().ring.push(s, a, nullptr, rng.uniform(), i % 9 == 0, n);
    world.resource<PreferenceBuffer>().ring.push(s, a, w, rng.uniform(), false, n);
  }
}

std::int64_t allocations_in_100_iterations(const std::string& executor, int workers) {
  const Pipeline pipeline = learner(executor, workers);
  PipelineRun run(pipeline, nullptr);
  fill(run.world());
  run.run(20);  // warm-up: tapes, workspaces and batches take their sizes
  testing::CountAllocations count;
  run.run(100);
  return count.count();
}

TEST(LearnerAllocations, AnIterationAllocatesNothingAfterWarmUpOnTheSerialExecutor) {
  EXPECT_EQ(allocations_in_100_iterations("serial", 1), 0);
}

TEST(LearnerAllocations, NorOnTwoTbbWorkers) {
  EXPECT_EQ(allocations_in_100_iterations("tbb", 2), 0);
}

// the counter itself counts: a test that could not fail would prove nothing
TEST(LearnerAllocations, TheCounterSeesAnAllocation) {
  testing::CountAllocations count;
  auto* p = new std::vector<double>(1000);
  const std::int64_t seen = count.count();
  delete p;
  EXPECT_GE(seen, 2);  // the vector object and its storage
}

}  // namespace
}  // namespace ohprl
