#include "systems/learn/target_actor_update.h"

namespace ohprl {

void TargetActorUpdate::prepare(SystemContext& context) const {
  const ActorNetwork& actor = context.read<ActorNetwork>();
  TargetActor& target = context.emplace<TargetActor>(actor.config);
  target.params.copy_values_from(actor.params);
}

void TargetActorUpdate::run(SystemContext& context, const View& data) const {
  const ActorNetwork& actor = data.get<ActorNetwork>();
  if (actor.iterations == 0) return;  // nothing learned yet
  data.get<TargetActor>().params.polyak_from(actor.params, float(params_.tau), context.parallel());
}

}  // namespace ohprl
