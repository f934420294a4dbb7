#include "systems/learn/actor_terms.h"

#include <string>

#include "engine/core/errors.h"

namespace ohprl::learn {

void open_actor_terms(ActorGradient& gradient, std::uint64_t tick, const char* system) {
  if (gradient.state == ActorGradient::State::empty) {
    gradient.tick = tick;
    return;
  }
  if (gradient.tick != tick) {
    throw RuntimeError(std::string(system) + ": the actor gradient summed at learner tick " +
                       std::to_string(gradient.tick) +
                       " was never applied: add actor_step after the systems that add to it");
  }
}

}  // namespace ohprl::learn
