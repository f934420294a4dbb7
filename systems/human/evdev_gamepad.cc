#include "systems/human/evdev_gamepad.h"

#include <fcntl.h>
#include <linux/input.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>

#include "engine/core/errors.h"

namespace ohprl {
namespace {

// the kernel's gamepad codes of each GamepadAxis / GamepadButton
constexpr std::array<int, kGamepadAxes> kAxisCode = {ABS_X, ABS_Y,  ABS_RX,    ABS_RY,
                                                     ABS_Z, ABS_RZ, ABS_HAT0X, ABS_HAT0Y};
constexpr std::array<int, kGamepadButtons> kButtonCode = {
    BTN_SOUTH,  BTN_EAST,  BTN_NORTH, BTN_WEST,   BTN_TL,    BTN_TR,
    BTN_SELECT, BTN_START, BTN_MODE,  BTN_THUMBL, BTN_THUMBR};

bool is_trigger(int axis) {
  return axis == kLeftTrigger || axis == kRightTrigger;
}

bool test_bit(const unsigned char* bits, int bit) {
  return (bits[bit / 8] >> (bit % 8)) & 1;
}

}  // namespace

EvdevGamepad::EvdevGamepad(int fd, std::string name, std::map<int, AxisRange> ranges)
    : fd_(fd), name_(std::move(name)), ranges_(std::move(ranges)) {
  const int flags = ::fcntl(fd_, F_GETFL);
  if (flags >= 0) ::fcntl(fd_, F_SETFL, flags | O_NONBLOCK);
}

EvdevGamepad::~EvdevGamepad() {
  ::close(fd_);
}

void EvdevGamepad::apply(unsigned type, unsigned code, int value) {
  if (type == EV_ABS) {
    const auto axis = std::find(kAxisCode.begin(), kAxisCode.end(), static_cast<int>(code));
    if (axis == kAxisCode.end()) return;
    const auto a = static_cast<int>(axis - kAxisCode.begin());
    const auto range = ranges_.find(static_cast<int>(code));
    const AxisRange r = range == ranges_.end() ? AxisRange{} : range->second;
    const double span = static_cast<double>(r.maximum) - r.minimum;
    if (span <= 0) return;
    const double unit = (static_cast<double>(value) - r.minimum) / span;  // 0..1
    const double v = is_trigger(a) ? unit : 2.0 * unit - 1.0;
    state_.axes[static_cast<std::size_t>(a)] = std::clamp(v, is_trigger(a) ? 0.0 : -1.0, 1.0);
  } else if (type == EV_KEY) {
    const auto button = std::find(kButtonCode.begin(), kButtonCode.end(), static_cast<int>(code));
    if (button != kButtonCode.end()) {
      const unsigned bit = 1u << (button - kButtonCode.begin());
      state_.buttons = value != 0 ? (state_.buttons | bit) : (state_.buttons & ~bit);
    } else if (code == BTN_TL2 || code == BTN_TR2) {  // pads whose triggers are buttons
      state_.axes[code == BTN_TL2 ? kLeftTrigger : kRightTrigger] = value != 0 ? 1.0 : 0.0;
    }
  }
}

void EvdevGamepad::resync() {
  unsigned char keys[KEY_MAX / 8 + 1] = {};
  if (::ioctl(fd_, EVIOCGKEY(sizeof(keys)), keys) >= 0) {
    for (int code : kButtonCode) apply(EV_KEY, static_cast<unsigned>(code), test_bit(keys, code));
    apply(EV_KEY, BTN_TL2, test_bit(keys, BTN_TL2));
    apply(EV_KEY, BTN_TR2, test_bit(keys, BTN_TR2));
  }
  for (int code : kAxisCode) {
    input_absinfo info{};
    if (::ioctl(fd_, EVIOCGABS(code), &info) >= 0) {
      apply(EV_ABS, static_cast<unsigned>(code), info.value);
    }
  }
}

GamepadReading EvdevGamepad::read() {
  std::array<input_event, 64> events;
  for (;;) {
    const ssize_t n = ::read(fd_, events.data(), sizeof(events));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) break;
    if (n < 0) throw RuntimeError("gamepad '" + name_ + "': " + std::strerror(errno));
    if (n == 0) break;  // a pipe whose writer closed: the state stays
    const auto count = static_cast<std::size_t>(n) / sizeof(input_event);
    for (std::size_t i = 0; i < count; ++i) {
      const input_event& e = events[i];
      if (e.type == EV_SYN && e.code == SYN_DROPPED) {
        dropped_ = true;
      } else if (e.type == EV_SYN && e.code == SYN_REPORT) {
        if (dropped_) resync();
        dropped_ = false;
      } else if (!dropped_) {
        apply(e.type, e.code, e.value);
      }
    }
  }
  return state_;
}

namespace {

// a gamepad: a left stick and the south button
bool looks_like_gamepad(int fd) {
  unsigned char abs[ABS_MAX / 8 + 1] = {};
  unsigned char keys[KEY_MAX / 8 + 1] = {};
  if (::ioctl(fd, EVIOCGBIT(EV_ABS, sizeof(abs)), abs) < 0) return false;
  if (::ioctl(fd, EVIOCGBIT(EV_KEY, sizeof(keys)), keys) < 0) return false;
  return test_bit(abs, ABS_X) && test_bit(abs, ABS_Y) && test_bit(keys, BTN_SOUTH);
}

std::unique_ptr<GamepadSource> from_device(int fd, const std::string& path) {
  char name[256] = {};
  if (::ioctl(fd, EVIOCGNAME(sizeof(name) - 1), name) < 0) std::strcpy(name, "gamepad");
  std::map<int, EvdevGamepad::AxisRange> ranges;
  for (int code : kAxisCode) {
    input_absinfo info{};
    if (::ioctl(fd, EVIOCGABS(code), &info) >= 0) ranges[code] = {info.minimum, info.maximum};
  }
  auto pad = std::make_unique<EvdevGamepad>(fd, std::string(name) + " (" + path + ")", ranges);
  return pad;
}

}  // namespace

std::unique_ptr<GamepadSource> open_evdev_gamepad(const std::string& device) {
  if (device != "auto") {
    const int fd = ::open(device.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) {
      throw RuntimeError(
          "gamepad_operator: cannot open '" + device + "': " + std::strerror(errno) +
          (errno == EACCES ? " (reading input devices needs the 'input' group)" : ""));
    }
    if (!looks_like_gamepad(fd)) {
      ::close(fd);
      throw RuntimeError("gamepad_operator: '" + device +
                         "' is not a gamepad (no left stick and south button)");
    }
    return from_device(fd, device);
  }
  int denied = 0;
  for (int i = 0; i < 64; ++i) {
    const std::string path = "/dev/input/event" + std::to_string(i);
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) {
      if (errno == EACCES) ++denied;
      continue;
    }
    if (looks_like_gamepad(fd)) return from_device(fd, path);
    ::close(fd);
  }
  throw RuntimeError("gamepad_operator: no gamepad among /dev/input/event*" +
                     (denied > 0
                          ? " (" + std::to_string(denied) +
                                " could not be read: reading input devices needs the 'input' group)"
                          : std::string()) +
                     "; plug one in, or name it with the device parameter");
}

}  // namespace ohprl
