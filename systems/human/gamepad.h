// Where gamepad readings come from: a Linux input device through evdev (evdev_gamepad.h) or a
// scripted fake for tests. Controls are named by their role on a standard pad, as the kernel's
// gamepad convention numbers them (Documentation/input/gamepad.rst): the sticks read -1..1 with
// y positive toward the user (down), the triggers 0..1.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/data_registry.h"
#include "systems/human/scripted_readings.h"

namespace ohprl {

enum GamepadAxis {
  kLeftX,
  kLeftY,
  kRightX,
  kRightY,
  kLeftTrigger,
  kRightTrigger,
  kDpadX,
  kDpadY,
  kGamepadAxes
};
enum GamepadButton {
  kSouth,
  kEast,
  kNorth,
  kWest,
  kLeftBumper,
  kRightBumper,
  kSelect,
  kStart,
  kMode,
  kLeftStick,
  kRightStick,
  kGamepadButtons
};

struct GamepadReading {
  std::array<double, kGamepadAxes> axes{};
  unsigned buttons = 0;  // bit b: GamepadButton b held
  [[nodiscard]] bool pressed(int button) const { return ((buttons >> button) & 1u) != 0; }
};

class GamepadSource {
 public:
  virtual ~GamepadSource() = default;
  /// The state after every event since the last call (a pad at rest reads all zero).
  virtual GamepadReading read() = 0;
};

/// The names of the axes ("left_x", "left_y", "right_x", "right_y", "left_trigger",
/// "right_trigger", "dpad_x", "dpad_y") and buttons ("south", "east", "north", "west",
/// "left_bumper", "right_bumper", "select", "start", "mode", "left_stick", "right_stick"),
/// in enum order.
[[nodiscard]] const std::vector<std::string>& gamepad_axis_names();
[[nodiscard]] const std::vector<std::string>& gamepad_button_names();
/// The index of a name in those lists, or -1.
[[nodiscard]] int gamepad_axis(const std::string& name);
[[nodiscard]] int gamepad_button(const std::string& name);

/// Plays back a list of readings, one per read(), then holds the last.
class FakeGamepad final : public GamepadSource {
 public:
  explicit FakeGamepad(std::vector<GamepadReading> script) : script_(std::move(script)) {}
  GamepadReading read() override { return script_.next(); }

 private:
  ScriptedReadings<GamepadReading> script_;
};

/// The pad a gamepad_operator reads: opened in its prepare() unless a test put a fake here.
struct GamepadDevice {
  OHPRL_RESOURCE(GamepadDevice);
  std::unique_ptr<GamepadSource> source;
};

}  // namespace ohprl
