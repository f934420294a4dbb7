// The recorder alone, on hand-set steps: each step is stored in its own tick as
// (s, a, r, d, s') with s and s' from the observe phase (Observation::previous and ::values),
// takeover steps in D_p with their a_p and a_w, all others in D_online; an episode's last step
// keeps its true s', with d = 1 only when it ended in success: d = 0 when the time limit
// truncated it or the judge ended a failure (unless failures_terminal).
#include "systems/buffers/transition_recorder.h"

#include <gtest/gtest.h>

#include <cmath>

#include "components/arm.h"
#include "components/episode.h"
#include "components/operator.h"
#include "components/replay.h"
#include "engine/testing/system_harness.h"

namespace ohprl::testing {
namespace {

struct Step {
  double before, after;  // the observation the step was decided on, and the one it left
  bool takeover;
  double reward;
  bool terminated;
  bool truncated;
  bool failed = false;  // terminated by a failure, not a success
};

SystemHarness recorder_harness(const ActionScale& scale, std::size_t obs, std::size_t act,
                               TransitionRecorder::Params params = {}) {
  return SystemHarness(std::make_shared<const TransitionRecorder>(params), 1, 0, "recorder",
                       [&](World& w) {
                         w.emplace_resource<OnlineBuffer>(16, obs, act);
                         w.emplace_resource<PreferenceBuffer>(16, obs, act);
                         w.emplace_resource<ActionScale>(scale);
                       });
}

void take(SystemHarness& h, const Step& s) {
  h.component<Observation>(0).previous = {s.before, -s.before};
  h.component<Observation>(0).values = {s.after, -s.after};
  h.component<ExecutedAction>(0).commanded = {{0.002 * s.before, 0, 0}, {}, 1.0};
  Intervention& rec = h.component<Intervention>(0);
  rec.takeover = s.takeover;
  rec.preferred = {{0.0, 0.0, 0.025}, {}, 0.0};       // normalised: z 0.5, gripper -1
  rec.weak = {{0.0, -0.05, 0.0}, {0.15, 0, 0}, 1.0};  // y -1, rx 0.5, gripper 1
  h.component<StepOutcome>(0) =
      StepOutcome{s.reward, s.terminated && !s.failed, s.terminated, s.truncated};
  h.run();
}

TEST(TransitionRecorder, RoutesTakeoversToThePreferenceBufferAndTheRestOnline) {
  SystemHarness h = recorder_harness(ActionScale{0.05, 0.3}, 2, kActionSize);
  // an episode of three steps ending in success on a takeover, then two more steps
  const std::vector<Step> steps = {{0, 1, false, 0, false, false},
                                   {1, 2, true, 0, false, false},
                                   {2, 3, true, 1, true, false},
                                   {10, 11, false, 0, false, false},
                                   {11, 12, false, 0, false, false}};
  for (const Step& s : steps) take(h, s);
  const ReplayRing& online = h.resource<OnlineBuffer>().ring;
  const ReplayRing& prefs = h.resource<PreferenceBuffer>().ring;
  ASSERT_EQ(online.size(), 3u);  // every step at once: none waits for the next tick
  const std::vector<float> online_obs = {0, 10, 11}, online_next = {1, 11, 12};
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(online.obs[2 * i], online_obs[i]) << i;
    EXPECT_EQ(online.obs[2 * i + 1], -online_obs[i]) << i;
    EXPECT_EQ(online.next_obs[2 * i], online_next[i]) << i;
    EXPECT_EQ(online.next_obs[2 * i + 1], -online_next[i]) << i;
    EXPECT_FLOAT_EQ(online.action[kActionSize * i], 0.002f * online_obs[i] / 0.05f) << i;
    EXPECT_EQ(online.done[i], 0.0f) << i;
  }
  ASSERT_EQ(prefs.size(), 2u);
  EXPECT_EQ(prefs.obs[0], 1.0f);
  EXPECT_EQ(prefs.next_obs[0], 2.0f);
  EXPECT_EQ(prefs.obs[2], 2.0f);
  EXPECT_EQ(prefs.next_obs[2], 3.0f);  // the success step's true s', not its s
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

// The three ways an episode ends, each checked field by field where it lands: the time limit
// (d = 0, s' the state the step left, in D_online), success on a takeover (d = 1, reward 1, in
// D_p with a_p and a_w) and a failure (d = 0, reward 0, in D_online: bootstrapped, as HIL-SERL
// whose episodes end only on success or the time limit).
TEST(TransitionRecorder, TheLastStepOfAnEpisodeKeepsItsTrueNextObservationAndItsKindOfEnd) {
  SystemHarness h = recorder_harness(ActionScale{0.05, 0.3}, 2, kActionSize);
  take(h, {4, 5, false, 0.0, false, true});        // the time limit truncates: d = 0
  take(h, {7, 8, true, 1.0, true, false});         // success while the operator drives: d = 1
  take(h, {9, 6, false, 0.0, true, false, true});  // a failure (the bell tipped): d = 0, r = 0
  const ReplayRing& online = h.resource<OnlineBuffer>().ring;
  const ReplayRing& prefs = h.resource<PreferenceBuffer>().ring;
  ASSERT_EQ(online.size(), 2u);
  ASSERT_EQ(prefs.size(), 1u);
  // time limit
  EXPECT_EQ(online.obs[0], 4.0f);
  EXPECT_EQ(online.obs[1], -4.0f);
  EXPECT_EQ(online.next_obs[0], 5.0f);
  EXPECT_EQ(online.next_obs[1], -5.0f);
  EXPECT_FLOAT_EQ(online.action[0], 0.002f * 4 / 0.05f);
  EXPECT_EQ(online.reward[0], 0.0f);
  EXPECT_EQ(online.done[0], 0.0f) << "a truncated episode bootstraps from its s'";
  // failure
  EXPECT_EQ(online.obs[2], 9.0f);
  EXPECT_EQ(online.next_obs[2], 6.0f);
  EXPECT_EQ(online.next_obs[3], -6.0f);
  EXPECT_FLOAT_EQ(online.action[kActionSize], 0.002f * 9 / 0.05f);
  EXPECT_EQ(online.reward[1], 0.0f);
  EXPECT_EQ(online.done[1], 0.0f) << "a failure bootstraps from its s'";
  // success on a takeover
  EXPECT_EQ(prefs.obs[0], 7.0f);
  EXPECT_EQ(prefs.obs[1], -7.0f);
  EXPECT_EQ(prefs.next_obs[0], 8.0f);
  EXPECT_EQ(prefs.next_obs[1], -8.0f);
  EXPECT_FLOAT_EQ(prefs.action[2], 0.5f);  // a_p
  EXPECT_FLOAT_EQ(prefs.action[6], -1.0f);
  EXPECT_FLOAT_EQ(prefs.weak[1], -1.0f);  // a_w
  EXPECT_FLOAT_EQ(prefs.weak[6], 1.0f);
  EXPECT_EQ(prefs.reward[0], 1.0f);
  EXPECT_EQ(prefs.done[0], 1.0f);
}

TEST(TransitionRecorder, FailuresTerminalStoresAFailureWithDoneOne) {
  TransitionRecorder::Params params;
  params.failures_terminal = true;
  SystemHarness h = recorder_harness(ActionScale{0.05, 0.3}, 2, kActionSize, params);
  take(h, {9, 6, false, 0.0, true, false, true});  // a failure
  take(h, {4, 5, false, 0.0, false, true});        // the time limit: still d = 0
  take(h, {7, 8, false, 1.0, true, false});        // a success
  const ReplayRing& online = h.resource<OnlineBuffer>().ring;
  ASSERT_EQ(online.size(), 3u);
  EXPECT_EQ(online.done[0], 1.0f);
  EXPECT_EQ(online.done[1], 0.0f);
  EXPECT_EQ(online.done[2], 1.0f);
}

TEST(TransitionRecorder, TruncationTerminalStoresTheTimeLimitWithDoneOne) {
  TransitionRecorder::Params params;
  params.truncation_terminal = true;
  SystemHarness h = recorder_harness(ActionScale{0.05, 0.3}, 2, kActionSize, params);
  take(h, {4, 5, false, 0.0, false, true});        // the time limit: d = 1
  take(h, {9, 6, false, 0.0, true, false, true});  // a failure: still bootstrapped
  take(h, {1, 2, false, 0.0, false, false});       // a step on the way
  const ReplayRing& online = h.resource<OnlineBuffer>().ring;
  ASSERT_EQ(online.size(), 3u);
  EXPECT_EQ(online.done[0], 1.0f);
  EXPECT_EQ(online.done[1], 0.0f);
  EXPECT_EQ(online.done[2], 0.0f);
}

// every D_p row keeps its correction's kind; an online row is clean
TEST(TransitionRecorder, EachPreferenceRowKeepsTheKindOfItsCorrection) {
  SystemHarness h = recorder_harness(ActionScale{0.05, 0.3}, 2, kActionSize,
                                     TransitionRecorder::Params{true, false});
  const std::vector<TakeoverKind> kinds = {TakeoverKind::wrong, TakeoverKind::late,
                                           TakeoverKind::clean, TakeoverKind::unneeded};
  for (std::size_t i = 0; i < kinds.size(); ++i) {
    h.component<Intervention>(0).kind = kinds[i];
    take(h, {double(i), double(i) + 1, true, 0, false, false});
  }
  h.component<Intervention>(0).kind = TakeoverKind::wrong;  // stale: not a takeover step
  take(h, {9, 10, false, 0, false, false});
  const ReplayRing& prefs = h.resource<PreferenceBuffer>().ring;
  const ReplayRing& online = h.resource<OnlineBuffer>().ring;
  ASSERT_EQ(prefs.size(), 4u);
  for (std::size_t i = 0; i < kinds.size(); ++i) {
    EXPECT_EQ(prefs.kind[i], static_cast<float>(kinds[i])) << i;
    EXPECT_EQ(online.kind[i], static_cast<float>(kinds[i])) << i;  // takeovers_online
  }
  ASSERT_EQ(online.size(), 5u);
  EXPECT_EQ(online.kind[4], 0.0f);
  // a batch drawn from them carries the kinds
  learn::Transitions<float> b;
  b.obs.resize(2, 8);
  b.next_obs.resize(2, 8);
  b.action.resize(kActionSize, 8);
  b.weak_action.resize(kActionSize, 8);
  b.reward.resize(1, 8);
  b.done.resize(1, 8);
  b.segment_start.resize(1, 8);
  b.demo.resize(1, 8);
  b.kind.resize(1, 8);
  RandomStream rng(3);
  prefs.sample_into(rng, 8, b, 0);
  for (Eigen::Index c = 0; c < 8; ++c) {
    const auto row = static_cast<std::size_t>(std::lround(b.obs(0, c)));
    EXPECT_EQ(b.kind(0, c), static_cast<float>(kinds[row])) << c;
  }
}

TEST(TransitionRecorder, StoresOnlyTheDimensionsTheArbiterLeavesToThePolicy) {
  ActionScale scale{0.05, 0.3};
  scale.learned = {true, true, true, false, false, false, false};  // orientation and gripper held
  SystemHarness h = recorder_harness(scale, 1, 3);
  h.component<Observation>(0).previous = {0.0};
  h.component<Observation>(0).values = {0.0};
  h.component<ExecutedAction>(0).commanded = {{0.01, -0.02, 0.05}, {0.3, 0, 0}, 1.0};
  h.component<StepOutcome>(0) = StepOutcome{0.0, false, false, true};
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
    SystemHarness h(std::make_shared<const TransitionRecorder>(TransitionRecorder::Params{}), 1, 0,
                    "recorder", [&](World& w) {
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
