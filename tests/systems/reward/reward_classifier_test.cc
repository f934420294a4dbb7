// The reward classifier system alone, on synthetic features and a model whose probabilities are
// known (no hidden layer: P = sigmoid(10 x - 5)): its verdict replaces the judge's success or only
// watches it, disagreements are counted per episode, k consecutive steps are honoured, and a
// model of other features is refused when the pipeline starts. Also the episode log's record of
// the verdicts.
#include "systems/reward/reward_classifier.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "components/episode.h"
#include "components/reward.h"
#include "components/task.h"
#include "engine/core/errors.h"
#include "engine/testing/system_harness.h"
#include "systems/metrics/episode_log.h"
#include "systems/reward/reward_model.h"

namespace ohprl::testing {
namespace {

namespace fs = std::filesystem;

class RewardClassifierTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("ohprl-reward-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    model_path_ = (dir_ / "model.safetensors").string();
    write_model(model_path_, "signal");
  }
  void TearDown() override { fs::remove_all(dir_); }

  // P(success | x) = sigmoid(10 x - 5): x = 1 -> 0.993, x = 0 -> 0.0067
  static void write_model(const std::string& path, const std::string& feature) {
    RewardModel m("sensors", {{feature, 0, 1}}, {});
    m.parameters().values() = {10.0f, -5.0f};  // output weight, output bias
    m.threshold = 0.5;
    save_reward_model(path, m);
  }

  std::unique_ptr<SystemHarness> harness(std::string reward, std::int64_t consecutive = 1,
                                         std::size_t entities = 1) {
    RewardClassifier::Params p;
    p.model = model_path_;
    p.reward = std::move(reward);
    p.consecutive = consecutive;
    auto h = std::make_unique<SystemHarness>(std::make_shared<const RewardClassifier>(p), entities,
                                             0, "reward_classifier", [](World& w) {
                                               RewardFeatureLayout& layout =
                                                   w.emplace_resource<RewardFeatureLayout>();
                                               layout.provider = "sensors";
                                               layout.features = {{"signal", 0, 1}};
                                               layout.size = 1;
                                             });
    for (RewardFeatures& f : h->components<RewardFeatures>()) f.values = {0.0};
    return h;
  }

  // what a task judge leaves for a step that did not end the episode, or that it called a success
  static void judged(SystemHarness& h, Entity e, bool success, bool out_of_time = false) {
    StepOutcome& o = h.component<StepOutcome>(e);
    o = StepOutcome{};
    o.success = success;
    o.reward = success ? 1.0 : 0.0;
    o.terminated = success;
    o.out_of_time = out_of_time;
    o.truncated = !success && out_of_time;
    if (h.world().has<EpisodeClock>()) {
      EpisodeClock& clock = h.component<EpisodeClock>(e);
      ++clock.step;
      clock.episode_return += o.reward;
      h.component<TaskStatus>(e).event =
          success ? TaskEvent::success : (o.truncated ? TaskEvent::time_limit : TaskEvent::none);
    }
  }

