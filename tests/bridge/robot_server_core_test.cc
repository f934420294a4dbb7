// The robot server's safety on a fake arm, with no transport: targets clipped into the workspace
// box and to the largest step, non-finite and malformed requests refused with nothing moved, the
// watchdog holding the arm where it is when commands stop, motion refused after an error until
// clear_error, and a real robot's refusal of sim-only requests naming the reward classifier.
#include "bridge/robot_server_core.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "tests/bridge/fake_robot.h"

namespace ohprl::bridge {
namespace {

using testing::FakeRobot;

ServerLimits limits() {
  ServerLimits l;
  l.workspace_low = {0.3, -0.3, 0.05};
  l.workspace_high = {0.7, 0.3, 0.4};
  l.max_step = 0.05;
  l.watchdog_s = 0.5;
  return l;
}

Reply reply_of(const Message& m) {
  return std::get<Reply>(m);
}

ImpedanceTarget toward(double x, double y, double z) {
  return {1, {x, y, z, 1, 0, 0, 0}, {2000, 2000, 2000, 150, 150, 150}};
}

TEST(RobotServer, ClipsEveryTargetIntoTheBoxAndToTheLargestStep) {
  FakeRobot robot;
  RobotServerCore server(robot, limits());
  // inside and near: as sent
  Reply r = reply_of(server.handle(toward(0.52, 0.01, 0.21), 0.0));
  EXPECT_TRUE(r.ok);
  EXPECT_FALSE(r.clipped);
  EXPECT_DOUBLE_EQ(robot.target[0], 0.52);
  // far: 5 cm from the TCP along the same direction
  r = reply_of(server.handle(toward(0.5, 0.2, 0.2), 0.1));
  EXPECT_TRUE(r.clipped);
  EXPECT_NEAR(robot.target[1], 0.05, 1e-12);
  EXPECT_NEAR(robot.target[0], 0.5, 1e-12);
  // below the table: into the box first (z 0.05), then the step from z 0.2 (to 0.15)
  r = reply_of(server.handle(toward(0.5, 0.0, -1.0), 0.2));
  EXPECT_TRUE(r.clipped);
  EXPECT_NEAR(robot.target[2], 0.15, 1e-12);
  robot.tcp = {0.3, 0.0, 0.05, 1, 0, 0, 0};  // at the box's corner: outside it is refused
  EXPECT_TRUE(reply_of(server.handle(toward(0.0, 0.0, 0.05), 0.3)).clipped);
  EXPECT_GE(robot.target[0], 0.3);
  EXPECT_EQ(server.clipped_targets(), 3);
  // the hello names the limits the server enforces, not the arm's own
  const HelloReply hello = std::get<HelloReply>(server.handle(Hello{}, 0.4));
  EXPECT_EQ(hello.robot.workspace_low[2], 0.05);
  EXPECT_EQ(hello.robot.max_step, 0.05);
  EXPECT_EQ(hello.robot.name, "fake");
}

TEST(RobotServer, AMalformedOrNonFiniteTargetMovesNothing) {
  FakeRobot robot;
  RobotServerCore server(robot, limits());
  nlohmann::json t = nlohmann::json::from_msgpack(encode(toward(0.5, 0, 0.2)));
  t["pose"][0] = std::numeric_limits<double>::quiet_NaN();
  const std::vector<std::uint8_t> nan_bytes = nlohmann::json::to_msgpack(t);
  Reply r = std::get<Reply>(decode(server.handle(nan_bytes.data(), nan_bytes.size(), 0.0)));
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error, "impedance_target.pose[0]: not a finite number");
  const std::uint8_t garbage[] = {0xc1, 0x00, 0xff};
  r = std::get<Reply>(decode(server.handle(garbage, sizeof garbage, 0.0)));
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(robot.targets, 0) << "a refused message moved the arm";
  // a server's own message is not a request
  EXPECT_FALSE(reply_of(server.handle(RobotState{}, 0.0)).ok);
  EXPECT_EQ(server.refused_messages(), 3);
}

TEST(RobotServer, TheWatchdogHoldsWhereTheArmIsWhenCommandsStop) {
  FakeRobot robot;
  RobotServerCore server(robot, limits());
  server.tick(10.0);
  EXPECT_FALSE(server.holding()) << "nothing commanded yet: nothing to stop";
  EXPECT_TRUE(reply_of(server.handle(toward(0.53, 0.0, 0.2), 1.0)).ok);
  robot.tcp = {0.52, 0.0, 0.2, 1, 0, 0, 0};  // on its way to 0.53
  server.tick(1.4);
  EXPECT_FALSE(server.holding());
  server.tick(1.6);  // 0.6 s without a command
  EXPECT_TRUE(server.holding());
  EXPECT_DOUBLE_EQ(robot.target[0], 0.52) << "held where it is, not at the stale target";
  EXPECT_EQ(server.watchdog_trips(), 1);
  server.tick(5.0);
  EXPECT_EQ(server.watchdog_trips(), 1) << "one trip per silence";
  // a new client's command takes over again
  EXPECT_TRUE(reply_of(server.handle(toward(0.5, 0.0, 0.2), 6.0)).ok);
  EXPECT_FALSE(server.holding());
}

TEST(RobotServer, AfterAnErrorMotionIsRefusedUntilClearError) {
  FakeRobot robot;
  RobotServerCore server(robot, limits());
  robot.error = true;
  Reply r = reply_of(server.handle(toward(0.5, 0.0, 0.2), 0.0));
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("reflex"), std::string::npos) << r.error;
  robot.error = false;  // the reflex passed, but nobody cleared it
  EXPECT_FALSE(reply_of(server.handle(toward(0.5, 0.0, 0.2), 0.1)).ok);
  EXPECT_FALSE(reply_of(server.handle(GripperCommand{0.01, 0.1, 10}, 0.1)).ok);
  EXPECT_EQ(robot.targets, 0);
  EXPECT_EQ(robot.width, -1);
  EXPECT_TRUE(reply_of(server.handle(ClearError{}, 0.2)).ok);
  EXPECT_TRUE(reply_of(server.handle(toward(0.5, 0.0, 0.2), 0.3)).ok);
  EXPECT_EQ(robot.targets, 1);
  // a failed reset is an error too
  robot.reset_fails = true;
  r = reply_of(server.handle(ResetCommand{{}, 10}, 0.4));
  EXPECT_EQ(r.error, "reset failed: joint limit");
  EXPECT_TRUE(server.refusing());
}

TEST(RobotServer, ARealRobotRefusesSimOnlyRequestsNamingTheRewardClassifier) {
  FakeRobot robot;
  RobotServerCore server(robot, limits());
  const Reply r = reply_of(server.handle(SimStateRequest{}, 0.0));
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("reward classifier"), std::string::npos) << r.error;
  robot.simulated = true;
  EXPECT_EQ(std::get<SimState>(server.handle(SimStateRequest{}, 0.0)).objects[0].name, "ball");
}

}  // namespace
}  // namespace ohprl::bridge
