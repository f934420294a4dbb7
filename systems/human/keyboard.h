// Where keyboard readings come from: the viewer window (`--view`: the keys held while it has the
// focus) or a scripted fake for tests. Keys are numbered as GLFW numbers them, so the window's
// events need no translation; key_code() and key_names() give the names pipeline files use.
#pragma once

#include <bitset>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "engine/core/data_registry.h"
#include "systems/human/scripted_readings.h"

namespace ohprl {

inline constexpr int kKeyCount = 349;  // GLFW_KEY_LAST + 1

struct KeyboardReading {
  std::bitset<kKeyCount> held;  // bit k: key k is down
  [[nodiscard]] bool down(int key) const { return key >= 0 && key < kKeyCount && held[key]; }
};

class KeyboardSource {
 public:
  virtual ~KeyboardSource() = default;
  /// The keys held now.
  virtual KeyboardReading read() = 0;
};

/// The GLFW number of a key name ("a".."z", "0".."9", "space", "enter", "up", "left_shift", ...),
/// or -1 for a name it does not know.
[[nodiscard]] int key_code(const std::string& name);
/// The name of a GLFW key number, or "" for one without a name here.
[[nodiscard]] std::string key_name(int code);
/// Every name key_code() knows, for parameter checks and documentation.
[[nodiscard]] const std::vector<std::string>& key_names();

/// Plays back a list of held-key sets (by name), one per read(), then holds the last.
class FakeKeyboard final : public KeyboardSource {
 public:
  explicit FakeKeyboard(std::vector<std::vector<std::string>> script);
  KeyboardReading read() override { return script_.next(); }

 private:
  ScriptedReadings<KeyboardReading> script_;
};

/// The keyboard a keyboard_operator reads: the viewer window puts its keys here (`--view`), a
/// test a FakeKeyboard, before the first tick.
struct KeyboardDevice {
  OHPRL_RESOURCE(KeyboardDevice);
  std::unique_ptr<KeyboardSource> source;
};

}  // namespace ohprl
