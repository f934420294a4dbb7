// What `--view` and the viewer window (apps/viewer, its own process) say to each other over a
// socket pair: length-prefixed messages. The run sends the unsafe region, one frame per control
// step (entity 0's joint positions, its mocap bodies and the overlay text) and, at the end, a
// screenshot request; the window answers ready (or an error) once it is open, the keys held
// whenever they change, and hangs up when it is closed. Frames are dropped, never queued, while
// the window is behind: a send never blocks the run.
#pragma once

#include <bitset>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "systems/human/keyboard.h"

namespace ohprl::viewer {

enum class MessageType : std::uint32_t {
  ready = 1,            // window -> run: open; payload empty
  error = 2,            // window -> run: could not open; payload: the reason
  keys = 3,             // window -> run: the keys held now
  screenshot_done = 4,  // window -> run: the screenshot is written (payload: "" or an error)
  frame = 10,           // run -> window
  region = 11,          // run -> window
  screenshot = 12,      // run -> window: payload: the PNG's path
};

struct Message {
  MessageType type = MessageType::ready;
  std::vector<std::uint8_t> payload;
};

struct Frame {
  std::uint64_t tick = 0;
  std::vector<double> qpos;   // nq
  std::vector<double> mocap;  // nmocap * 7: position, then quaternion (w, x, y, z)
  std::string status;         // overlay, top left (lines separated by '\n')
  std::string status_values;  // overlay, the values beside them
  bool takeover = false;      // the operator commands this step (drawn in the overlay)
};

struct Region {
  static constexpr std::uint8_t kFirstKeepOut = 2;  // labels as UnsafeGrid's: 1 obstacle
  double cell = 0.0;                                // m, side of every cell
  std::vector<float> centres;                       // 3 per cell
  std::vector<std::uint8_t> labels;                 // per cell
};

[[nodiscard]] std::vector<std::uint8_t> encode(const Frame& frame);
[[nodiscard]] std::vector<std::uint8_t> encode(const Region& region);
[[nodiscard]] std::vector<std::uint8_t> encode(const std::bitset<kKeyCount>& keys);
/// Throw std::runtime_error on a payload that does not hold what its type says.
[[nodiscard]] Frame decode_frame(const std::vector<std::uint8_t>& payload);
[[nodiscard]] Region decode_region(const std::vector<std::uint8_t>& payload);
[[nodiscard]] std::bitset<kKeyCount> decode_keys(const std::vector<std::uint8_t>& payload);
[[nodiscard]] std::vector<std::uint8_t> text_payload(const std::string& text);
[[nodiscard]] std::string payload_text(const std::vector<std::uint8_t>& payload);

/// One end of the socket (owned, made non-blocking). Sends queue their bytes and write what the
/// socket takes; receive() returns complete messages as they arrive.
class Channel {
 public:
  explicit Channel(int fd);
  ~Channel();
  Channel(const Channel&) = delete;
  Channel& operator=(const Channel&) = delete;

  /// Queues a message and writes what it can. A droppable message (a frame) is skipped, and
  /// false returned, while an earlier one is still being written.
  bool send(MessageType type, const std::vector<std::uint8_t>& payload, bool droppable = false);
  /// Writes what is queued, waiting up to `timeout_ms` (0: not at all). True when all is out.
  bool flush(int timeout_ms = 0);
  /// The next complete message, reading what has arrived; waits up to `timeout_ms` for one.
  std::optional<Message> receive(int timeout_ms = 0);
  /// The other end hung up (its process ended or closed the window).
  [[nodiscard]] bool closed() const noexcept { return closed_; }
  [[nodiscard]] int fd() const noexcept { return fd_; }
  [[nodiscard]] std::uint64_t dropped() const noexcept { return dropped_; }

 private:
  std::optional<Message> take_message();
  void read_available();
  int fd_;
  bool closed_ = false;
  std::vector<std::uint8_t> out_;
  std::size_t out_sent_ = 0;
  std::vector<std::uint8_t> in_;
  std::uint64_t dropped_ = 0;
};

}  // namespace ohprl::viewer
