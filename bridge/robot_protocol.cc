#include "bridge/robot_protocol.h"

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <type_traits>

namespace ohprl::bridge {
namespace {

using json = nlohmann::json;

constexpr std::size_t kMaxName = 64;
constexpr int kMaxImageSide = 4096;
constexpr std::size_t kMaxObjects = 64;

// One map being read, with where it is for the error messages: "state.q[3]: ..."
class Fields {
 public:
  Fields(const json& map, std::string where) : map_(map), where_(std::move(where)) {
    if (!map_.is_object()) fail("", "not a map");
  }

  [[noreturn]] void fail(const std::string& key, const std::string& why) const {
    throw ProtocolError(where_ + (key.empty() ? "" : "." + key) + ": " + why);
  }

  const json& at(const std::string& key) const {
    const auto it = map_.find(key);
    if (it == map_.end()) fail(key, "missing");
    return *it;
  }

  double number(const std::string& key) const { return finite(at(key), key); }
  double number_at_least(const std::string& key, double low) const {
    const double v = number(key);
    if (v < low) fail(key, std::to_string(v) + " is below " + std::to_string(low));
    return v;
  }
  std::int64_t integer(const std::string& key, std::int64_t low, std::int64_t high) const {
    const json& v = at(key);
    if (!v.is_number_integer()) fail(key, "not an integer");
    const std::int64_t i = v.is_number_unsigned() && v.get<std::uint64_t>() > INT64_MAX
                               ? std::numeric_limits<std::int64_t>::max()
                               : v.get<std::int64_t>();
    if (i < low || i > high) {
      fail(key, std::to_string(i) + " is outside [" + std::to_string(low) + ", " +
                    std::to_string(high) + "]");
    }
    return i;
  }
  std::uint64_t count(const std::string& key) const {
    const json& v = at(key);
    if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<std::int64_t>() >= 0)) {
      fail(key, "not a count (a non-negative integer)");
    }
    return v.get<std::uint64_t>();
  }
  bool boolean(const std::string& key) const {
    const json& v = at(key);
    if (!v.is_boolean()) fail(key, "not true or false");
    return v.get<bool>();
  }
  std::string text(const std::string& key, std::size_t longest = 4096) const {
    const json& v = at(key);
    if (!v.is_string()) fail(key, "not a string");
    std::string s = v.get<std::string>();
    if (s.size() > longest) fail(key, "longer than " + std::to_string(longest) + " bytes");
    return s;
  }
  std::string name(const std::string& key) const {
    std::string s = text(key, kMaxName);
    if (s.empty()) fail(key, "empty");
    return s;
  }
  template <std::size_t N>
  std::array<double, N> numbers(const std::string& key) const {
    const json& v = at(key);
    if (!v.is_array()) fail(key, "not an array");
    if (v.size() != N) {
      fail(key, std::to_string(v.size()) + " values, not " + std::to_string(N));
    }
    std::array<double, N> out{};
    for (std::size_t i = 0; i < N; ++i) out[i] = finite(v[i], key + "[" + std::to_string(i) + "]");
    return out;
  }
  const json& list(const std::string& key, std::size_t longest) const {
    const json& v = at(key);
    if (!v.is_array()) fail(key, "not an array");
    if (v.size() > longest) fail(key, "more than " + std::to_string(longest) + " entries");
    return v;
  }
  const std::vector<std::uint8_t>& bytes(const std::string& key) const {
    const json& v = at(key);
    if (!v.is_binary()) fail(key, "not binary data");
    return v.get_binary();
  }
  [[nodiscard]] std::string where(const std::string& key) const { return where_ + "." + key; }

 private:
  double finite(const json& v, const std::string& key) const {
    if (!v.is_number()) fail(key, "not a number");
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(key, "not a finite number");
    return d;
  }
  const json& map_;
  std::string where_;
};

