#include "bridge/robot_server_core.h"

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <utility>

namespace ohprl::bridge {

RobotServerCore::RobotServerCore(RobotBackend& robot, ServerLimits limits)
    : robot_(robot), limits_(limits) {
  for (int k = 0; k < 3; ++k) {
    if (!(limits_.workspace_low[k] < limits_.workspace_high[k])) {
      throw std::invalid_argument("robot server: the workspace box is empty on axis " +
                                  std::to_string(k));
    }
  }
  if (!(limits_.max_step > 0) || !(limits_.watchdog_s > 0)) {
    throw std::invalid_argument("robot server: max_step and watchdog_s must be positive");
  }
}

Reply RobotServerCore::refuse(std::uint64_t seq, std::string why) {
  ++refused_;
  return Reply{seq, false, false, std::move(why)};
}

Reply RobotServerCore::target(const ImpedanceTarget& command, double now) {
  if (refusing_) {
    return refuse(command.seq, "motion refused after an error: send clear_error first");
  }
  const RobotState state = robot_.state();
  if (state.error) {
    refusing_ = true;
    return refuse(command.seq, "motion refused: the robot reports an error (" + state.error_text +
                                   "); send clear_error first");
  }
  Pose pose = command.pose;
  bool clipped = false;
  // into the workspace box
  for (int k = 0; k < 3; ++k) {
    const double inside = std::clamp(pose[k], limits_.workspace_low[k], limits_.workspace_high[k]);
    clipped = clipped || inside != pose[k];
    pose[k] = inside;
  }
  // then no farther than max_step from where the TCP is
  const double dx = pose[0] - state.tcp_pose[0], dy = pose[1] - state.tcp_pose[1],
               dz = pose[2] - state.tcp_pose[2];
  const double step = std::sqrt(dx * dx + dy * dy + dz * dz);
  if (step > limits_.max_step) {
    const double scale = limits_.max_step / step;
    pose[0] = state.tcp_pose[0] + scale * dx;
    pose[1] = state.tcp_pose[1] + scale * dy;
    pose[2] = state.tcp_pose[2] + scale * dz;
    clipped = true;
  }
  robot_.set_target(pose, command.stiffness);
  last_command_ = now;
  commanded_ = true;
  holding_ = false;
  if (clipped) ++clipped_;
  return Reply{command.seq, true, clipped, ""};
}

void RobotServerCore::tick(double now) {
  if (!commanded_ || holding_ || now - last_command_ <= limits_.watchdog_s) return;
  // commands have stopped: hold where the arm is, not where the last target pointed
  const RobotState state = robot_.state();
  robot_.set_target(state.tcp_pose, Twist{2000, 2000, 2000, 150, 150, 150});
  holding_ = true;
  ++trips_;
}

Message RobotServerCore::handle(const Message& request, double now) {
  tick(now);
  return std::visit(
      [&](const auto& m) -> Message {
        using T = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<T, Hello>) {
          HelloReply reply;
          reply.robot = robot_.describe();
          reply.robot.workspace_low = limits_.workspace_low;
          reply.robot.workspace_high = limits_.workspace_high;
          reply.robot.max_step = limits_.max_step;
          reply.robot.watchdog_s = limits_.watchdog_s;
          return reply;
        } else if constexpr (std::is_same_v<T, StateRequest>) {
          return robot_.state();
        } else if constexpr (std::is_same_v<T, ImpedanceTarget>) {
          return target(m, now);
        } else if constexpr (std::is_same_v<T, GripperCommand>) {
          if (refusing_) return refuse(0, "gripper refused after an error: send clear_error first");
          robot_.gripper(m);
          return Reply{};
        } else if constexpr (std::is_same_v<T, ResetCommand>) {
          if (refusing_) return refuse(0, "reset refused after an error: send clear_error first");
          std::string error;
          if (!robot_.reset(m, error)) {
            refusing_ = true;
            return refuse(0, "reset failed: " + error);
          }
          holding_ = false;
          commanded_ = false;  // the watchdog waits for the next target
          return Reply{};
        } else if constexpr (std::is_same_v<T, ClearError>) {
          robot_.clear_errors();
          refusing_ = false;
          return Reply{};
        } else if constexpr (std::is_same_v<T, CameraRequest>) {
          return robot_.frames(m);
        } else if constexpr (std::is_same_v<T, SimStateRequest>) {
          std::optional<SimState> sim = robot_.sim_state();
          if (!sim) {
            return refuse(0,
                          "sim_state: a real robot cannot report its objects' poses; judge "
                          "success with a reward classifier (the reward_classifier system)");
          }
          return *sim;
        } else {
          // a reply, a state, frames: what a server sends, not what it is asked
          return refuse(0, std::string("'") + message_type(Message{m}) +
                               "' is a server's message, not a request");
        }
      },
      request);
}

std::vector<std::uint8_t> RobotServerCore::handle(const std::uint8_t* bytes, std::size_t size,
                                                  double now) {
  try {
    return encode(handle(decode(bytes, size), now));
  } catch (const ProtocolError& e) {
    tick(now);
    return encode(refuse(0, e.what()));
  }
}

}  // namespace ohprl::bridge
