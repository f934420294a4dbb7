#include "systems/demo/reach_judge.h"

#include <cmath>

#include "components/episode.h"
#include "components/point_mass.h"
#include "engine/core/system_context.h"

namespace ohprl {

void ReachJudge::run(SystemContext& context, const View& data) const {
  const auto masses = data.get<PointMass>();
  const auto targets = data.get<ReachTarget>();
  const auto outcomes = data.get<StepOutcome>();
  const auto clocks = data.get<EpisodeClock>();
  context.for_each_entity([&](Entity e) {
    const PointMass& m = masses[e];
    const double distance =
        std::hypot(targets[e].position.x - m.position.x, targets[e].position.y - m.position.y);
    const double speed = std::hypot(m.velocity.x, m.velocity.y);
    EpisodeClock& clock = clocks[e];
    StepOutcome& outcome = outcomes[e];
    ++clock.step;
    outcome.success = distance < params_.tolerance && speed < params_.max_speed;
    outcome.reward = outcome.success ? 1.0 : 0.0;
    outcome.terminated = outcome.success;
    outcome.out_of_time = clock.step >= params_.time_limit;
    outcome.truncated = !outcome.terminated && outcome.out_of_time;
    clock.episode_return += outcome.reward;
  });
}

}  // namespace ohprl
