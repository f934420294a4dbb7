// Training on synthetic labelled episodes whose success is a known region of the features:
// the held-out part is classified well, the splits keep episodes whole and add up, the threshold
// reaches the precision asked on validation, and labels without successes are refused.
#include "systems/reward/classifier_training.h"

#include <gtest/gtest.h>

#include "engine/core/random.h"

namespace ohprl {
namespace {

// `episodes` episodes of 20 steps: feature 0 rises from 0 to 1 with noise, feature 1 is noise;
// the episode's last step is a success (feature 0 above 0.9), as a press ends a Press Bell one
RewardLabels ramp_episodes(int episodes, std::uint64_t seed) {
  RewardLabels l;
  l.source = "sensors";
  l.features = {{"progress", 0, 1}, {"noise", 1, 1}};
  l.width = 2;
  RandomStream rng(seed);
  for (int e = 0; e < episodes; ++e) {
    for (int s = 0; s < 20; ++s) {
      const bool last = s == 19;
      const double progress = last ? rng.uniform(0.92, 1.0) : rng.uniform(0.0, 0.85) * s / 18.0;
      const double row[2] = {progress, rng.normal(0.0, 1.0)};
      l.append(row, last, e);
    }
  }
  return l;
}

TEST(ClassifierTraining, LearnsAKnownSuccessRegionAndReportsHeldOutEpisodes) {
  const RewardLabels labels = ramp_episodes(200, 1);
  ClassifierSettings s;
  s.hidden = {16, 16};
  s.steps = 800;
  s.batch = 64;
  ClassifierReport report;
  const RewardModel model = train_reward_classifier(labels, s, report);
  EXPECT_EQ(report.episodes, 200u);
  EXPECT_EQ(report.training_rows + report.validation_rows + report.holdout_rows, labels.count());
  EXPECT_EQ(report.holdout_rows, 40u * 20u);  // 20% of the episodes, whole
  EXPECT_EQ(report.holdout_positives, 40u);
  EXPECT_GE(report.holdout.precision(), 0.97);
  EXPECT_GE(report.holdout.recall(), 0.97);
  EXPECT_GE(report.validation.precision(), s.min_precision);
  EXPECT_GE(report.validation.true_positives + 1, report.validation_positives);  // finds them
  EXPECT_GT(model.threshold, 0.49);
  EXPECT_TRUE(report.precision_reached);
  // the standardisation is the training part's: feature 1 is N(0, 1)
  EXPECT_NEAR(model.mean[1], 0.0f, 0.1f);
  EXPECT_NEAR(model.inv_std[1], 1.0f, 0.1f);
}

TEST(ClassifierTraining, FalsePositivesRightBeforeASuccessAreCountedApart) {
  ClassifierSettings s;
  s.hidden = {16, 16};
  s.steps = 800;
  s.batch = 64;
  ClassifierReport report;
  const RewardModel model = train_reward_classifier(ramp_episodes(200, 1), s, report);
  // two episodes of three steps with success-like rows where there is none: episode 7's second
  // step (right before its success) and episode 8's first (two steps before it)
  RewardLabels l;
  l.source = "sensors";
  l.features = {{"progress", 0, 1}, {"noise", 1, 1}};
  l.width = 2;
  const double low[2] = {0.1, 0.0}, high[2] = {0.97, 0.0};
  l.append(low, false, 7);
  l.append(high, false, 8);  // rows of two episodes interleave, as with several entities
  l.append(high, false, 7);
  l.append(low, false, 8);
  l.append(high, true, 7);
  l.append(high, true, 8);
  const Confusion c = evaluate_classifier(model, l, {0, 1, 2, 3, 4, 5});
  EXPECT_EQ(c.true_positives, 2u);
  EXPECT_EQ(c.false_positives, 2u);
  EXPECT_EQ(c.early_positives, 1u);  // episode 7's; episode 8's came two steps early
}

// A confident classifier's false positives can sit above 0.95: the threshold search goes on up
// to 0.9999, and says when no threshold reaches the precision asked.
TEST(ClassifierTraining, TheThresholdGoesAboveTheConfidentFalsePositives) {
  RewardLabels l;
  l.source = "sensors";
  l.features = {{"progress", 0, 1}};
  l.width = 1;
  const double row[1] = {0.0};
  std::vector<double> p;
  for (int e = 0; e < 20; ++e) {  // 3 steps: a failure, a near miss at 0.97, the success
    l.append(row, false, e);
    l.append(row, false, e);
    l.append(row, true, e);
    p.insert(p.end(), {0.1, e < 10 ? 0.97 : 0.2, e < 18 ? 0.9990 : 0.985});
  }
  std::vector<std::size_t> all(l.count());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  const ThresholdChoice high = choose_threshold(p, l, all, 0.99);
  EXPECT_TRUE(high.reached);
  EXPECT_DOUBLE_EQ(high.threshold, 0.97);  // the lowest above every near miss: "p > t"
  // a near miss as confident as the surest success: nothing reaches 100%, the best is kept
  p[1] = 0.99995;
  const ThresholdChoice best = choose_threshold(p, l, all, 1.0);
  EXPECT_FALSE(best.reached);
  EXPECT_DOUBLE_EQ(best.threshold, 0.97);  // 20 of 21; above 0.9995 only the near miss is left
  EXPECT_GE(threshold_candidates().back(), 0.9999);
}

TEST(ClassifierTraining, TheSameSeedGivesTheSameModel) {
  const RewardLabels labels = ramp_episodes(60, 2);
  ClassifierSettings s;
  s.hidden = {8};
  s.steps = 100;
  s.batch = 32;
  ClassifierReport a, b;
  const RewardModel first = train_reward_classifier(labels, s, a);
  const RewardModel second = train_reward_classifier(labels, s, b);
  EXPECT_EQ(first.parameters().values(), second.parameters().values());
  s.seed = 1;
  const RewardModel other = train_reward_classifier(labels, s, b);
  EXPECT_NE(first.parameters().values(), other.parameters().values());
}

TEST(ClassifierTraining, LabelsWithoutSuccessesAreRefused) {
  RewardLabels labels = ramp_episodes(50, 3);
  std::fill(labels.labels.begin(), labels.labels.end(), std::uint8_t{0});
  try {
    ClassifierReport report;
    (void)train_reward_classifier(labels, ClassifierSettings{}, report);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("0 successes"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ohprl
