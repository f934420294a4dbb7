// The gamepad operator on a fake pad: takeover exactly while the trigger (or a gripper button)
// is held, the dead zone and its rescaling, the documented axis map and a remapped one; and the
// evdev reader on real struct input_event records written into a pipe: scaling by the kernel's
// ranges, buttons, digital triggers, and a SYN_DROPPED that discards the half-read report.
#include "systems/human/gamepad_operator.h"

#include <fcntl.h>
#include <linux/input.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "components/arm.h"
#include "components/operator.h"
#include "engine/testing/system_harness.h"
#include "systems/human/evdev_gamepad.h"
#include "systems/human/gamepad.h"

namespace ohprl::testing {
namespace {

std::unique_ptr<SystemHarness> with_pad(std::vector<GamepadReading> script,
                                        GamepadOperator::Params p = {}) {
  return std::make_unique<SystemHarness>(
      std::make_shared<const GamepadOperator>(p), 1, 0, "gamepad", [&](World& w) {
        w.emplace_resource<GamepadDevice>().source = std::make_unique<FakeGamepad>(script);
      });
}

GamepadReading pad(std::array<double, kGamepadAxes> axes, unsigned buttons = 0) {
  GamepadReading r;
  r.axes = axes;
  r.buttons = buttons;
  return r;
}

TEST(GamepadOperator, TakesOverWhileTheTriggerIsHeldAndMovesByTheSticks) {
  const std::vector<GamepadReading> script = {
      pad({1.0, 0, 0, 0, 0, 0, 0, 0}),           // stick pushed, trigger released: no takeover
      pad({0, 0, 0, 0, 0, 0.4, 0, 0}),           // trigger short of the threshold
      pad({0, 0, 0, 0, 0, 0.9, 0, 0}),           // trigger held, sticks at rest: hold still
      pad({1.0, -0.55, 0, 0, 0, 1.0, 0, 0}),     // right, and half up (away from the person)
      pad({0.05, 0, -1.0, -1.0, 0, 1.0, 0, 0}),  // inside the dead zone; right stick up-left
      pad({0, 0, 0, 0, 0, 0, 0, 0}),             // released: handed back
  };
  auto h = with_pad(script);
  h->component<PolicyAction>(0).action.gripper = 0.7;
  std::vector<OperatorAction> seen;
  for (std::size_t t = 0; t < script.size(); ++t) {
    h->run();
    seen.push_back(h->component<OperatorAction>(0));
  }
  EXPECT_FALSE(seen[0].takeover);
  EXPECT_FALSE(seen[1].takeover);
  ASSERT_TRUE(seen[2].takeover);
  EXPECT_EQ(seen[2].action.delta_position, (Vec3{0.0, 0.0, 0.0}));
  EXPECT_DOUBLE_EQ(seen[2].action.gripper, 0.7);
  ASSERT_TRUE(seen[3].takeover);
  EXPECT_NEAR(seen[3].action.delta_position[1], 0.03, 1e-12);  // left_x -> +y, full
  // left_y -> +x: up reads negative, so half up moves -x by (0.55 - 0.1) / 0.9 of the scale
  EXPECT_NEAR(seen[3].action.delta_position[0], -0.03 * 0.45 / 0.9, 1e-12);
  ASSERT_TRUE(seen[4].takeover);
  EXPECT_NEAR(seen[4].action.delta_position[1], 0.0, 1e-12);   // dead zone
  EXPECT_NEAR(seen[4].action.delta_position[2], 0.03, 1e-12);  // right_y up -> -z * -1 = raise
  EXPECT_NEAR(seen[4].action.delta_rotation[2], 0.15, 1e-12);  // right_x left -> -yaw * -1
  EXPECT_FALSE(seen[5].takeover);
}

TEST(GamepadOperator, GripperButtonsTakeOverAndTheSuccessButtonOnlyLabels) {
  GamepadOperator::Params p;
  p.success = "north";
  const unsigned south = 1u << kSouth, east = 1u << kEast, north = 1u << kNorth;
  auto h = with_pad({pad({}, south), pad({}, east), pad({}, north)}, p);
  h->component<PolicyAction>(0).action.gripper = 0.2;
  h->run();
  EXPECT_TRUE(h->component<OperatorAction>(0).takeover);
  EXPECT_DOUBLE_EQ(h->component<OperatorAction>(0).action.gripper, 0.0);
  h->run();
  EXPECT_DOUBLE_EQ(h->component<OperatorAction>(0).action.gripper, 1.0);
  h->run();
  EXPECT_FALSE(h->component<OperatorAction>(0).takeover);
  EXPECT_TRUE(h->component<OperatorLabel>(0).success_held);
}

TEST(GamepadOperator, FollowsARemappedLayoutAndAButtonTakeover) {
  GamepadOperator::Params p;
  p.axis_map = {"none", "-z", "+x", "none"};
  p.takeover = "left_bumper";
  p.deadzone = 0.0;
  auto h = with_pad(
      {pad({1, 0.5, 0.5, 1, 0, 1, 0, 0}), pad({1, 0.5, 0.5, 1, 0, 0, 0, 0}, 1u << kLeftBumper)}, p);
  h->run();
  EXPECT_FALSE(h->component<OperatorAction>(0).takeover);  // the trigger no longer takes over
  h->run();
  const OperatorAction& a = h->component<OperatorAction>(0);
  ASSERT_TRUE(a.takeover);
  EXPECT_EQ(a.action.delta_position, (Vec3{0.015, 0.0, -0.015}));
}

TEST(GamepadOperator, RefusesABadAxisMapOrButton) {
  GamepadOperator::Params p;
  p.axis_map = {"+y", "+x", "-yaw", "up"};
  EXPECT_THROW(GamepadOperator{p}, std::invalid_argument);
  GamepadOperator::Params q;
  q.close = "triangle";
  try {
    GamepadOperator op(q);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("close is 'triangle'"), std::string::npos) << e.what();
  }
}

void send(int fd, unsigned short type, unsigned short code, int value) {
  input_event e{};
  e.type = type;
  e.code = code;
  e.value = value;
  ASSERT_EQ(::write(fd, &e, sizeof(e)), static_cast<ssize_t>(sizeof(e)));
}

TEST(EvdevGamepad, ScalesByTheKernelsRangesAndTracksButtons) {
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  // an Xbox pad's ranges: sticks -32768..32767, triggers 0..1023
  EvdevGamepad pad(fds[0], "test pad",
                   {{ABS_X, {-32768, 32767}}, {ABS_Y, {-32768, 32767}}, {ABS_RZ, {0, 1023}}});
  EXPECT_EQ(pad.read().buttons, 0u);  // nothing written yet: no block, all at rest
  send(fds[1], EV_ABS, ABS_X, 32767);
  send(fds[1], EV_ABS, ABS_Y, -32768);
  send(fds[1], EV_ABS, ABS_RZ, 1023);
  send(fds[1], EV_KEY, BTN_SOUTH, 1);
  send(fds[1], EV_SYN, SYN_REPORT, 0);
  GamepadReading r = pad.read();
  EXPECT_NEAR(r.axes[kLeftX], 1.0, 1e-9);
  EXPECT_NEAR(r.axes[kLeftY], -1.0, 1e-9);
  EXPECT_NEAR(r.axes[kRightTrigger], 1.0, 1e-9);
  EXPECT_TRUE(r.pressed(kSouth));
  send(fds[1], EV_KEY, BTN_SOUTH, 0);
  send(fds[1], EV_ABS, ABS_RZ, 0);
  send(fds[1], EV_KEY, BTN_TL2, 1);  // a pad whose left trigger is a button
  send(fds[1], EV_SYN, SYN_REPORT, 0);
  r = pad.read();
  EXPECT_FALSE(r.pressed(kSouth));
  EXPECT_NEAR(r.axes[kRightTrigger], 0.0, 1e-9);
  EXPECT_NEAR(r.axes[kLeftTrigger], 1.0, 1e-9);
  // the reader fell behind: the events up to the next report are not applied
  send(fds[1], EV_SYN, SYN_DROPPED, 0);
  send(fds[1], EV_ABS, ABS_X, -32768);
  send(fds[1], EV_SYN, SYN_REPORT, 0);
  send(fds[1], EV_KEY, BTN_EAST, 1);
  send(fds[1], EV_SYN, SYN_REPORT, 0);
  r = pad.read();
  EXPECT_NEAR(r.axes[kLeftX], 1.0, 1e-9);  // a pipe cannot be asked for its state: kept
  EXPECT_TRUE(r.pressed(kEast));
  ::close(fds[1]);
}

TEST(EvdevGamepad, ANamedFileThatIsNoGamepadIsRefusedClearly) {
  try {
    (void)open_evdev_gamepad("/dev/null");
    FAIL() << "/dev/null was taken for a gamepad";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("'/dev/null' is not a gamepad"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW((void)open_evdev_gamepad("/nonexistent/event0"), std::exception);
}

}  // namespace
}  // namespace ohprl::testing
