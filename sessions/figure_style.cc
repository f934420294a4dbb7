#include "sessions/figure_style.h"

#include <cstdint>
#include <string_view>

#include "engine/plot/line_plot.h"

namespace ohprl::sessions {

int method_colour(const std::string& method) {
  std::string name = method;
  constexpr std::string_view kShared = "_shared";
  if (name.size() > kShared.size() &&
      name.compare(name.size() - kShared.size(), kShared.size(), kShared) == 0) {
    name.resize(name.size() - kShared.size());
  }
  // OHP-RL blue, the baselines next, the ablations after: matplotlib's tab10 order
  static const char* const kOrder[] = {"ohp_rl",
                                       "hil_serl",
                                       "silri",
                                       "hg_dagger",
                                       "haco",
                                       "pvp_star",
                                       "ohp_rl_fixed_beta",
                                       "ohp_rl_off_target",
                                       "ohp_rl_without_rl"};
  for (int i = 0; i < static_cast<int>(sizeof kOrder / sizeof kOrder[0]); ++i) {
    if (name == kOrder[i]) return i;
  }
  std::uint32_t hash = 2166136261u;  // FNV-1a: the same colour for a name in every run
  for (const char c : name) hash = (hash ^ static_cast<unsigned char>(c)) * 16777619u;
  return static_cast<int>(hash % kPlotColours);
}

std::string task_title(const std::string& task) {
  if (task == "press_bell") return "Press Bell";
  if (task == "push_ball") return "Push Ball";
  if (task == "move_sandbag") return "Move Sand Bag";
  return task;
}

}  // namespace ohprl::sessions
