#include "systems/learn/replay_sample.h"

#include <algorithm>
#include <cmath>

#include "components/replay.h"
#include "engine/core/system_context.h"

namespace ohprl {

void ReplaySample::run(SystemContext& context, const View& data) const {
  const ReplayRing& online = data.get<OnlineBuffer>().ring;
  const ReplayRing& prefs = data.get<PreferenceBuffer>().ring;
  LearnerBatch& out = data.get<LearnerBatch>();
  const auto size = static_cast<Eigen::Index>(params_.batch_size);
  const double fraction =
      params_.mix == "uniform"
          ? static_cast<double>(online.size()) /
                static_cast<double>(std::max<std::size_t>(1, online.size() + prefs.size()))
          : params_.online_fraction;
  Eigen::Index from_online = static_cast<Eigen::Index>(std::lround(fraction * size));
  if (prefs.size() == 0) from_online = size;
  if (online.size() == 0) from_online = 0;
  if (params_.start_after > 0 &&
      online.size() + prefs.size() < static_cast<std::size_t>(params_.start_after)) {
    out.online = out.preference = 0;
    out.batches.clear();  // the updates skip this iteration
    return;
  }
  if (online.size() == 0 && prefs.size() == 0) {
    throw std::logic_error("replay_sample: both replay buffers are empty (prefill them first)");
  }
  out.online = from_online;
  out.preference = size - from_online;
  out.batches.resize(static_cast<std::size_t>(params_.batches));
  const auto obs = static_cast<Eigen::Index>(online.observation_size());
  const auto act = static_cast<Eigen::Index>(online.action_size());
  for (std::size_t k = 0; k < out.batches.size(); ++k) {
    learn::Transitions<float>& b = out.batches[k];
    b.obs.resize(obs, size);  // no-ops after the first iteration
    b.next_obs.resize(obs, size);
    b.action.resize(act, size);
    b.weak_action.resize(act, size);
    b.reward.resize(1, size);
    b.done.resize(1, size);
    b.segment_start.resize(1, size);
    b.demo.resize(1, size);
    b.kind.resize(1, size);
    RandomStream rng = context.rng_global(k);
    if (from_online > 0) online.sample_into(rng, static_cast<std::size_t>(from_online), b, 0);
    if (from_online < size) {
      prefs.sample_into(rng, static_cast<std::size_t>(size - from_online), b, from_online);
    }
    // online columns have no weak action; keep them defined
    b.weak_action.leftCols(from_online).setZero();
  }
  // the last batch's two parts, for the actor's and the gates' updates
  const learn::Transitions<float>& last = out.batches.back();
  last.slice(0, from_online, out.online_part);
  last.slice(from_online, size - from_online, out.preference_part);
}

}  // namespace ohprl
