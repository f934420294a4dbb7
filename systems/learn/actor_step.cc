#include "systems/learn/actor_step.h"

#include <algorithm>

namespace ohprl {

void ActorStep::run(SystemContext& context, const View& data) const {
  ActorGradient& gradient = data.get<ActorGradient>();
  ActorNetwork& actor = data.get<ActorNetwork>();
  if (gradient.state == ActorGradient::State::ready && gradient.kept.kept()) {
    learn::backward_kept(actor.view(), gradient.kept, gradient.values,
                         {&gradient.actor_workspace, context.parallel(), gradient.blocks});
  }
  gradient.kept.tapes = nullptr;                              // spent, or never to be used
  if (gradient.state == ActorGradient::State::empty) return;  // nothing learned this tick
  // Adam refuses a non-finite sum (only the kept backward's can be: the other terms check theirs)
  if (gradient.state == ActorGradient::State::ready &&
      !actor.optimizer.step(actor.params, gradient.values, context.parallel())) {
    ++gradient.skipped;
  }
  std::fill(gradient.values.begin(), gradient.values.end(), 0.0f);
  gradient.state = ActorGradient::State::empty;
  ++actor.iterations;
}

}  // namespace ohprl
