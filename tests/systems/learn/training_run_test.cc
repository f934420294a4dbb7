// TrainingRun on the Press Bell training pipeline (small networks): sync mode against the plain
// single-schedule run, which is the reference; more updates per step; async mode on two threads.
#include "engine/run/training_run.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>

#include "components/learner.h"
#include "components/replay.h"
#include "engine/run/run_loop.h"
#include "systems/register_builtin.h"

namespace ohprl::testing {
namespace {

Pipeline training_pipeline(std::vector<ConfigOverride> extra = {}) {
  std::vector<ConfigOverride> o = {{"systems.learner.params.hidden", "[32, 32]", "test"},
                                   {"systems.sample.params.start_after", "16", "test"},
                                   {"systems.sample.params.batch_size", "32", "test"},
                                   {"systems.publish.period", "5", "test"},
                                   {"run.updates_per_step", "1", "test"},
                                   {"run.executor", "tbb", "test"},
                                   {"run.workers", "2", "test"}};
  o.insert(o.end(), extra.begin(), extra.end());
  return load_pipeline(std::string(OHPRL_SOURCE_DIR) + "/pipelines/press_bell.yaml",
                       builtin_registry(), o);
}

constexpr std::uint64_t kSteps = 60;

TEST(TrainingRun, SyncWithOneUpdatePerStepIsThePlainRunToTheBit) {
  const Pipeline pipeline = training_pipeline();
  PipelineRun plain(pipeline, nullptr);
  plain.run(kSteps);
  TrainingRun split(pipeline, nullptr, nullptr);
  EXPECT_FALSE(split.async());
  EXPECT_EQ(split.run(kSteps, {}, {}), kSteps);

  const World& a = plain.world();
  const World& b = split.world();
  EXPECT_EQ(b.tick(), kSteps);
  EXPECT_EQ(b.tick(Timeline::learner), kSteps);
  const ActorNetwork& na = a.resource<ActorNetwork>();
  const ActorNetwork& nb = b.resource<ActorNetwork>();
  ASSERT_GT(na.iterations, 0);
  EXPECT_EQ(na.iterations, nb.iterations);
  EXPECT_TRUE(na.params.values() == nb.params.values());
  EXPECT_TRUE(a.resource<CriticNetworks>().params.values() ==
              b.resource<CriticNetworks>().params.values());
  EXPECT_TRUE(a.resource<OnlineBuffer>().ring.obs == b.resource<OnlineBuffer>().ring.obs);
  EXPECT_EQ(a.resource<PolicySnapshot>().version, b.resource<PolicySnapshot>().version);
}

TEST(TrainingRun, SyncRunsTheGivenUpdatesAfterEveryStep) {
  TrainingRun one(training_pipeline(), nullptr, nullptr);
  TrainingRun three(training_pipeline({{"run.updates_per_step", "3", "test"}}), nullptr, nullptr);
  std::uint64_t updates = 0;
  one.run(kSteps, {}, {});
  three.run(kSteps, {}, [&] { ++updates; });
  EXPECT_EQ(updates, 3 * kSteps);
  EXPECT_EQ(three.world().tick(), kSteps);
  EXPECT_EQ(three.world().tick(Timeline::learner), 3 * kSteps);
  // the same experience (the acting side saw the same policy until the first publication)...
  EXPECT_GT(three.world().resource<ActorNetwork>().iterations,
            2 * one.world().resource<ActorNetwork>().iterations);
  // ...learned from three times as often
  EXPECT_FALSE(one.world().resource<ActorNetwork>().params.values() ==
               three.world().resource<ActorNetwork>().params.values());
}

TEST(TrainingRun, AsyncLearnsOnItsOwnThreadWhileTheArmSteps) {
  TrainingRun run(training_pipeline(
                      {{"run.training", "async", "test"}, {"run.steps_per_second", "150", "test"}}),
                  nullptr, nullptr);
  ASSERT_TRUE(run.async());
  std::vector<std::string> guarded = run.guarded_systems();
  std::sort(guarded.begin(), guarded.end());
  // the systems on the replay buffers and the published snapshot (with their creators, which
  // declare a read of what they create)
  EXPECT_EQ(guarded, (std::vector<std::string>{"buffers", "learner", "policy", "publish",
                                               "recorder", "sample"}));
  // steps until the acting side acts with a published snapshot (read on its own thread, between
  // steps), at most 30 s of them however slow the machine
  const auto start = std::chrono::steady_clock::now();
  const World& w = run.world();
  const std::uint64_t steps = run.run(
      100000,
      [&] {
        return w.resource<ActingPolicy>().version == 0 &&
               std::chrono::steady_clock::now() - start < std::chrono::seconds(30);
      },
      {},
      [](const World& world) {
        const LearnerBatch& b = world.resource<LearnerBatch>();
        return b.online + b.preference == 0;
      });
  EXPECT_EQ(w.tick(), steps);
  const std::size_t recorded =
      w.resource<OnlineBuffer>().ring.size() + w.resource<PreferenceBuffer>().ring.size();
  EXPECT_GE(recorded + 1, steps);  // each step's transition, the last one's once s' is known
  EXPECT_GT(w.tick(Timeline::learner), 0u);
  EXPECT_GT(w.resource<ActorNetwork>().iterations, 0);
  EXPECT_GT(w.resource<PolicySnapshot>().version, 0);  // published while the arm moved
  EXPECT_GT(w.resource<ActingPolicy>().version, 0);    // and picked up by the acting side
}

}  // namespace
}  // namespace ohprl::testing
