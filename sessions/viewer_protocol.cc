#include "sessions/viewer_protocol.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>

namespace ohprl::viewer {
namespace {

constexpr std::size_t kHeader = 8;                // type, payload length (u32 each)
constexpr std::uint32_t kMaxPayload = 64u << 20;  // a corrupt length is not an allocation

class Writer {
 public:
  template <class T>
  void put(const T& value) {
    const auto* p = reinterpret_cast<const std::uint8_t*>(&value);
    bytes.insert(bytes.end(), p, p + sizeof(T));
  }
  template <class T>
  void put_array(const std::vector<T>& values) {
    put(static_cast<std::uint64_t>(values.size()));
    const auto* p = reinterpret_cast<const std::uint8_t*>(values.data());
    bytes.insert(bytes.end(), p, p + values.size() * sizeof(T));
  }
  void put_string(const std::string& s) {
    put(static_cast<std::uint64_t>(s.size()));
    bytes.insert(bytes.end(), s.begin(), s.end());
  }
  std::vector<std::uint8_t> bytes;
};

class Reader {
 public:
  explicit Reader(const std::vector<std::uint8_t>& bytes) : bytes_(bytes) {}
  template <class T>
  T get() {
    need(sizeof(T));
    T value;
    std::memcpy(&value, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return value;
  }
  template <class T>
  std::vector<T> get_array() {
    const auto n = get<std::uint64_t>();
    if (n > bytes_.size() / sizeof(T)) throw std::runtime_error("viewer message: bad length");
    need(n * sizeof(T));
    std::vector<T> values(n);
    if (n > 0) std::memcpy(values.data(), bytes_.data() + at_, n * sizeof(T));
    at_ += n * sizeof(T);
    return values;
  }
  std::string get_string() {
    const std::vector<char> c = get_array<char>();
    return {c.begin(), c.end()};
  }
  void done() const {
    if (at_ != bytes_.size()) throw std::runtime_error("viewer message: trailing bytes");
  }

 private:
  void need(std::size_t n) const {
    if (bytes_.size() - at_ < n) throw std::runtime_error("viewer message: cut short");
  }
  const std::vector<std::uint8_t>& bytes_;
  std::size_t at_ = 0;
};

}  // namespace

std::vector<std::uint8_t> encode(const Frame& frame) {
  Writer w;
  w.put(frame.tick);
  w.put_array(frame.qpos);
  w.put_array(frame.mocap);
  w.put_string(frame.status);
  w.put_string(frame.status_values);
  w.put(static_cast<std::uint8_t>(frame.takeover ? 1 : 0));
  return std::move(w.bytes);
}

Frame decode_frame(const std::vector<std::uint8_t>& payload) {
  Reader r(payload);
  Frame f;
  f.tick = r.get<std::uint64_t>();
  f.qpos = r.get_array<double>();
  f.mocap = r.get_array<double>();
  f.status = r.get_string();
  f.status_values = r.get_string();
  f.takeover = r.get<std::uint8_t>() != 0;
  r.done();
  return f;
}

std::vector<std::uint8_t> encode(const Region& region) {
  Writer w;
  w.put(region.cell);
  w.put_array(region.centres);
  w.put_array(region.labels);
  return std::move(w.bytes);
}

Region decode_region(const std::vector<std::uint8_t>& payload) {
  Reader r(payload);
  Region g;
  g.cell = r.get<double>();
  g.centres = r.get_array<float>();
  g.labels = r.get_array<std::uint8_t>();
  r.done();
  if (g.centres.size() != 3 * g.labels.size()) {
    throw std::runtime_error("viewer message: region with " + std::to_string(g.labels.size()) +
                             " labels for " + std::to_string(g.centres.size()) + " coordinates");
  }
  return g;
}

std::vector<std::uint8_t> encode(const std::bitset<kKeyCount>& keys) {
  std::vector<std::uint8_t> bytes((kKeyCount + 7) / 8, 0);
  for (std::size_t k = 0; k < keys.size(); ++k) {
    if (keys[k]) bytes[k / 8] = static_cast<std::uint8_t>(bytes[k / 8] | (1u << (k % 8)));
  }
  return bytes;
}

std::bitset<kKeyCount> decode_keys(const std::vector<std::uint8_t>& payload) {
  if (payload.size() != (kKeyCount + 7) / 8) throw std::runtime_error("viewer message: bad keys");
  std::bitset<kKeyCount> keys;
  for (std::size_t k = 0; k < keys.size(); ++k) keys[k] = ((payload[k / 8] >> (k % 8)) & 1u) != 0;
  return keys;
}

std::vector<std::uint8_t> text_payload(const std::string& text) {
  return {text.begin(), text.end()};
}

std::string payload_text(const std::vector<std::uint8_t>& payload) {
  return {payload.begin(), payload.end()};
}

Channel::Channel(int fd) : fd_(fd) {
  const int flags = ::fcntl(fd_, F_GETFL);
  if (flags >= 0) ::fcntl(fd_, F_SETFL, flags | O_NONBLOCK);
}

Channel::~Channel() {
  ::close(fd_);
}

bool Channel::send(MessageType type, const std::vector<std::uint8_t>& payload, bool droppable) {
  if (closed_) return false;
  if (droppable && out_sent_ < out_.size()) {
    flush();
    if (out_sent_ < out_.size()) {
      ++dropped_;
      return false;
    }
  }
  if (out_sent_ == out_.size()) {
    out_.clear();
    out_sent_ = 0;
  }
  const auto t = static_cast<std::uint32_t>(type);
  const auto n = static_cast<std::uint32_t>(payload.size());
  const auto* tp = reinterpret_cast<const std::uint8_t*>(&t);
  const auto* np = reinterpret_cast<const std::uint8_t*>(&n);
  out_.insert(out_.end(), tp, tp + 4);
  out_.insert(out_.end(), np, np + 4);
  out_.insert(out_.end(), payload.begin(), payload.end());
  flush();
  return true;
}

bool Channel::flush(int timeout_ms) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  while (out_sent_ < out_.size() && !closed_) {
    // MSG_NOSIGNAL: a window closed mid-send is a hang-up to notice, not a SIGPIPE
    const ssize_t n = ::send(fd_, out_.data() + out_sent_, out_.size() - out_sent_, MSG_NOSIGNAL);
    if (n > 0) {
      out_sent_ += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                            deadline - std::chrono::steady_clock::now())
                            .count();
      if (left <= 0) return false;
      pollfd p{fd_, POLLOUT, 0};
      ::poll(&p, 1, static_cast<int>(left));
      continue;
    }
    closed_ = true;  // EPIPE, ECONNRESET: the other end is gone
  }
  return out_sent_ == out_.size();
}

