// A fake arm for the robot server's tests: its TCP where the test puts it, the last target it
// was given, an error when the test raises one.
#pragma once

#include <optional>
#include <string>

#include "bridge/robot_server_core.h"

namespace ohprl::bridge::testing {

class FakeRobot final : public RobotBackend {
 public:
  RobotDescription describe() const override {
    RobotDescription d;
    d.name = "fake";
    d.control_rate_hz = 1000;
    return d;
  }
  RobotState state() override {
    RobotState s;
    s.tcp_pose = tcp;
    s.error = error;
    s.error_text = error ? "reflex" : "";
    return s;
  }
  void set_target(const Pose& pose, const Twist&) override {
    target = pose;
    ++targets;
  }
  void gripper(const GripperCommand& c) override { width = c.width; }
  bool reset(const ResetCommand&, std::string& why) override {
    if (reset_fails) why = "joint limit";
    return !reset_fails;
  }
  void clear_errors() override { error = false; }
  CameraFrames frames(const CameraRequest&) override { return {}; }
  std::optional<SimState> sim_state() override {
    if (!simulated) return std::nullopt;
    return SimState{{{"ball", {0.5, 0, 0.03, 0, 0, 0, 1}}}};
  }

  Pose tcp{0.5, 0.0, 0.2, 1, 0, 0, 0};
  Pose target{};
  int targets = 0;
  double width = -1;
  bool error = false, reset_fails = false, simulated = false;
};

}  // namespace ohprl::bridge::testing
