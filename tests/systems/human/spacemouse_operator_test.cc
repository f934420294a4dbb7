// The SpaceMouse operator on a fake device: takeover while deflected or a button is held, the
// documented axis mapping and scale, the gripper buttons; and a clear error without spacenavd.
#include "systems/human/spacemouse_operator.h"

#include <gtest/gtest.h>

#include "components/arm.h"
#include "components/operator.h"
#include "engine/core/errors.h"
#include "engine/testing/system_harness.h"
#include "systems/human/spacemouse_source.h"

namespace ohprl::testing {
namespace {

std::unique_ptr<SystemHarness> with_fake(std::vector<SpaceMouseReading> script,
                                         SpaceMouseOperator::Params p = {}) {
  return std::make_unique<SystemHarness>(
      std::make_shared<const SpaceMouseOperator>(p), 1, 0, "spacemouse", [&](World& w) {
        w.emplace_resource<SpaceMouseDevice>().source = std::make_unique<FakeSpaceMouse>(script);
      });
}

TEST(SpaceMouseOperator, TakesOverWhileThePuckIsDeflectedOrAButtonHeld) {
  const std::vector<SpaceMouseReading> script = {
      {{0, 0, 0, 0, 0, 0}, 0},      // at rest
      {{10, -12, 5, 0, 0, 0}, 0},   // inside the deadzone (5% of 350 = 17.5)
      {{350, 0, 0, 0, 0, 0}, 0},    // full right
      {{0, 0, 0, 0, 0, 0}, 1u},     // left button only: close the gripper
      {{0, 0, -175, 0, 0, 0}, 2u},  // half away from the user, right button: open
      {{0, 0, 0, 0, 700, 0}, 0},    // beyond full scale: clipped
  };
  auto h = with_fake(script);
  h->component<PolicyAction>(0).action.gripper = 0.3;
  std::vector<OperatorAction> seen;
  for (std::size_t t = 0; t < script.size(); ++t) {
    h->run();
    seen.push_back(h->component<OperatorAction>(0));
  }
  EXPECT_FALSE(seen[0].takeover);
  EXPECT_FALSE(seen[1].takeover);
  ASSERT_TRUE(seen[2].takeover);
  EXPECT_NEAR(seen[2].action.delta_position[1], 0.05, 1e-12);  // puck right = world +y
  EXPECT_NEAR(seen[2].action.delta_position[0], 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(seen[2].action.gripper, 0.3);  // no button: the policy's gripper
  ASSERT_TRUE(seen[3].takeover);
  EXPECT_DOUBLE_EQ(seen[3].action.gripper, 0.0);
  EXPECT_EQ(seen[3].action.delta_position, (Vec3{0.0, 0.0, 0.0}));
  ASSERT_TRUE(seen[4].takeover);
  // half deflection, 5% deadzone: (0.5 - 0.05) / 0.95 of the scale, toward the arm = world -x
  EXPECT_NEAR(seen[4].action.delta_position[0], -0.05 * 0.45 / 0.95, 1e-12);
  EXPECT_DOUBLE_EQ(seen[4].action.gripper, 1.0);
  EXPECT_NEAR(seen[5].action.delta_rotation[2], 0.3, 1e-12);  // ry drives world z, clipped
}

TEST(SpaceMouseOperator, FollowsItsAxisMap) {
  SpaceMouseOperator::Params p;
  p.axis_map = {"-x", "+y", "-z", "+z", "-x", "+y"};
  p.position_scale = 0.02;
  auto h = with_fake({{{350, 350, 350, 350, 0, 0}, 0}}, p);
  h->run();
  const ArmAction& a = h->component<OperatorAction>(0).action;
  EXPECT_NEAR(a.delta_position[0], -0.02, 1e-12);
  EXPECT_NEAR(a.delta_position[1], 0.02, 1e-12);
  EXPECT_NEAR(a.delta_position[2], -0.02, 1e-12);
  EXPECT_NEAR(a.delta_rotation[2], 0.3, 1e-12);
}

TEST(SpaceMouseOperator, TheSuccessButtonLabelsTheStateWithoutTakingOver) {
  SpaceMouseOperator::Params p;
  p.success_button = 2;
  auto h =
      with_fake({{{0, 0, 0, 0, 0, 0}, 4u}, {{0, 0, 0, 0, 0, 0}, 0}, {{0, 0, 0, 0, 0, 0}, 5u}}, p);
  h->run();
  EXPECT_TRUE(h->component<OperatorLabel>(0).success_held);
  EXPECT_FALSE(h->component<OperatorAction>(0).takeover);  // labelling is not a takeover
  h->run();
  EXPECT_FALSE(h->component<OperatorLabel>(0).success_held);
  h->run();  // the success key and the close button: labelled, and the close is a takeover
  EXPECT_TRUE(h->component<OperatorLabel>(0).success_held);
  EXPECT_TRUE(h->component<OperatorAction>(0).takeover);
  EXPECT_DOUBLE_EQ(h->component<OperatorAction>(0).action.gripper, 0.0);
  p.success_button = 0;  // the close button's
  EXPECT_THROW(SpaceMouseOperator{p}, std::invalid_argument);
}

TEST(SpaceMouseOperator, RefusesAnAxisMapItCannotRead) {
  SpaceMouseOperator::Params p;
  p.axis_map = {"+x", "y", "+z", "+x", "+y", "+z"};
  try {
    SpaceMouseOperator s(p);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("axis_map[1]"), std::string::npos) << e.what();
  }
}

TEST(SpaceMouseOperator, WithoutSpacenavdPrepareSaysWhatToStart) {
  try {
    SystemHarness h(std::make_shared<const SpaceMouseOperator>(SpaceMouseOperator::Params{}));
    GTEST_SKIP() << "a spacenavd is running here";
  } catch (const RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("spacenavd"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ohprl::testing
