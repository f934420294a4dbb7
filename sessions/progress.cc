#include "sessions/progress.h"

#include <cstdio>

#include "components/episode.h"

namespace ohprl::sessions {
namespace {

constexpr std::size_t kWindow = 20;  // episodes in the rolling rates

}  // namespace

std::string progress_line(const World& world, std::uint64_t total, double seconds,
                          std::uint64_t first_step, std::int64_t updates) {
  double successes = 0, takeovers = 0, steps = 0, true_successes = 0, n = 0;
  bool classifier = false;
  std::size_t episodes = 0;
  if (world.has<EpisodeLog>()) {
    const auto& records = world.resource<EpisodeLog>().records;
    episodes = records.size();
    const std::size_t from = records.size() > kWindow ? records.size() - kWindow : 0;
    for (std::size_t i = from; i < records.size(); ++i) {
      successes += records[i].success ? 1 : 0;
      true_successes += records[i].true_success ? 1 : 0;
      classifier = classifier || records[i].classifier_judged;
      takeovers += static_cast<double>(records[i].takeover_steps);
      steps += static_cast<double>(records[i].length);
    }
    n = static_cast<double>(records.size() - from);
  }
  const std::uint64_t tick = world.tick();
  const double step_rate = seconds > 0 ? static_cast<double>(tick - first_step) / seconds : 0.0;
  const double update_rate = seconds > 0 ? static_cast<double>(updates) / seconds : 0.0;
  const auto eta = static_cast<long long>(
      step_rate > 0 ? static_cast<double>(total - tick) / step_rate + 0.5 : 0.0);
  // with a reward classifier, the success it reports and (in brackets) the detector's
  char truth[32] = "";
  if (classifier) {
    std::snprintf(truth, sizeof truth, " (true %.0f%%)", n > 0 ? 100.0 * true_successes / n : 0.0);
  }
  char line[288];
  std::snprintf(line, sizeof line,
                "step %llu/%llu  episodes %zu  success %.0f%%%s  interventions %.0f%%  "
                "%.0f steps/s  %.0f updates/s  ETA %lld:%02lld",
                static_cast<unsigned long long>(tick), static_cast<unsigned long long>(total),
                episodes, n > 0 ? 100.0 * successes / n : 0.0, truth,
                steps > 0 ? 100.0 * takeovers / steps : 0.0, step_rate, update_rate, eta / 60,
                eta % 60);
  return line;
}

}  // namespace ohprl::sessions
