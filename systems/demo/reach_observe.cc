#include "systems/demo/reach_observe.h"

#include "components/point_mass.h"
#include "engine/core/system_context.h"

namespace ohprl {

void ReachObserve::run(SystemContext& context, const View& data) const {
  const auto masses = data.get<PointMass>();
  const auto targets = data.get<ReachTarget>();
  const auto observations = data.get<ReachObservation>();
  context.for_each_entity([&](Entity e) {
    RandomStream rng = context.rng(e);
    ReachObservation& o = observations[e];
    o.offset = {targets[e].position.x - masses[e].position.x + rng.normal(0, params_.noise_std),
                targets[e].position.y - masses[e].position.y + rng.normal(0, params_.noise_std)};
    o.velocity = masses[e].velocity;
  });
}

}  // namespace ohprl
