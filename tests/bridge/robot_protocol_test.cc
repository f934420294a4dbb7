// The robot protocol's messages: each one round-trips through its MessagePack encoding, and a
// message that breaks the protocol (another major version, an unknown type, a missing or
// mistyped field, an array of the wrong length, a number that is not finite, a quaternion that
// is not a unit, a camera frame whose bytes do not match its size, garbage, a truncated message,
// too many bytes) is refused with an error that names the field.
#include "bridge/robot_protocol.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

namespace ohprl::bridge {
namespace {

using json = nlohmann::json;

RobotState a_state() {
  RobotState s;
  s.seq = 41;
  s.stamp = 12.5;
  for (int i = 0; i < kJoints; ++i) {
    s.q[i] = 0.1 * i;
    s.dq[i] = -0.01 * i;
  }
  s.tcp_pose = {0.5, 0.0, 0.3, 1.0, 0.0, 0.0, 0.0};
  s.tcp_twist = {0.01, 0, 0, 0, 0, 0.2};
  s.wrench = {0, 0, -3.5, 0, 0.1, 0};
  s.gripper_width = 0.04;
  s.error = true;
  s.error_text = "reflex";
  return s;
}

// the message as a JSON tree, to break one field of it
json tree_of(const Message& m) {
  return json::from_msgpack(encode(m));
}

// what decoding `tree` refuses it with ("" when it decodes)
std::string refusal(const json& tree) {
  try {
    (void)decode(json::to_msgpack(tree));
  } catch (const ProtocolError& e) {
    return e.what();
  }
  return "";
}

TEST(RobotProtocol, EveryMessageRoundTrips) {
  const RobotState state = a_state();
  const RobotState s = std::get<RobotState>(decode(encode(state)));
  EXPECT_EQ(s.seq, 41u);
  EXPECT_EQ(s.q, state.q);
  EXPECT_EQ(s.tcp_pose, state.tcp_pose);
  EXPECT_EQ(s.wrench, state.wrench);
  EXPECT_EQ(s.error_text, "reflex");
  EXPECT_TRUE(s.error);

  HelloReply hello;
  hello.robot.name = "mujoco press_bell";
  hello.robot.workspace_low = {0.3, -0.3, 0.0};
  hello.robot.workspace_high = {0.7, 0.3, 0.4};
  hello.robot.max_step = 0.05;
  hello.robot.control_rate_hz = 500;
  hello.robot.watchdog_s = 0.5;
  hello.robot.cameras = {{"wrist", "rgb8", 64, 64}, {"front_depth", "depth16", 64, 48}};
  hello.robot.sim_state = true;
  const HelloReply h = std::get<HelloReply>(decode(encode(hello)));
  EXPECT_EQ(h.major, kProtocolMajor);
  EXPECT_EQ(h.robot.name, "mujoco press_bell");
  ASSERT_EQ(h.robot.cameras.size(), 2u);
  EXPECT_EQ(h.robot.cameras[1].encoding, "depth16");
  EXPECT_EQ(h.robot.cameras[1].height, 48);
  EXPECT_TRUE(h.robot.sim_state);

  CameraFrames frames;
  CameraFrame f{"wrist", "rgb8", 4, 2, 3.25, std::vector<std::uint8_t>(4 * 2 * 3)};
  for (std::size_t i = 0; i < f.data.size(); ++i) f.data[i] = static_cast<std::uint8_t>(7 * i);
  frames.frames = {f};
  const CameraFrames back = std::get<CameraFrames>(decode(encode(frames)));
  ASSERT_EQ(back.frames.size(), 1u);
  EXPECT_EQ(back.frames[0].data, f.data);
  EXPECT_EQ(back.frames[0].stamp, 3.25);

  const ImpedanceTarget target{9, {0.5, 0.1, 0.2, 0, 0, 0, 1}, {2000, 2000, 2000, 150, 150, 150}};
  EXPECT_EQ(std::get<ImpedanceTarget>(decode(encode(target))).pose, target.pose);
  EXPECT_EQ(std::get<GripperCommand>(decode(encode(GripperCommand{0.02, 0.1, 20}))).width, 0.02);
  EXPECT_EQ(
      std::get<ResetCommand>(decode(encode(ResetCommand{{0, -0.8, 0, -2.4, 0, 1.6, 0.8}, 30})))
          .q[3],
      -2.4);
  EXPECT_EQ(std::get<SimState>(decode(encode(SimState{{{"bell", {0.5, 0, 0, 0, 0, 0, 1}}}})))
                .objects[0]
                .name,
            "bell");
  const Reply reply = std::get<Reply>(decode(encode(Reply{9, false, false, "motion refused"})));
  EXPECT_FALSE(reply.ok);
  EXPECT_EQ(reply.error, "motion refused");
  for (const Message& m : {Message{StateRequest{}}, Message{ClearError{}},
                           Message{SimStateRequest{}}, Message{CameraRequest{{"wrist"}}},
                           Message{Hello{kProtocolMajor, kProtocolMinor, "client"}}}) {
    EXPECT_EQ(decode(encode(m)).index(), m.index()) << message_type(m);
  }
}

TEST(RobotProtocol, AnotherMajorVersionIsRefusedAndANewerMinorIsRead) {
  json tree = tree_of(Hello{kProtocolMajor + 1, 0, "future"});
  const std::string refused = refusal(tree);
  EXPECT_NE(refused.find("protocol version 2.0, this side speaks 1.0"), std::string::npos)
      << refused;
  tree = tree_of(a_state());
  tree["v"] = {kProtocolMajor, kProtocolMinor + 3};
  tree["a_field_from_the_future"] = 1;  // a newer minor may only add fields
  EXPECT_EQ(refusal(tree), "");
  tree = tree_of(Hello{});
  tree["v"] = {kProtocolMajor, 4};
  EXPECT_EQ(std::get<Hello>(decode(json::to_msgpack(tree))).minor, 4);
}

TEST(RobotProtocol, ABrokenFieldIsRefusedWithItsName) {
  const json state = tree_of(a_state());
  const auto broken = [&](const std::string& key, const json& value) {
    json t = state;
    t[key] = value;
    return refusal(t);
  };
  EXPECT_NE(broken("q", json::array({1, 2, 3})).find("state.q: 3 values, not 7"),
            std::string::npos);
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_NE(broken("q", json::array({0, 0, 0, inf, 0, 0, 0})).find("state.q[3]: not a finite"),
            std::string::npos);
  EXPECT_NE(broken("q", json::array({0, 0, 0, "x", 0, 0, 0})).find("state.q[3]: not a number"),
            std::string::npos);
  EXPECT_NE(broken("seq", -1).find("state.seq: not a count"), std::string::npos);
  EXPECT_NE(broken("error", 1).find("state.error: not true or false"), std::string::npos);
  EXPECT_NE(broken("tcp_pose", json::array({0, 0, 0, 0.5, 0, 0, 0})).find("norm 0.5"),
            std::string::npos);
  json missing = state;
  missing.erase("wrench");
  EXPECT_EQ(refusal(missing), "state.wrench: missing");
  json nan_target = tree_of(ImpedanceTarget{1, {0, 0, 0, 0, 0, 0, 1}, {}});
  nan_target["pose"][1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(refusal(nan_target), "impedance_target.pose[1]: not a finite number");
  json negative = tree_of(ImpedanceTarget{1, {0, 0, 0, 0, 0, 0, 1}, {}});
  negative["stiffness"][4] = -1.0;
  EXPECT_EQ(refusal(negative), "impedance_target.stiffness[4]: negative");
  json unknown = state;
  unknown["type"] = "launch";
  EXPECT_EQ(refusal(unknown), "launch.type: unknown message type 'launch'");
  EXPECT_EQ(refusal(json::array({1, 2})), "message: not a map");
}

TEST(RobotProtocol, ACameraFrameMustCarryTheBytesItsSizeSays) {
  CameraFrames frames;
  frames.frames = {{"front", "depth16", 8, 4, 0.0, std::vector<std::uint8_t>(8 * 4 * 2)}};
  json t = tree_of(frames);
  EXPECT_EQ(refusal(t), "");
  t["frames"][0]["width"] = 9;
  EXPECT_NE(refusal(t).find("camera_frames.frames[0].data: 64 bytes, not 72 (9 x 4 depth16)"),
            std::string::npos)
      << refusal(t);
  t["frames"][0]["width"] = 100000;
  EXPECT_NE(refusal(t).find("frames[0].width"), std::string::npos);
  t = tree_of(frames);
  t["frames"][0]["encoding"] = "jpeg";
  EXPECT_NE(refusal(t).find("unknown camera encoding 'jpeg'"), std::string::npos);
  t = tree_of(frames);
  t["frames"][0]["data"] = "not bytes";
  EXPECT_NE(refusal(t).find("frames[0].data: not binary data"), std::string::npos);
}

TEST(RobotProtocol, GarbageTruncationAndOversizeAreRefusedNotRead) {
  const std::vector<std::uint8_t> whole = encode(a_state());
  for (std::size_t cut = 0; cut < whole.size(); cut += 7) {
    EXPECT_THROW((void)decode(whole.data(), cut), ProtocolError) << "cut at " << cut;
  }
  std::vector<std::uint8_t> garbage(200);
  for (std::size_t i = 0; i < garbage.size(); ++i) garbage[i] = static_cast<std::uint8_t>(i * 37);
  EXPECT_THROW((void)decode(garbage), ProtocolError);
  // two values back to back are not one message
  std::vector<std::uint8_t> twice = whole;
  twice.insert(twice.end(), whole.begin(), whole.end());
  EXPECT_THROW((void)decode(twice), ProtocolError);
  // the size limit holds before anything is parsed
  EXPECT_THROW((void)decode(whole.data(), kMaxMessageBytes + 1), ProtocolError);
}

}  // namespace
}  // namespace ohprl::bridge
