#include "engine/core/phase.h"

#include <array>

namespace ohprl {
namespace {

constexpr std::array<const char*, 9> kPhaseNames = {
    "sense", "decide", "arbitrate", "act", "judge", "record", "sample", "update", "publish"};

}  // namespace

const char* to_string(Phase phase) {
  return kPhaseNames[static_cast<std::size_t>(phase)];
}

std::optional<Phase> phase_from_string(std::string_view name) {
  for (std::size_t i = 0; i < kPhaseNames.size(); ++i) {
    if (name == kPhaseNames[i]) return static_cast<Phase>(i);
  }
  return std::nullopt;
}

const std::vector<std::string>& phase_names() {
  static const std::vector<std::string> names(kPhaseNames.begin(), kPhaseNames.end());
  return names;
}

}  // namespace ohprl
