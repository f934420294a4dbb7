// The "sensors" feature provider on the real Press Bell scene: in the judge phase it reads the
// state the step left, so its features are exactly the observation the next sense phase builds
// (while no reset intervenes); the button seen on the bell sinks by the detector's travel when
// the detector calls the press a success; and names it does not know are refused.
#include "systems/reward/reward_features.h"

#include <gtest/gtest.h>

#include "components/arm.h"
#include "components/reward.h"
#include "systems/reward/feature_provider.h"
#include "tests/systems/tasks/task_test_support.h"

namespace ohprl::testing {
namespace {

constexpr const char* kFeatures =
    "[tcp_position, flange_force, object0_orientation, object1_in_object0, object1_from_tcp]";

Pipeline press_with_reward_features() {
  return task_pipeline("press_bell",
                       press_bell_script("0.5, 0.0, 0.16, 0.0,  0.5, 0.0, 0.05, 0.0", 25) +
                           "  - name: observation\n"
                           "    params: {features: " +
                           kFeatures +
                           ", scales: []}\n"
                           "  - name: reward_features\n"
                           "    type: reward_features\n"
                           "    params: {source: sensors, features: " +
                           kFeatures + "}\n");
}

TEST(RewardFeatures, AreTheObservationTheNextStepSees) {
  const Pipeline p = press_with_reward_features();
  PipelineRun run(p, nullptr);
  World& w = run.world();
  const RewardFeatureLayout& layout = w.resource<RewardFeatureLayout>();
  EXPECT_EQ(layout.provider, "sensors");
  ASSERT_EQ(layout.size, 3u + 3u + 4u + 3u + 3u);
  std::vector<double> previous;
  bool previous_ended = true;
  int compared = 0;
  for (int t = 0; t < 120; ++t) {
    run.run(1);
    // this tick's observation was built from the state the last tick's step left
    if (!previous_ended) {
      EXPECT_EQ(w.components<Observation>()[0].values, previous) << "tick " << t;
      ++compared;
    }
    previous = w.components<RewardFeatures>()[0].values;
    previous_ended = w.components<StepOutcome>()[0].done();
  }
  EXPECT_GT(compared, 100);
}

TEST(RewardFeatures, TheButtonSeenOnTheBellSinksByTheSuccessTravel) {
  const Pipeline p = press_with_reward_features();
  PipelineRun run(p, nullptr);
  World& w = run.world();
  const std::size_t z = 3 + 3 + 4 + 2;  // object1_in_object0's z
  run.run(1);
  const double at_rest = w.components<RewardFeatures>()[0].values[z];
  double at_success = 0.0;
  for (int t = 0; t < 100 && at_success == 0.0; ++t) {
    run.run(1);
    if (w.components<StepOutcome>()[0].success)
      at_success = w.components<RewardFeatures>()[0].values[z];
  }
  ASSERT_NE(at_success, 0.0) << "the scripted press never succeeded";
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
