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
  for (Entity e = 0; e < context.entities(); ++e) {  // one scratch: one entity at a time
    double learned[kActionSize];
    acting.act(observations[e].values, params_.mode, 0.0, context.rng(e), learned, kActionSize);
    ReferenceAction& r = references[e];
    r.action = from_learned(learned, scale);
    r.task_to_go = -1.0;  // the novice does not say
    r.has_wrong = false;
    r.novice = true;
  }
}

}  // namespace ohprl
