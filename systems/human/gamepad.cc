#include "systems/human/gamepad.h"

#include <algorithm>

namespace ohprl {

const std::vector<std::string>& gamepad_axis_names() {
  static const std::vector<std::string> names = {"left_x",  "left_y",       "right_x",
                                                 "right_y", "left_trigger", "right_trigger",
                                                 "dpad_x",  "dpad_y"};
  return names;
}

const std::vector<std::string>& gamepad_button_names() {
  static const std::vector<std::string> names = {
      "south",  "east",  "north", "west",       "left_bumper", "right_bumper",
      "select", "start", "mode",  "left_stick", "right_stick"};
  return names;
}

namespace {
int index_in(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}
}  // namespace

int gamepad_axis(const std::string& name) {
  return index_in(gamepad_axis_names(), name);
}

int gamepad_button(const std::string& name) {
  return index_in(gamepad_button_names(), name);
}

}  // namespace ohprl
