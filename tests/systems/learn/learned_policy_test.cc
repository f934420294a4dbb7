// The learned policy alone: it acts with the learner's initial actor (marked prior) until a
// snapshot is published, then with the snapshot; `mean` is tanh(mu) scaled by ActionScale.
#include "systems/learn/learned_policy.h"

#include <gtest/gtest.h>

#include "components/arm.h"
#include "components/learner.h"
#include "components/operator.h"
#include "engine/testing/system_harness.h"

namespace ohprl::testing {
namespace {

LearnerConfig small() {
  LearnerConfig c;
  c.observation_size = 4;
  c.hidden = {16, 16};
  c.seed = 3;
  return c;
}

std::unique_ptr<SystemHarness> harness(const std::string& mode) {
  LearnedPolicy::Params p;
  p.mode = mode;
  return std::make_unique<SystemHarness>(
      std::make_shared<const LearnedPolicy>(p), 1, 0, "policy", [](World& w) {
        RandomStream init(small().seed);
        const ActorNetwork& actor = w.emplace_resource<ActorNetwork>(small(), init);
        w.emplace_resource<PolicySnapshot>(initial_snapshot(small(), actor));
        w.emplace_resource<ActionScale>(ActionScale{0.05, 0.3});
      });
}

// the scaled mean action of `values` on observation o, computed here independently
ArmAction expected(const nn::Buffer<float>& values, const std::vector<double>& o) {
  ActingPolicy reference(small());
  reference.params.values() = values;
  nn::Matrix<float> obs(4, 1), action;
  for (int k = 0; k < 4; ++k) obs(k, 0) = static_cast<float>(o[static_cast<std::size_t>(k)]);
  reference.policy.mean_action(reference.params, obs, action);
  double n[kActionSize];
  for (int k = 0; k < kActionSize; ++k) n[k] = action(k, 0);
  return from_normalized(n, ActionScale{0.05, 0.3});
}

TEST(LearnedPolicy, ActsWithTheInitialActorUntilASnapshotThenWithTheSnapshot) {
  auto h = harness("mean");
  const std::vector<double> o = {0.3, -0.2, 0.5, 0.1};
  h->component<Observation>(0).values = o;
  h->run();
  const nn::Buffer<float> initial = h->resource<ActorNetwork>().params.values();
  PolicyAction a = h->component<PolicyAction>(0);
  EXPECT_TRUE(a.prior);
  ArmAction want = expected(initial, o);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(a.action.delta_position[k], want.delta_position[k], 1e-6);
  EXPECT_NEAR(a.action.gripper, want.gripper, 1e-6);

  PolicySnapshot& snapshot = h->resource<PolicySnapshot>();
  snapshot.actor_values = initial;
  for (float& v : snapshot.actor_values) v *= 1.5f;
  snapshot.version = 10;
  h->run();
  a = h->component<PolicyAction>(0);
  EXPECT_FALSE(a.prior);
  want = expected(snapshot.actor_values, o);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(a.action.delta_position[k], want.delta_position[k], 1e-6);
    EXPECT_NEAR(a.action.delta_rotation[k], want.delta_rotation[k], 1e-6);
  }
  EXPECT_EQ(h->resource<ActingPolicy>().version, 10);
}

TEST(LearnedPolicy, SamplesVaryAroundTheMeanAndStayInRange) {
  auto h = harness("sample");
  h->component<Observation>(0).values = {0.3, -0.2, 0.5, 0.1};
  double spread = 0.0;
  std::vector<double> first;
  for (int t = 0; t < 20; ++t) {
    h->run();
    const ArmAction& a = h->component<PolicyAction>(0).action;
    for (double x : a.delta_position) EXPECT_LE(std::abs(x), 0.05 + 1e-12);
    EXPECT_GE(a.gripper, 0.0);
    EXPECT_LE(a.gripper, 1.0);
    if (first.empty()) first = {a.delta_position.begin(), a.delta_position.end()};
    spread = std::max(spread, std::abs(a.delta_position[0] - first[0]));
  }
  EXPECT_GT(spread, 1e-3);  // a new draw each tick
}

TEST(LearnedPolicy, RefusesASnapshotOfAnotherSize) {
  auto h = harness("mean");
  h->component<Observation>(0).values = {0, 0, 0, 0};
  h->resource<PolicySnapshot>().actor_values.assign(10, 0.0f);
  h->resource<PolicySnapshot>().version = 1;
  EXPECT_THROW(h->run(), RuntimeError);
}

}  // namespace
}  // namespace ohprl::testing
