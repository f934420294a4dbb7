#include "engine/core/phase.h"

#include <array>

namespace ohprl {
namespace {

constexpr std::array<const char*, 11> kPhaseNames = {
    "sense",  "decide",      "arbitrate", "act",    "observe", "judge",
    "record", "after_reset", "sample",    "update", "publish"};

bool in_files(std::size_t i) {
  return static_cast<Phase>(i) != Phase::after_reset;
}

}  // namespace

const char* to_string(Phase phase) {
  return kPhaseNames[static_cast<std::size_t>(phase)];
}

std::optional<Phase> phase_from_string(std::string_view name) {
  for (std::size_t i = 0; i < kPhaseNames.size(); ++i) {
    if (in_files(i) && name == kPhaseNames[i]) return static_cast<Phase>(i);
  }
  return std::nullopt;
}

const std::vector<std::string>& phase_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (std::size_t i = 0; i < kPhaseNames.size(); ++i) {
      if (in_files(i)) out.emplace_back(kPhaseNames[i]);
    }
    return out;
  }();
  return names;
}

}  // namespace ohprl
