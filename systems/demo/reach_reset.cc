#include "systems/demo/reach_reset.h"

#include <cmath>
#include <stdexcept>

#include "components/episode.h"
#include "components/point_mass.h"
#include "engine/core/system_context.h"
#include "engine/pipeline/scalar_format.h"

namespace ohprl {

ReachReset::ReachReset(Params params) : params_(params) {
  // from any start, at least a fifth of the square lies spawn_half_size or farther away, so
  // rejection sampling below ends quickly; beyond that, starts near the centre could stall it
  if (params_.min_distance > params_.spawn_half_size) {
    throw std::invalid_argument("min_distance " + format_double(params_.min_distance) +
                                " cannot exceed spawn_half_size " +
                                format_double(params_.spawn_half_size) +
                                " (from a start near the centre almost no target would qualify)");
  }
}

void ReachReset::prepare(SystemContext& context) const {
  reset(context, View(context), false);
}

void ReachReset::run(SystemContext& context, const View& data) const {
  reset(context, data, true);
}

void ReachReset::reset(SystemContext& context, const View& data, bool only_finished) const {
  const auto outcomes = data.get<StepOutcome>();
  const auto masses = data.get<PointMass>();
  const auto targets = data.get<ReachTarget>();
  const auto clocks = data.get<EpisodeClock>();
  const double h = params_.spawn_half_size;
  context.for_each_entity([&](Entity e) {
    if (only_finished && !outcomes[e].done()) return;
    RandomStream rng = context.rng(e);
    Vec2 start{rng.uniform(-h, h), rng.uniform(-h, h)};
    Vec2 goal;
    do {  // rejection sampling: min_distance <= h accepts at least ~21% of draws
      goal = {rng.uniform(-h, h), rng.uniform(-h, h)};
    } while (std::hypot(goal.x - start.x, goal.y - start.y) < params_.min_distance);
    masses[e] = PointMass{start, {0.0, 0.0}};
    targets[e].position = goal;
    EpisodeClock& clock = clocks[e];
    clock = EpisodeClock{only_finished ? clock.episode + 1 : 0, 0, 0.0};
    context.mark_reset(e);
  });
}

}  // namespace ohprl