void check_unit_quaternion(const Fields& f, const std::string& key, const Pose& pose) {
  const double norm =
      std::sqrt(pose[3] * pose[3] + pose[4] * pose[4] + pose[5] * pose[5] + pose[6] * pose[6]);
  if (std::abs(norm - 1.0) > 1e-3) {
    f.fail(key, "its quaternion (x, y, z, w) has norm " + std::to_string(norm) + ", not 1");
  }
}

template <std::size_t N>
json array_of(const std::array<double, N>& values) {
  return json(std::vector<double>(values.begin(), values.end()));
}

json to_json(const CameraInfo& c) {
  return {{"name", c.name}, {"encoding", c.encoding}, {"width", c.width}, {"height", c.height}};
}

CameraInfo camera_info(const json& j, const std::string& where) {
  const Fields f(j, where);
  CameraInfo c;
  c.name = f.name("name");
  c.encoding = f.text("encoding", kMaxName);
  try {
    (void)bytes_per_pixel(c.encoding);
  } catch (const ProtocolError& e) {
    f.fail("encoding", e.what());
  }
  c.width = static_cast<int>(f.integer("width", 1, kMaxImageSide));
  c.height = static_cast<int>(f.integer("height", 1, kMaxImageSide));
  return c;
}

// each message's fields, both ways
void fields(const Hello& m, json& j) {
  j["client"] = m.client;
}
void fields(const HelloReply& m, json& j) {
  const RobotDescription& r = m.robot;
  json cameras = json::array();
  for (const CameraInfo& c : r.cameras) cameras.push_back(to_json(c));
  j["robot"] = {{"name", r.name},
                {"workspace_low", array_of(r.workspace_low)},
                {"workspace_high", array_of(r.workspace_high)},
                {"max_step", r.max_step},
                {"control_rate_hz", r.control_rate_hz},
                {"watchdog_s", r.watchdog_s},
                {"cameras", cameras},
                {"sim_state", r.sim_state}};
}
void fields(const RobotState& m, json& j) {
  j["seq"] = m.seq;
  j["stamp"] = m.stamp;
  j["q"] = array_of(m.q);
  j["dq"] = array_of(m.dq);
  j["tcp_pose"] = array_of(m.tcp_pose);
  j["tcp_twist"] = array_of(m.tcp_twist);
  j["wrench"] = array_of(m.wrench);
  j["gripper_width"] = m.gripper_width;
  j["error"] = m.error;
  j["error_text"] = m.error_text;
}
void fields(const ImpedanceTarget& m, json& j) {
  j["seq"] = m.seq;
  j["pose"] = array_of(m.pose);
  j["stiffness"] = array_of(m.stiffness);
}
void fields(const GripperCommand& m, json& j) {
  j["width"] = m.width;
  j["speed"] = m.speed;
  j["force"] = m.force;
}
void fields(const ResetCommand& m, json& j) {
  j["q"] = array_of(m.q);
  j["timeout"] = m.timeout;
}
void fields(const CameraRequest& m, json& j) {
  j["names"] = m.names;
}
void fields(const CameraFrames& m, json& j) {
  json frames = json::array();
  for (const CameraFrame& f : m.frames) {
    frames.push_back({{"name", f.name},
                      {"encoding", f.encoding},
                      {"width", f.width},
                      {"height", f.height},
                      {"stamp", f.stamp},
                      {"data", json::binary(f.data)}});
  }
  j["frames"] = frames;
}
void fields(const SimState& m, json& j) {
  json objects = json::array();
  for (const SimObjectPose& o : m.objects) {
    objects.push_back({{"name", o.name}, {"pose", array_of(o.pose)}});
  }
  j["objects"] = objects;
}
void fields(const Reply& m, json& j) {
  j["seq"] = m.seq;
  j["ok"] = m.ok;
  j["clipped"] = m.clipped;
  j["error"] = m.error;
}
void fields(const StateRequest&, json&) {}
void fields(const ClearError&, json&) {}
void fields(const SimStateRequest&, json&) {}

