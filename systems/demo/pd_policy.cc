#include "systems/demo/pd_policy.h"

#include <algorithm>

#include "components/point_mass.h"
#include "engine/core/system_context.h"

namespace ohprl {

void PdPolicy::run(SystemContext& context, const View& data) const {
  const auto observations = data.get<ReachObservation>();
  const auto commands = data.get<PointMassCommand>();
  const double limit = params_.max_accel;
  context.for_each_entity([&](Entity e) {
    RandomStream rng = context.rng(e);
    const ReachObservation& o = observations[e];
    const double ax =
        params_.kp * o.offset.x - params_.kd * o.velocity.x + rng.normal(0, params_.noise_std);
    const double ay =
        params_.kp * o.offset.y - params_.kd * o.velocity.y + rng.normal(0, params_.noise_std);
    commands[e].accel = {std::clamp(ax, -limit, limit), std::clamp(ay, -limit, limit)};
  });
}

}  // namespace ohprl
