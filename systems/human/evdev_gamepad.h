// A gamepad through the Linux evdev interface (/dev/input/event*): no library, every pad the
// kernel drives (xpad, hid-sony, hid-nintendo, ...) reports the standard gamepad codes. The file
// is read without blocking at each read(); axes are scaled by the ranges the kernel reports
// (EVIOCGABS). A SYN_DROPPED (the reader fell behind) discards events up to the next report and
// asks the device for its whole state again.
#pragma once

#include <map>
#include <memory>
#include <string>

#include "systems/human/gamepad.h"

namespace ohprl {

class EvdevGamepad final : public GamepadSource {
 public:
  struct AxisRange {
    int minimum = -32768;
    int maximum = 32767;
  };
  /// Reads events from `fd` (owned; non-blocking), scaling each ABS_* code by `ranges`. Tests
  /// write struct input_event records into a pipe; open_evdev_gamepad() passes a device.
  EvdevGamepad(int fd, std::string name, std::map<int, AxisRange> ranges);
  ~EvdevGamepad() override;
  EvdevGamepad(const EvdevGamepad&) = delete;
  EvdevGamepad& operator=(const EvdevGamepad&) = delete;

  GamepadReading read() override;
  [[nodiscard]] const std::string& name() const noexcept { return name_; }

 private:
  void apply(unsigned type, unsigned code, int value);
  void resync();
  int fd_;
  std::string name_;
  std::map<int, AxisRange> ranges_;
  GamepadReading state_;
  bool dropped_ = false;  // skipping to the next SYN_REPORT
};

/// Opens `device` (a path such as /dev/input/by-id/...-event-joystick), or with "auto" the
/// first /dev/input/event* that has a stick and the gamepad buttons. Throws RuntimeError saying
/// what was found (and, for files it may not read, that the user needs the 'input' group).
std::unique_ptr<GamepadSource> open_evdev_gamepad(const std::string& device);

}  // namespace ohprl
