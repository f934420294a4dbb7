// The "sensors" feature provider on the real Press Bell scene: in the observe phase it reads the
// sensors' readings of the state the step left, so its features are exactly the observation of
// that state, sensed once (and after a reset both are the new episode's); the button seen on the
// bell sinks by the detector's travel in the step the detector calls the press a success (as the
// label recorder, in the record phase, sees it); and names it does not know are refused.
#include "systems/reward/reward_features.h"

#include <gtest/gtest.h>

#include "components/arm.h"
#include "components/reward.h"
#include "systems/reward/feature_provider.h"
#include "systems/reward/reward_label_recorder.h"
#include "tests/systems/tasks/task_test_support.h"

namespace ohprl::testing {
namespace {

constexpr const char* kFeatures =
    "[tcp_position, flange_force, object0_orientation, object1_in_object0, object1_from_tcp]";

Pipeline press_with_reward_features(const std::string& more = "") {
  return task_pipeline("press_bell",
                       press_bell_script("0.5, 0.0, 0.16, 0.0,  0.5, 0.0, 0.05, 0.0", 25) +
                           "  - name: observation\n"
                           "    params: {features: " +
                           kFeatures +
                           ", scales: []}\n"
                           "  - name: reward_features\n"
                           "    type: reward_features\n"
                           "    params: {source: sensors, features: " +
                           kFeatures + "}\n" + more);
}

TEST(RewardFeatures, AreTheObservationOfTheStateTheStepLeftSensedOnce) {
  const Pipeline p = press_with_reward_features();
  PipelineRun run(p, nullptr);
  World& w = run.world();
  const RewardFeatureLayout& layout = w.resource<RewardFeatureLayout>();
  EXPECT_EQ(layout.provider, "sensors");
  ASSERT_EQ(layout.size, 3u + 3u + 4u + 3u + 3u);
  std::vector<double> last;
  bool last_ended = true;
  int chained = 0;
  for (int t = 0; t < 120; ++t) {
    run.run(1);
    const Observation& o = w.components<Observation>()[0];
    // the same readings of the same state, whether the step's or a reset's
    EXPECT_EQ(o.values, w.components<RewardFeatures>()[0].values) << "tick " << t;
    // and the step was decided on what the last tick left
    if (!last_ended) {
      EXPECT_EQ(o.previous, last) << "tick " << t;
      ++chained;
    }
    last = o.values;
    last_ended = w.components<StepOutcome>()[0].done();
  }
  EXPECT_GT(chained, 100);
}

TEST(RewardFeatures, TheButtonSeenOnTheBellSinksByTheSuccessTravel) {
  const Pipeline p = press_with_reward_features(
      "  - {name: labels, type: reward_label_recorder, params: {episodes: 1}}\n");
  PipelineRun run(p, nullptr);
  run.run(200);  // the recorder stops the run after the episode
  const RewardLabels& labels = run.world().resource<LabelRecording>().labels;
  ASSERT_GT(labels.count(), 2u);
  ASSERT_EQ(labels.labels.back(), 1) << "the scripted press never succeeded";
  const std::size_t z = 3 + 3 + 4 + 2;  // object1_in_object0's z
  const double at_rest = labels.rows[z];
  const double at_success = labels.rows[(labels.count() - 1) * labels.width + z];
  // the judge's success_travel is 8 mm; the button moves along the upright bell's axis
  EXPECT_GT(at_rest - at_success, 0.008);
  EXPECT_LT(at_rest - at_success, 0.02);
}

TEST(RewardFeatures, UnknownNamesAndSourcesAreRefused) {
  EXPECT_THROW((void)make_feature_provider("sensors", {"success"}), std::invalid_argument);
  EXPECT_THROW((void)make_feature_provider("sensors", {"tcp_position", "tcp_position"}),
               std::invalid_argument);
  try {
    (void)make_feature_provider("camera", {"tcp_position"});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sensors"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ohprl::testing
