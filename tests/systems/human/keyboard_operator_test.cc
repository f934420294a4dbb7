// The keyboard operator on a fake keyboard: takeover exactly while a mapped key is held, the
// documented default keys and steps, the gripper keys, the hold key, the success key, a
// remapped layout, and a clear error for a key name that does not exist or is used twice.
#include "systems/human/keyboard_operator.h"

#include <gtest/gtest.h>

#include "components/arm.h"
#include "components/operator.h"
#include "engine/core/errors.h"
#include "engine/testing/system_harness.h"
#include "systems/human/keyboard.h"

namespace ohprl::testing {
namespace {

using Keys = std::vector<std::vector<std::string>>;

std::unique_ptr<SystemHarness> with_keys(Keys script, KeyboardOperator::Params p = {}) {
  return std::make_unique<SystemHarness>(
      std::make_shared<const KeyboardOperator>(p), 1, 0, "keyboard", [&](World& w) {
        w.emplace_resource<KeyboardDevice>().source = std::make_unique<FakeKeyboard>(script);
      });
}

std::vector<OperatorAction> play(SystemHarness& h, std::size_t steps) {
  std::vector<OperatorAction> seen;
  for (std::size_t t = 0; t < steps; ++t) {
    h.run();
    seen.push_back(h.component<OperatorAction>(0));
  }
  return seen;
}

TEST(KeyboardOperator, TakesOverWhileAMappedKeyIsHeldAndHandsBackOnRelease) {
  const Keys script = {{}, {"up"}, {"up", "right"}, {}, {"x"}, {"w", "q"}, {"down", "up"}};
  auto h = with_keys(script);
  h->component<PolicyAction>(0).action.gripper = 0.4;
  const std::vector<OperatorAction> seen = play(*h, script.size());
  EXPECT_FALSE(seen[0].takeover);
  ASSERT_TRUE(seen[1].takeover);  // up arrow: away from the person = world -x
  EXPECT_EQ(seen[1].action.delta_position, (Vec3{-0.02, 0.0, 0.0}));
  EXPECT_DOUBLE_EQ(seen[1].action.gripper, 0.4);  // no gripper key: the policy's gripper
  ASSERT_TRUE(seen[2].takeover);                  // and right arrow = world +y, together
  EXPECT_EQ(seen[2].action.delta_position, (Vec3{-0.02, 0.02, 0.0}));
  EXPECT_FALSE(seen[3].takeover);  // released: handed back
  EXPECT_FALSE(seen[4].takeover);  // an unmapped key is not a takeover
  ASSERT_TRUE(seen[5].takeover);
  EXPECT_EQ(seen[5].action.delta_position, (Vec3{0.0, 0.0, 0.02}));  // w raises
  EXPECT_EQ(seen[5].action.delta_rotation, (Vec3{0.0, 0.0, 0.1}));   // q turns left
  ASSERT_TRUE(seen[6].takeover);  // opposite keys cancel: a takeover that holds still
  EXPECT_EQ(seen[6].action.delta_position, (Vec3{0.0, 0.0, 0.0}));
}

TEST(KeyboardOperator, GripperKeysAndTheHoldKeyTakeOverWithoutMoving) {
  auto h = with_keys({{"c"}, {"o"}, {"space"}, {"c", "o"}});
  h->component<PolicyAction>(0).action.gripper = 0.5;
  const std::vector<OperatorAction> seen = play(*h, 4);
  for (const OperatorAction& a : seen) {
    ASSERT_TRUE(a.takeover);
    EXPECT_EQ(a.action.delta_position, (Vec3{0.0, 0.0, 0.0}));
  }
  EXPECT_DOUBLE_EQ(seen[0].action.gripper, 0.0);  // c closes
  EXPECT_DOUBLE_EQ(seen[1].action.gripper, 1.0);  // o opens
  EXPECT_DOUBLE_EQ(seen[2].action.gripper, 0.5);  // space: stop, gripper as the policy had it
  EXPECT_DOUBLE_EQ(seen[3].action.gripper, 0.0);  // both: closing wins, as on the SpaceMouse
}

TEST(KeyboardOperator, FollowsARemappedLayoutAndItsSteps) {
  KeyboardOperator::Params p;
  p.plus_x = "i";
  p.minus_x = "k";
  p.plus_z = "page_up";
  p.minus_z = "page_down";
  p.position_step = 0.01;
  auto h = with_keys({{"i", "page_down"}, {"up"}}, p);
  const std::vector<OperatorAction> seen = play(*h, 2);
  ASSERT_TRUE(seen[0].takeover);
  EXPECT_EQ(seen[0].action.delta_position, (Vec3{0.01, 0.0, -0.01}));
  EXPECT_FALSE(seen[1].takeover);  // the up arrow is no longer mapped
}

TEST(KeyboardOperator, TheSuccessKeyLabelsTheStateWithoutTakingOver) {
  KeyboardOperator::Params p;
  p.success = "enter";
  auto h = with_keys({{"enter"}, {}, {"enter", "left"}}, p);
  h->run();
  EXPECT_TRUE(h->component<OperatorLabel>(0).success_held);
  EXPECT_FALSE(h->component<OperatorAction>(0).takeover);
  h->run();
  EXPECT_FALSE(h->component<OperatorLabel>(0).success_held);
  h->run();
  EXPECT_TRUE(h->component<OperatorLabel>(0).success_held);
  EXPECT_TRUE(h->component<OperatorAction>(0).takeover);
  EXPECT_EQ(h->component<OperatorAction>(0).action.delta_position, (Vec3{0.0, -0.02, 0.0}));
}

TEST(KeyboardOperator, RefusesUnknownAndDuplicateKeys) {
  KeyboardOperator::Params p;
  p.hold = "spacebar";
  try {
    KeyboardOperator op(p);
    FAIL() << "accepted a key that does not exist";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("hold is 'spacebar'"), std::string::npos) << e.what();
  }
  KeyboardOperator::Params twice;
  twice.close = "w";
  try {
    KeyboardOperator op(twice);
    FAIL() << "accepted one key for two bindings";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("plus_z and close are both 'w'"), std::string::npos)
        << e.what();
  }
}

TEST(KeyboardOperator, WithoutTheViewerWindowSaysToRunWithView) {
  SystemHarness h(std::make_shared<const KeyboardOperator>(KeyboardOperator::Params{}), 1, 0,
                  "keyboard");
  try {
    h.run();
    FAIL() << "ran without a keyboard";
  } catch (const RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("--view"), std::string::npos) << e.what();
  }
}

TEST(KeyNames, RoundTripAndMatchGlfwNumbers) {
  EXPECT_EQ(key_code("a"), 65);  // GLFW_KEY_A
  EXPECT_EQ(key_code("space"), 32);
  EXPECT_EQ(key_code("up"), 265);
  EXPECT_EQ(key_code("kp_5"), 325);
  EXPECT_EQ(key_code("left_shift"), 340);
  EXPECT_EQ(key_code("nope"), -1);
  for (const std::string& name : key_names()) {
    const int code = key_code(name);
    ASSERT_GE(code, 0) << name;
    ASSERT_LT(code, kKeyCount) << name;
    EXPECT_EQ(key_name(code), name);
  }
}

}  // namespace
}  // namespace ohprl::testing