Message read_message(const std::string& type, const Fields& f) {
  if (type == "hello") return Hello{kProtocolMajor, kProtocolMinor, f.text("client", 256)};
  if (type == "hello_reply") {
    const Fields r(f.at("robot"), f.where("robot"));
    HelloReply m;
    m.robot.name = r.text("name", 256);
    m.robot.workspace_low = r.numbers<3>("workspace_low");
    m.robot.workspace_high = r.numbers<3>("workspace_high");
    for (int k = 0; k < 3; ++k) {
      if (!(m.robot.workspace_low[k] < m.robot.workspace_high[k])) {
        r.fail("workspace_high", "not above workspace_low on axis " + std::to_string(k));
      }
    }
    m.robot.max_step = r.number_at_least("max_step", 0.0);
    m.robot.control_rate_hz = r.number_at_least("control_rate_hz", 0.0);
    m.robot.watchdog_s = r.number_at_least("watchdog_s", 0.0);
    const json& cameras = r.list("cameras", kMaxCameras);
    for (std::size_t i = 0; i < cameras.size(); ++i) {
      m.robot.cameras.push_back(
          camera_info(cameras[i], r.where("cameras[" + std::to_string(i) + "]")));
    }
    m.robot.sim_state = r.boolean("sim_state");
    return m;
  }
  if (type == "state_request") return StateRequest{};
  if (type == "state") {
    RobotState m;
    m.seq = f.count("seq");
    m.stamp = f.number("stamp");
    m.q = f.numbers<kJoints>("q");
    m.dq = f.numbers<kJoints>("dq");
    m.tcp_pose = f.numbers<7>("tcp_pose");
    check_unit_quaternion(f, "tcp_pose", m.tcp_pose);
    m.tcp_twist = f.numbers<6>("tcp_twist");
    m.wrench = f.numbers<6>("wrench");
    m.gripper_width = f.number_at_least("gripper_width", 0.0);
    m.error = f.boolean("error");
    m.error_text = f.text("error_text");
    return m;
  }
  if (type == "impedance_target") {
    ImpedanceTarget m;
    m.seq = f.count("seq");
    m.pose = f.numbers<7>("pose");
    check_unit_quaternion(f, "pose", m.pose);
    m.stiffness = f.numbers<6>("stiffness");
    for (std::size_t k = 0; k < 6; ++k) {
      if (m.stiffness[k] < 0) f.fail("stiffness[" + std::to_string(k) + "]", "negative");
    }
    return m;
  }
  if (type == "gripper") {
    GripperCommand m;
    m.width = f.number_at_least("width", 0.0);
    m.speed = f.number_at_least("speed", 0.0);
    m.force = f.number_at_least("force", 0.0);
    return m;
  }
  if (type == "reset") {
    ResetCommand m;
    m.q = f.numbers<kJoints>("q");
    m.timeout = f.number_at_least("timeout", 0.0);
    return m;
  }
  if (type == "clear_error") return ClearError{};
  if (type == "camera_request") {
    CameraRequest m;
    const json& names = f.list("names", kMaxCameras);
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (!names[i].is_string() || names[i].get<std::string>().empty() ||
          names[i].get<std::string>().size() > kMaxName) {
        f.fail("names[" + std::to_string(i) + "]", "not a camera name");
      }
      m.names.push_back(names[i].get<std::string>());
    }
    return m;
  }
  if (type == "camera_frames") {
    CameraFrames m;
    const json& frames = f.list("frames", kMaxCameras);
    for (std::size_t i = 0; i < frames.size(); ++i) {
      const std::string where = f.where("frames[" + std::to_string(i) + "]");
      const CameraInfo info = camera_info(frames[i], where);
      const Fields frame(frames[i], where);
      CameraFrame out;
      out.name = info.name;
      out.encoding = info.encoding;
      out.width = info.width;
      out.height = info.height;
      out.stamp = frame.number("stamp");
      out.data = frame.bytes("data");
      const std::size_t expected = static_cast<std::size_t>(info.width) *
                                   static_cast<std::size_t>(info.height) *
                                   static_cast<std::size_t>(bytes_per_pixel(info.encoding));
      if (out.data.size() != expected) {
        frame.fail("data", std::to_string(out.data.size()) + " bytes, not " +
                               std::to_string(expected) + " (" + std::to_string(info.width) +
                               " x " + std::to_string(info.height) + " " + info.encoding + ")");
      }
      m.frames.push_back(std::move(out));
    }
    return m;
  }
  if (type == "sim_state_request") return SimStateRequest{};
  if (type == "sim_state") {
    SimState m;
    const json& objects = f.list("objects", kMaxObjects);
    for (std::size_t i = 0; i < objects.size(); ++i) {
      const Fields o(objects[i], f.where("objects[" + std::to_string(i) + "]"));
      SimObjectPose pose{o.name("name"), o.numbers<7>("pose")};
      check_unit_quaternion(o, "pose", pose.pose);
      m.objects.push_back(std::move(pose));
    }
    return m;
  }
  if (type == "reply") {
    Reply m;
    m.seq = f.count("seq");
    m.ok = f.boolean("ok");
    m.clipped = f.boolean("clipped");
    m.error = f.text("error");
    return m;
  }
  f.fail("type", "unknown message type '" + type.substr(0, kMaxName) + "'");
}

}  // namespace

