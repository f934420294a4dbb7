// The robot protocol's messages (docs/robot-protocol.md, version 1.0): what a robot server and
// its client say to each other, each encoded as one MessagePack map by nlohmann-json and decoded
// with every field checked before use (the version, the type, each field's presence and type,
// array lengths, finite numbers, a camera frame's bytes against its size), so that nothing a
// peer sends, however malformed, reaches the caller unchecked. What only a simulator can give
// (object poses for a task's judge and expert) is its own message, marked sim-only.
#pragma once

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace ohprl::bridge {

inline constexpr int kProtocolMajor = 1;  // a message of another major version is refused
inline constexpr int kProtocolMinor = 0;  // a newer minor may only add fields, which are ignored
inline constexpr std::size_t kMaxMessageBytes = 64u << 20;  // three 640x480 RGB-D frames fit
inline constexpr int kMaxCameras = 8;
inline constexpr int kJoints = 7;

/// A message that cannot be used: the field it failed on and why.
class ProtocolError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Poses are a position in metres and a unit quaternion (x, y, z, w) in the robot's base frame;
// twists and wrenches are (linear, angular); times are seconds on the server's clock.
using Pose = std::array<double, 7>;
using Twist = std::array<double, 6>;
using Joints = std::array<double, kJoints>;

struct CameraInfo {
  std::string name;
  std::string encoding;  // "rgb8" (3 bytes a pixel) or "depth16" (uint16 millimetres)
  int width = 0, height = 0;
};

/// What the server says of its robot in reply to hello.
struct RobotDescription {
  std::string name;                       // "franka-fr3", "mujoco press_bell"
  std::array<double, 3> workspace_low{};  // the box every target is clipped into, m
  std::array<double, 3> workspace_high{};
  double max_step = 0.0;       // the largest distance a target may lie from the TCP, m
  double control_rate_hz = 0;  // its impedance loop
  double watchdog_s = 0;       // no command for this long: it holds the last safe pose
  std::vector<CameraInfo> cameras;
  bool sim_state = false;  // it answers sim_state requests (a simulator)
};

struct Hello {
  int major = kProtocolMajor, minor = kProtocolMinor;
  std::string client;  // who is asking, for the server's log
};
struct HelloReply {
  int major = kProtocolMajor, minor = kProtocolMinor;
  RobotDescription robot;
};
struct StateRequest {};
struct RobotState {
  std::uint64_t seq = 0;  // the server's count of states sent
  double stamp = 0;       // when it was measured
  Joints q{}, dq{};
  Pose tcp_pose{};
  Twist tcp_twist{};
  Twist wrench{};  // external, at the TCP
  double gripper_width = 0;
  bool error = false;  // motion refused until clear_error
  std::string error_text;
};
/// A Cartesian impedance target: the equilibrium pose the controller pulls toward.
struct ImpedanceTarget {
  std::uint64_t seq = 0;  // the client's count: a reply acknowledges it
  Pose pose{};
  Twist stiffness{};  // N/m and Nm/rad
};
struct GripperCommand {
  double width = 0;  // m, 0 closed
  double speed = 0;  // m/s
  double force = 0;  // N
};
struct ResetCommand {
  Joints q{};          // the joint configuration to move to
  double timeout = 0;  // s
};
struct ClearError {};
struct CameraRequest {
  std::vector<std::string> names;  // empty: every camera
};
struct CameraFrame {
  std::string name, encoding;
  int width = 0, height = 0;
  double stamp = 0;
  std::vector<std::uint8_t> data;  // row-major; width * height * bytes per pixel
};
struct CameraFrames {
  std::vector<CameraFrame> frames;
};
/// Sim-only: what a real robot cannot report (the task's objects), for a judge and an expert
/// that read the scene; a real server answers it with an error.
struct SimStateRequest {};
struct SimObjectPose {
  std::string name;
  Pose pose{};
};
struct SimState {
  std::vector<SimObjectPose> objects;
};
/// The reply to a command: done, or refused with the reason (a clipped target is done, with
/// `clipped` set).
struct Reply {
  std::uint64_t seq = 0;
  bool ok = true;
  bool clipped = false;
  std::string error;
};

using Message = std::variant<Hello, HelloReply, StateRequest, RobotState, ImpedanceTarget,
                             GripperCommand, ResetCommand, ClearError, CameraRequest, CameraFrames,
                             SimStateRequest, SimState, Reply>;

/// The message's type as it travels ("hello", "state", ...).
[[nodiscard]] const char* message_type(const Message& message);

/// One MessagePack map: {"v": [major, minor], "type": ..., its fields}.
[[nodiscard]] std::vector<std::uint8_t> encode(const Message& message);

/// The message in `bytes`, every field checked; throws ProtocolError naming the field
/// ("state.q[3]: not a finite number") on anything else. Never reads past `size`.
[[nodiscard]] Message decode(const std::uint8_t* bytes, std::size_t size);
[[nodiscard]] inline Message decode(const std::vector<std::uint8_t>& bytes) {
  return decode(bytes.data(), bytes.size());
}

/// Bytes per pixel of a camera encoding; throws ProtocolError for an unknown one.
[[nodiscard]] int bytes_per_pixel(const std::string& encoding);

}  // namespace ohprl::bridge