void Channel::read_available() {
  std::uint8_t buffer[65536];
  for (;;) {
    const ssize_t n = ::recv(fd_, buffer, sizeof(buffer), 0);
    if (n > 0) {
      in_.insert(in_.end(), buffer, buffer + n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return;
    closed_ = true;  // 0: orderly hang-up; an error: gone all the same
    return;
  }
}

std::optional<Message> Channel::take_message() {
  if (in_.size() < kHeader) return std::nullopt;
  std::uint32_t type = 0, size = 0;
  std::memcpy(&type, in_.data(), 4);
  std::memcpy(&size, in_.data() + 4, 4);
  if (size > kMaxPayload)
    throw std::runtime_error("viewer message of " + std::to_string(size) +
                             " bytes: the other end is not the viewer");
  if (in_.size() < kHeader + size) return std::nullopt;
  Message m;
  m.type = static_cast<MessageType>(type);
  m.payload.assign(in_.begin() + kHeader,
                   in_.begin() + static_cast<std::ptrdiff_t>(kHeader + size));
  in_.erase(in_.begin(), in_.begin() + static_cast<std::ptrdiff_t>(kHeader + size));
  return m;
}

std::optional<Message> Channel::receive(int timeout_ms) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  for (;;) {
    if (auto m = take_message()) return m;
    if (closed_) return std::nullopt;
    read_available();
    if (auto m = take_message()) return m;
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                          deadline - std::chrono::steady_clock::now())
                          .count();
    if (closed_ || left <= 0) return std::nullopt;
    pollfd p{fd_, POLLIN, 0};
    ::poll(&p, 1, static_cast<int>(left));
  }
}

}  // namespace ohprl::viewer
