// The two replay buffers of OHP-RL: D_online holds (s, a, r, d, s'), D_p holds intervention
// tuples (s, a_p, a_w, r, d, s'). Both are fixed-capacity rings of float32 columns, sized once.
#pragma once

#include <cstddef>
#include <vector>

#include "engine/core/data_registry.h"
#include "engine/learn/replay_ring.h"
#include "engine/learn/transitions.h"

namespace ohprl {

struct OnlineBuffer {
  OHPRL_RESOURCE(OnlineBuffer);
  OnlineBuffer(std::size_t capacity, std::size_t obs, std::size_t act)
      : ring(capacity, obs, act, false) {}
  ReplayRing ring;
};

struct PreferenceBuffer {
  OHPRL_RESOURCE(PreferenceBuffer);
  PreferenceBuffer(std::size_t capacity, std::size_t obs, std::size_t act)
      : ring(capacity, obs, act, true) {}
  ReplayRing ring;
};

/// One learner iteration's mini-batches. batches[k] is B_base for critic update k: the online
/// part in its first `online` columns, then the preference part (with its weak actions, which
/// the base update ignores). The actor and the gates use the last batch, whose two parts the
/// sampler also copies out (`online_part`, `preference_part`), so no update slices a batch.
struct LearnerBatch {
  OHPRL_RESOURCE(LearnerBatch);
  std::vector<learn::Transitions<float>> batches;
  Eigen::Index online = 0;                                 // columns from D_online
  Eigen::Index preference = 0;                             // columns from D_p
  learn::Transitions<float> online_part, preference_part;  // of the last batch
};

}  // namespace ohprl
