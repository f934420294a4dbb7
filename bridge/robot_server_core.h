// A robot server's request handling and safety, apart from its transport (docs/robot-protocol.md,
// "Safety"): it answers each request from the arm behind it (a RobotBackend: the MuJoCo scene,
// or libfranka on a real arm) and trusts nothing it is sent. Every impedance target is clipped
// into the workspace box and to the largest step from the TCP; with no command for the
// watchdog's time the arm holds where it is; after an error motion is refused until
// clear_error. The server's loop (ZeroMQ, issue 38's next part) only moves bytes in and out.
#pragma once

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "bridge/robot_protocol.h"

namespace ohprl::bridge {

/// The arm a server drives.
class RobotBackend {
 public:
  virtual ~RobotBackend() = default;
  /// What it is: its cameras, control rate and whether it can report sim state. The workspace,
  /// step and watchdog the server enforces come from ServerLimits and replace these fields.
  [[nodiscard]] virtual RobotDescription describe() const = 0;
  [[nodiscard]] virtual RobotState state() = 0;
  /// The impedance controller's equilibrium pose from now on.
  virtual void set_target(const Pose& pose, const Twist& stiffness) = 0;
  virtual void gripper(const GripperCommand& command) = 0;
  /// Moves to the joint configuration; false (with the reason) when it could not.
  virtual bool reset(const ResetCommand& command, std::string& error) = 0;
  virtual void clear_errors() = 0;
  [[nodiscard]] virtual CameraFrames frames(const CameraRequest& request) = 0;
  /// The task's objects; nothing on a real robot.
  [[nodiscard]] virtual std::optional<SimState> sim_state() = 0;
};

/// What the server enforces, whatever it is sent.
struct ServerLimits {
  std::array<double, 3> workspace_low{0.25, -0.35, 0.0};
  std::array<double, 3> workspace_high{0.75, 0.35, 0.45};
  double max_step = 0.06;   // m from the TCP: one control period's largest move, with margin
  double watchdog_s = 0.5;  // no command for this long: hold where the arm is
};

class RobotServerCore {
 public:
  RobotServerCore(RobotBackend& robot, ServerLimits limits);

  /// The reply to one request's bytes at server time `now`: a message that does not decode is
  /// answered with a reply that says why, and nothing moves.
  [[nodiscard]] std::vector<std::uint8_t> handle(const std::uint8_t* bytes, std::size_t size,
                                                 double now);
  /// The same for a decoded request.
  [[nodiscard]] Message handle(const Message& request, double now);
  /// Between requests: trips the watchdog when commands have stopped.
  void tick(double now);

  [[nodiscard]] bool holding() const noexcept { return holding_; }    // the watchdog tripped
  [[nodiscard]] bool refusing() const noexcept { return refusing_; }  // until clear_error
  [[nodiscard]] std::int64_t watchdog_trips() const noexcept { return trips_; }
  [[nodiscard]] std::int64_t clipped_targets() const noexcept { return clipped_; }
  [[nodiscard]] std::int64_t refused_messages() const noexcept { return refused_; }

 private:
  Reply target(const ImpedanceTarget& command, double now);
  Reply refuse(std::uint64_t seq, std::string why);

  RobotBackend& robot_;
  ServerLimits limits_;
  double last_command_ = 0;
  bool commanded_ = false;
  // read by other threads (a monitor, a test) while the server's thread writes them
  std::atomic<bool> holding_{false}, refusing_{false};
  std::atomic<std::int64_t> trips_{0}, clipped_{0}, refused_{0};
};

}  // namespace ohprl::bridge
