// Where SpaceMouse readings come from: the real device through spacenavd and libspnav, or a
// scripted fake for tests. One reading is the puck's six axes (raw device units, about +-350
// at full deflection on a SpaceNavigator) and the buttons held.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "engine/core/data_registry.h"
#include "systems/human/scripted_readings.h"

namespace ohprl {

struct SpaceMouseReading {
  std::array<int, 6> axes{};  // x, y, z, rx, ry, rz as spacenavd reports them
  unsigned buttons = 0;       // bit b: button b held
};

class SpaceMouseSource {
 public:
  virtual ~SpaceMouseSource() = default;
  /// The state after every event since the last call (the puck at rest reads all zero).
  virtual SpaceMouseReading read() = 0;
};

/// The real device. Throws RuntimeError when spacenavd cannot be reached.
std::unique_ptr<SpaceMouseSource> open_spacenav();

/// Plays back a list of readings, one per read(), then holds the last.
class FakeSpaceMouse final : public SpaceMouseSource {
 public:
  explicit FakeSpaceMouse(std::vector<SpaceMouseReading> script) : script_(std::move(script)) {}
  SpaceMouseReading read() override { return script_.next(); }

 private:
  ScriptedReadings<SpaceMouseReading> script_;
};

/// The device a spacemouse_operator reads; a test puts a FakeSpaceMouse here before prepare().
struct SpaceMouseDevice {
  OHPRL_RESOURCE(SpaceMouseDevice);
  std::unique_ptr<SpaceMouseSource> source;
};

}  // namespace ohprl
