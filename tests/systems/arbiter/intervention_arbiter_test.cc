#include "systems/arbiter/intervention_arbiter.h"

#include <gtest/gtest.h>

#include "components/arm.h"
#include "engine/math/rotation.h"
#include "engine/testing/system_harness.h"

namespace ohprl::testing {
namespace {

TEST(InterventionArbiter, ExecutesThePolicyWithinTheHardLimits) {
  auto h = SystemHarness::of<InterventionArbiter>({0.02, 0.1}, 2);
  h.component<PolicyAction>(0).action = {{0.01, 0.0, -0.01}, {0.0, 0.05, 0.0}, 0.7};
  h.component<PolicyAction>(1).action = {{0.3, 0.4, 0.0}, {0.0, 0.0, 1.0}, 3.0};
  h.run();
  const ArmAction& a = h.component<ExecutedAction>(0).action;
  EXPECT_DOUBLE_EQ(a.delta_position[2], -0.01);
  EXPECT_DOUBLE_EQ(a.delta_rotation[1], 0.05);
  EXPECT_DOUBLE_EQ(a.gripper, 0.7);
  const ArmAction& b = h.component<ExecutedAction>(1).action;
  EXPECT_NEAR(math::norm(b.delta_position), 0.02, 1e-12);
  EXPECT_NEAR(b.delta_position[0] / b.delta_position[1], 0.75, 1e-12);  // same direction
  EXPECT_NEAR(math::norm(b.delta_rotation), 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(b.gripper, 1.0);
}

}  // namespace
}  // namespace ohprl::testing
