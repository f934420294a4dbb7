#include "systems/human/keyboard.h"

#include <stdexcept>

namespace ohprl {
namespace {

struct NamedKey {
  const char* name;
  int code;  // GLFW's
};

// the keys a person is likely to map; GLFW's numbers (glfw3.h), checked against it by the viewer
constexpr NamedKey kNamedKeys[] = {
    {"space", 32},        {"apostrophe", 39},     {"comma", 44},         {"minus", 45},
    {"period", 46},       {"slash", 47},          {"semicolon", 59},     {"equal", 61},
    {"left_bracket", 91}, {"backslash", 92},      {"right_bracket", 93}, {"escape", 256},
    {"enter", 257},       {"tab", 258},           {"backspace", 259},    {"insert", 260},
    {"delete", 261},      {"right", 262},         {"left", 263},         {"down", 264},
    {"up", 265},          {"page_up", 266},       {"page_down", 267},    {"home", 268},
    {"end", 269},         {"left_shift", 340},    {"left_control", 341}, {"left_alt", 342},
    {"right_shift", 344}, {"right_control", 345}, {"right_alt", 346},
};

std::vector<std::string> all_names() {
  std::vector<std::string> names;
  for (char c = 'a'; c <= 'z'; ++c) names.emplace_back(1, c);
  for (char c = '0'; c <= '9'; ++c) names.emplace_back(1, c);
  for (int k = 0; k <= 9; ++k) names.push_back("kp_" + std::to_string(k));
  for (const NamedKey& k : kNamedKeys) names.emplace_back(k.name);
  return names;
}

}  // namespace

int key_code(const std::string& name) {
  if (name.size() == 1 && name[0] >= 'a' && name[0] <= 'z') return 'A' + (name[0] - 'a');
  if (name.size() == 1 && name[0] >= '0' && name[0] <= '9') return name[0];
  if (name.size() == 4 && name.compare(0, 3, "kp_") == 0 && name[3] >= '0' && name[3] <= '9') {
    return 320 + (name[3] - '0');
  }
  for (const NamedKey& k : kNamedKeys) {
    if (name == k.name) return k.code;
  }
  return -1;
}

std::string key_name(int code) {
  if (code >= 'A' && code <= 'Z') return std::string(1, static_cast<char>('a' + (code - 'A')));
  if (code >= '0' && code <= '9') return std::string(1, static_cast<char>(code));
  if (code >= 320 && code <= 329) return "kp_" + std::to_string(code - 320);
  for (const NamedKey& k : kNamedKeys) {
    if (code == k.code) return k.name;
  }
  return "";
}

const std::vector<std::string>& key_names() {
  static const std::vector<std::string> names = all_names();
  return names;
}

namespace {
std::vector<KeyboardReading> readings_of(const std::vector<std::vector<std::string>>& script) {
  std::vector<KeyboardReading> readings;
  for (const std::vector<std::string>& keys : script) {
    KeyboardReading r;
    for (const std::string& name : keys) {
      const int code = key_code(name);
      if (code < 0) throw std::invalid_argument("FakeKeyboard: no key named '" + name + "'");
      r.held.set(static_cast<std::size_t>(code));
    }
    readings.push_back(r);
  }
  return readings;
}
}  // namespace

FakeKeyboard::FakeKeyboard(std::vector<std::vector<std::string>> script)
    : script_(readings_of(script)) {}

}  // namespace ohprl
