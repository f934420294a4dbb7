// How the modules that add a term to the actor's loss share ActorGradient within one learner
// iteration: the first of them opens the iteration's sum, each adds its term or refuses it, and
// actor_step applies whatever the sum holds.
#pragma once

#include <cstdint>

#include "components/learner.h"

namespace ohprl::learn {

/// Makes `gradient` ready for a term at learner tick `tick`. A sum left from an earlier tick
/// means nothing applied it: a RuntimeError naming `system` says to add actor_step.
void open_actor_terms(ActorGradient& gradient, std::uint64_t tick, const char* system);

}  // namespace ohprl::learn