  fs::path dir_;
  std::string model_path_;
};

TEST_F(RewardClassifierTest, ItsVerdictBecomesTheRewardAndEndsTheEpisode) {
  auto h = harness("classifier");
  h->component<RewardFeatures>(0).values = {1.0};
  judged(*h, 0, /*success=*/false);
  h->run();
  const StepOutcome& o = h->component<StepOutcome>(0);
  EXPECT_TRUE(o.success);
  EXPECT_DOUBLE_EQ(o.reward, 1.0);
  EXPECT_TRUE(o.terminated);
  EXPECT_FALSE(o.truncated);
  EXPECT_EQ(h->component<TaskStatus>(0).event, TaskEvent::success);
  EXPECT_DOUBLE_EQ(h->component<EpisodeClock>(0).episode_return, 1.0);
  const RewardVerdict& v = h->component<RewardVerdict>(0);
  EXPECT_NEAR(v.probability, 1.0 / (1.0 + std::exp(-5.0)), 1e-6);
  EXPECT_FALSE(v.detector_success);
  EXPECT_EQ(v.false_positives, 1);
  EXPECT_EQ(v.false_negatives, 0);
}

TEST_F(RewardClassifierTest, ASuccessItMissesDoesNotEndTheEpisodeUnlessTimeIsUp) {
  auto h = harness("classifier", 1, 2);
  judged(*h, 0, /*success=*/true);
  judged(*h, 1, /*success=*/true, /*out_of_time=*/true);
  h->run();
  const StepOutcome& running = h->component<StepOutcome>(0);
  EXPECT_FALSE(running.success);
  EXPECT_DOUBLE_EQ(running.reward, 0.0);
  EXPECT_FALSE(running.done());
  EXPECT_EQ(h->component<TaskStatus>(0).event, TaskEvent::none);
  EXPECT_DOUBLE_EQ(h->component<EpisodeClock>(0).episode_return, 0.0);
  EXPECT_EQ(h->component<RewardVerdict>(0).false_negatives, 1);
  EXPECT_TRUE(h->component<RewardVerdict>(0).detector_succeeded);
  const StepOutcome& last = h->component<StepOutcome>(1);
  EXPECT_TRUE(last.truncated);
  EXPECT_FALSE(last.terminated);
  EXPECT_EQ(h->component<TaskStatus>(1).event, TaskEvent::time_limit);
}

TEST_F(RewardClassifierTest, AFailureStaysAFailure) {
  auto h = harness("classifier");
  h->component<RewardFeatures>(0).values = {1.0};
  judged(*h, 0, false);
  h->component<StepOutcome>(0).terminated = true;  // the bell tipped
  h->component<TaskStatus>(0).event = TaskEvent::tipped;
  h->run();
  EXPECT_FALSE(h->component<StepOutcome>(0).success);
  EXPECT_TRUE(h->component<StepOutcome>(0).terminated);
  EXPECT_EQ(h->component<TaskStatus>(0).event, TaskEvent::tipped);
  EXPECT_DOUBLE_EQ(h->component<StepOutcome>(0).reward, 0.0);
}

TEST_F(RewardClassifierTest, WaitsForConsecutiveStepsAboveTheThreshold) {
  auto h = harness("classifier", /*consecutive=*/3);
  auto step = [&](double x) {
    h->component<RewardFeatures>(0).values = {x};
    judged(*h, 0, false);
    h->run();
    return h->component<StepOutcome>(0).success;
  };
  EXPECT_FALSE(step(1.0));
  EXPECT_FALSE(step(1.0));
  EXPECT_EQ(h->component<RewardVerdict>(0).streak, 2);
  EXPECT_FALSE(step(0.0));  // the streak breaks within the episode
  EXPECT_EQ(h->component<RewardVerdict>(0).streak, 0);
  EXPECT_FALSE(step(1.0));
  EXPECT_FALSE(step(1.0));
  EXPECT_TRUE(step(1.0));  // three in a row
}

TEST_F(RewardClassifierTest, WatchingOnlyKeepsTheJudgesOutcomeAndCountsPerEpisode) {
  auto h = harness("ground_truth");
  EXPECT_FALSE(h->world().has<EpisodeClock>());  // it writes nothing of the episode's
  h->component<RewardFeatures>(0).values = {1.0};
  judged(*h, 0, false);
  h->run();  // a false positive
  EXPECT_FALSE(h->component<StepOutcome>(0).success);
  EXPECT_EQ(h->component<RewardVerdict>(0).false_positives, 1);
  h->component<RewardFeatures>(0).values = {0.0};
  judged(*h, 0, true);
  h->run();  // the detector's success, missed: the episode ends as the judge says
  EXPECT_TRUE(h->component<StepOutcome>(0).terminated);
  EXPECT_EQ(h->component<RewardVerdict>(0).false_negatives, 1);
  EXPECT_EQ(h->component<RewardVerdict>(0).false_positives, 1);
  judged(*h, 0, false);
  h->run();  // the next episode's first step: counters start again
  EXPECT_EQ(h->component<RewardVerdict>(0).false_positives, 0);
  EXPECT_EQ(h->component<RewardVerdict>(0).false_negatives, 0);
  EXPECT_FALSE(h->component<RewardVerdict>(0).detector_succeeded);
}

TEST_F(RewardClassifierTest, AModelOfOtherFeaturesIsRefusedAtStart) {
  write_model(model_path_, "another_signal");
  try {
    harness("classifier");
    FAIL() << "a mismatched model was accepted";
  } catch (const RuntimeError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(model_path_), std::string::npos) << what;
    EXPECT_NE(what.find("another_signal:1"), std::string::npos) << what;
    EXPECT_NE(what.find("[signal:1]"), std::string::npos) << what;
  }
}

TEST_F(RewardClassifierTest, AMissingModelNamesTheFile) {
  fs::remove(model_path_);
  try {
    harness("classifier");
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find(model_path_), std::string::npos) << e.what();
  }
}

TEST(EpisodeLogRewardClassifier, RecordsTheDetectorsSuccessAndTheClassifiersMistakes) {
  EpisodeLogger::Params p;
  p.reward_classifier = true;
  SystemHarness h = SystemHarness::of<EpisodeLogger>(p);
  StepOutcome& o = h.component<StepOutcome>(0);
  o.terminated = true;
  o.success = false;  // the classifier missed it
  RewardVerdict& v = h.component<RewardVerdict>(0);
  v.detector_succeeded = true;
  v.false_negatives = 1;
  v.false_positives = 2;
  h.run();
  const auto& records = h.resource<EpisodeLog>().records;
  ASSERT_EQ(records.size(), 1u);
  EXPECT_TRUE(records[0].classifier_judged);
  EXPECT_TRUE(records[0].true_success);
  EXPECT_FALSE(records[0].success);
  EXPECT_EQ(records[0].reward_false_negatives, 1);
  EXPECT_EQ(records[0].reward_false_positives, 2);
}

}  // namespace
}  // namespace ohprl::testing
