// Learner checkpoints: every parameter, target network, optimiser moment and count, the
// temperature, the learner's counters, both replay buffers, the published policy and the world's
// tick, in one safetensors file written atomically. Parameters are one tensor per block, named
// "<group>/<block>" (weights stored [inputs, outputs], Flax's kernel layout), readable by Python's
// safetensors or numpy. A buffer is "<online|preference>/<obs|action|weak_action|reward|done|
// next_obs>" holding its filled slots only ([size, width], slot order), its "capacity" and its
// "position" (size, next slot, transitions ever inserted). Loading checks the format, version,
// configuration and every tensor's
// shape, and fails naming what differs; the world is changed only when everything checks out.
#pragma once

#include <string>

#include "engine/core/world.h"

namespace ohprl::learn {

inline constexpr const char* kCheckpointFormat = "ohprl-checkpoint";
inline constexpr int kCheckpointVersion = 2;  // 2: buffers hold only their filled slots

/// The world must hold a learner (ActorNetwork and PolicySnapshot); the critics, the gate, the
/// temperature and the replay buffers are saved when present.
void save_checkpoint(const std::string& path, const World& world);

/// Restores into a world built from the same pipeline configuration.
void load_checkpoint(const std::string& path, World& world);

}  // namespace ohprl::learn
