// The recorder alone, on a scripted sequence of steps: takeover steps land in D_p with their
// a_p and a_w, all others in D_online, each with the next step's observation, and an episode's
// last step at once.
#include "systems/buffers/transition_recorder.h"

#include <gtest/gtest.h>

#include "components/arm.h"
#include "components/episode.h"
#include "components/operator.h"
#include "components/replay.h"
#include "engine/testing/system_harness.h"

namespace ohprl::testing {
namespace {

struct Step {
  double obs;
  bool takeover;
  double reward;
  bool terminated;
  bool truncated;
};

TEST(TransitionRecorder, RoutesTakeoversToThePreferenceBufferAndTheRestOnline) {
  SystemHarness h(std::make_shared<const TransitionRecorder>(NoParams{}), 1, 0, "recorder",
                  [](World& w) {
                    w.emplace_resource<OnlineBuffer>(16, 2, kActionSize);
                    w.emplace_resource<PreferenceBuffer>(16, 2, kActionSize);
                    w.emplace_resource<ActionScale>(ActionScale{0.05, 0.3});
                  });
  const std::vector<Step> steps = {{0, false, 0, false, false}, {1, true, 0, false, false},
                                   {2, true, 1, true, false},   {3, false, 0, false, false},
                                   {4, false, 0, false, true},  {5, false, 0, false, false}};
  for (const Step& s : steps) {
    h.component<Observation>(0).values = {s.obs, -s.obs};
    h.component<ExecutedAction>(0).commanded = {{0.01 * s.obs, 0, 0}, {}, 1.0};
    Intervention& rec = h.component<Intervention>(0);
    rec.takeover = s.takeover;
    rec.preferred = {{0.0, 0.0, 0.025}, {}, 0.0};   // normalised: z 0.5, gripper -1
    rec.weak = {{0.0, -0.05, 0.0}, {0.15, 0, 0}, 1.0};  // y -1, rx 0.5, gripper 1
    h.component<StepOutcome>(0) = StepOutcome{s.reward, s.terminated, s.terminated, s.truncated};
    h.run();
  }
  const ReplayRing& online = h.resource<OnlineBuffer>().ring;
  const ReplayRing& prefs = h.resource<PreferenceBuffer>().ring;
  // online: 0 -> 1, 3 -> 4, and 4 (the time limit) at once; step 5 still waits for its s'
  ASSERT_EQ(online.size(), 3u);
  const std::vector<float> online_obs = {0, 3, 4}, online_next = {1, 4, 4};
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(online.obs[2 * i], online_obs[i]) << i;
    EXPECT_EQ(online.obs[2 * i + 1], -online_obs[i]) << i;
    EXPECT_EQ(online.next_obs[2 * i], online_next[i]) << i;
    EXPECT_FLOAT_EQ(online.action[kActionSize * i], 0.01f * online_obs[i] / 0.05f) << i;
    EXPECT_EQ(online.done[i], 0.0f) << i;  // a time limit is not a termination
  }
  // preferences: 1 -> 2, and 2 (terminated, reward 1) at once
  ASSERT_EQ(prefs.size(), 2u);
  EXPECT_EQ(prefs.obs[0], 1.0f);
  EXPECT_EQ(prefs.next_obs[0], 2.0f);
  EXPECT_EQ(prefs.obs[2], 2.0f);
  EXPECT_EQ(prefs.reward[1], 1.0f);
  EXPECT_EQ(prefs.done[1], 1.0f);
  for (std::size_t i = 0; i < 2; ++i) {
    const float* a = &prefs.action[kActionSize * i];
    const float* w = &prefs.weak[kActionSize * i];
    EXPECT_FLOAT_EQ(a[2], 0.5f);
    EXPECT_FLOAT_EQ(a[6], -1.0f);
    EXPECT_FLOAT_EQ(w[1], -1.0f);
    EXPECT_FLOAT_EQ(w[3], 0.5f);
    EXPECT_FLOAT_EQ(w[6], 1.0f);
  }
}

TEST(TransitionRecorder, StoresOnlyTheDimensionsTheArbiterLeavesToThePolicy) {
  ActionScale scale{0.05, 0.3};
  scale.learned = {true, true, true, false, false, false, false};  // orientation and gripper held
  SystemHarness h(std::make_shared<const TransitionRecorder>(NoParams{}), 1, 0, "recorder",
                  [&](World& w) {
                    w.emplace_resource<OnlineBuffer>(16, 1, 3);
                    w.emplace_resource<PreferenceBuffer>(16, 1, 3);
                    w.emplace_resource<ActionScale>(scale);
                  });
  h.component<Observation>(0).values = {0.0};
  h.component<ExecutedAction>(0).commanded = {{0.01, -0.02, 0.05}, {0.3, 0, 0}, 1.0};
  h.component<StepOutcome>(0) = StepOutcome{0.0, false, false, true};  // ends: stored at once
  h.run();
  const ReplayRing& online = h.resource<OnlineBuffer>().ring;
  ASSERT_EQ(online.size(), 1u);
  EXPECT_FLOAT_EQ(online.action[0], 0.2f);
  EXPECT_FLOAT_EQ(online.action[1], -0.4f);
  EXPECT_FLOAT_EQ(online.action[2], 1.0f);
}

TEST(TransitionRecorder, BuffersSizedForAnotherActionSpaceAreRefused) {
  ActionScale scale{0.05, 0.3};
  scale.learned = {true, true, true, false, false, false, false};
  const auto build = [&] {
    SystemHarness h(std::make_shared<const TransitionRecorder>(NoParams{}), 1, 0, "recorder",
                    [&](World& w) {
                      w.emplace_resource<OnlineBuffer>(16, 1, kActionSize);
                      w.emplace_resource<PreferenceBuffer>(16, 1, kActionSize);
                      w.emplace_resource<ActionScale>(scale);
                    });
  };
  try {
    build();
    FAIL() << "7-value buffers accepted for 3 learned dimensions";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("leaves 3 dimensions"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ohprl::testing
