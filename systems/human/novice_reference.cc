#include "systems/human/novice_reference.h"

#include <filesystem>
#include <string>

#include "engine/core/errors.h"
#include "engine/core/system_context.h"
#include "engine/nn/safetensors.h"

namespace ohprl {

void NoviceReference::prepare(SystemContext& context) const {
  std::string path = params_.checkpoint;
  if (std::filesystem::is_directory(path)) path += "/checkpoint.safetensors";
  if (!std::filesystem::exists(path)) {
    throw RuntimeError("novice_reference: no checkpoint '" + path + "'");
  }
  const PolicySnapshot& snapshot = context.read<PolicySnapshot>();
  NovicePolicy& novice = context.emplace<NovicePolicy>(snapshot.config);
  novice.checkpoint = path;
  const nn::SafetensorsFile file(path);
  if (!file.has("snapshot.actor")) {
    throw RuntimeError(path + ": no published actor (snapshot.actor) to be the novice");
  }
  const std::size_t size = novice.acting.params.size();
  if (file.record("snapshot.actor").shape !=
      std::vector<std::int64_t>{static_cast<std::int64_t>(size)}) {
    throw RuntimeError(path + ": its actor is not of this pipeline's learner architecture (" +
                       std::to_string(size) + " parameters)");
  }
  const std::vector<float> weights = file.f32("snapshot.actor", size);
  novice.acting.params.values().assign(weights.begin(), weights.end());
}

void NoviceReference::run(SystemContext& context, const View& data) const {
  ActingPolicy& acting = data.get<NovicePolicy>().acting;
  const ActionScale& scale = data.get<ActionScale>();
  const auto observations = data.get<Observation>();
  const auto references = data.get<ReferenceAction>();
  const auto actions = acting.policy.actions();
  for (Entity e = 0; e < context.entities(); ++e) {  // one scratch: one entity at a time
    const std::vector<double>& o = observations[e].values;
    acting.obs.resize(static_cast<Eigen::Index>(o.size()), 1);
    for (std::size_t k = 0; k < o.size(); ++k)
      acting.obs(static_cast<Eigen::Index>(k), 0) = static_cast<float>(o[k]);
    if (params_.mode == "mean") {
      acting.policy.mean_action(acting.params, acting.obs, acting.action, acting.tape);
    } else {
      RandomStream rng = context.rng(e);
      acting.noise.resize(actions, 1);
      for (Eigen::Index k = 0; k < actions; ++k)
        acting.noise(k, 0) = static_cast<float>(rng.normal());
      acting.policy.sample(acting.params, acting.obs, acting.noise, acting.sample);
      acting.action = acting.sample.action;
    }
    double learned[kActionSize] = {0, 0, 0, 0, 0, 0, 0};
    for (Eigen::Index k = 0; k < actions && k < kActionSize; ++k) learned[k] = acting.action(k, 0);
    ReferenceAction& r = references[e];
    r.action = from_learned(learned, scale);
    r.task_to_go = -1.0;  // the novice does not say
    r.has_wrong = false;
    r.novice = true;
  }
}

}  // namespace ohprl