int bytes_per_pixel(const std::string& encoding) {
  if (encoding == "rgb8") return 3;
  if (encoding == "depth16") return 2;
  throw ProtocolError("unknown camera encoding '" + encoding.substr(0, kMaxName) +
                      "' (rgb8 or depth16)");
}

const char* message_type(const Message& message) {
  static const char* const kNames[] = {
      "hello", "hello_reply", "state_request",  "state",         "impedance_target",  "gripper",
      "reset", "clear_error", "camera_request", "camera_frames", "sim_state_request", "sim_state",
      "reply"};
  static_assert(std::variant_size_v<Message> == sizeof kNames / sizeof kNames[0]);
  return kNames[message.index()];
}

std::vector<std::uint8_t> encode(const Message& message) {
  json j = {{"v", {kProtocolMajor, kProtocolMinor}}, {"type", message_type(message)}};
  std::visit([&](const auto& m) { fields(m, j); }, message);
  if (const auto* hello = std::get_if<Hello>(&message)) j["v"] = {hello->major, hello->minor};
  if (const auto* reply = std::get_if<HelloReply>(&message)) j["v"] = {reply->major, reply->minor};
  return json::to_msgpack(j);
}

Message decode(const std::uint8_t* bytes, std::size_t size) {
  if (size > kMaxMessageBytes) {
    throw ProtocolError("message: " + std::to_string(size) + " bytes, more than the " +
                        std::to_string(kMaxMessageBytes) + " allowed");
  }
  const json j = json::from_msgpack(bytes, bytes + size, /*strict=*/true,
                                    /*allow_exceptions=*/false);
  if (j.is_discarded()) throw ProtocolError("message: not one MessagePack value");
  const Fields f(j, "message");
  const json& version = f.at("v");
  if (!version.is_array() || version.size() != 2 || !version[0].is_number_integer() ||
      !version[1].is_number_integer()) {
    f.fail("v", "not [major, minor]");
  }
  const std::int64_t major = version[0].get<std::int64_t>();
  if (major != kProtocolMajor) {
    f.fail("v", "protocol version " + std::to_string(major) + "." +
                    std::to_string(version[1].get<std::int64_t>()) + ", this side speaks " +
                    std::to_string(kProtocolMajor) + "." + std::to_string(kProtocolMinor));
  }
  const std::string type = f.text("type", kMaxName);
  Message m = read_message(type, Fields(j, type));
  if (auto* hello = std::get_if<Hello>(&m))
    hello->minor = static_cast<int>(version[1].get<std::int64_t>());
  if (auto* reply = std::get_if<HelloReply>(&m)) {
    reply->minor = static_cast<int>(version[1].get<std::int64_t>());
  }
  return m;
}

}  // namespace ohprl::bridge
